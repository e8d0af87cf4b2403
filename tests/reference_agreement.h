// The agreement check the cross-algorithm tests share: one algorithm on one scene against the
// reference.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "common/registry.h"
#include "reference/compare.h"

namespace umvr {

// Render `scene` with algorithm `key` (with `options`) and with the reference, and check
// what every algorithm owes: no NaN pixel; a robust one (all but Bunyk, whose faults are its
// paper's) within 1e-6 of the reference with no unresolved pixel; the others' wrong pixels are
// printed. An InputError (an option refusing the scene) propagates.
inline Agreement checkAgainstReference(const std::string& key, const Options& options, const HardScene& scene) {
  CountingResource memory;  // outlives the renderer
  auto r = createRenderer(key, options);
  const bool robust = r->capabilities().robustDegeneracies;
  Agreement a = compareWithReference(*r, memory, scene);
  EXPECT_EQ(a.image.nanPixels(), 0u) << key << " on " << scene.name;
  if (robust) {
    EXPECT_LE(a.maxAbsDiff, 1e-6) << key << " on " << scene.name << " (" << a.pixelsOver1e6 << " pixels)";
    EXPECT_EQ(a.stats.unresolvedPixels, 0u) << key << " on " << scene.name;
  } else {
    std::printf("%s on %s: %zu pixels off by more than 1e-3 (max %.3g)\n", key.c_str(), scene.name.c_str(),
                a.wrongPixels, a.maxAbsDiff);
  }
  return a;
}

}  // namespace umvr
