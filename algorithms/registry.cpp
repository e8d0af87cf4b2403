// The registry: one explicit table of every algorithm (ARCHITECTURE.md §3).
#include "common/registry.h"

#include "common/error.h"
#include "reference/reference.h"
#if UMVR_HAVE_VFRAY
#include "vfray/vfray.h"
#endif
#if UMVR_HAVE_BUNYK
#include "bunyk/bunyk.h"
#endif
#if UMVR_HAVE_MERAY
#include "meray/meray.h"
#endif
#if UMVR_HAVE_EMERAY
#include "emeray/emeray.h"
#endif
#if UMVR_HAVE_ZSWEEP
#include "zsweep/zsweep.h"
#endif

namespace umvr {

const std::vector<AlgorithmEntry>& algorithms() {
  // Every renderer's revision rose by one at stop 11, when the shared integrator took an inline
  // exponential and the shared edge test an inline filter (algorithms/common/README.md): the
  // same images to 1 ULP of exp, 5-10 % fewer instructions a step for each of them; and again
  // at stop 17, when the integrator's one-piece segments took a path without a stack frame
  // (the same images bit for bit, 1-7 % fewer instructions a step).
  static const std::vector<AlgorithmEntry> table = {
      {"reference", "Reference", "brute force: every candidate cell clipped per ray in long double", makeReference},
#if UMVR_HAVE_VFRAY
      // 3: the face-creation histogram counted only in statistics frames, not timed ones (stop 13);
      // 4: visible faces cast in the shared screen order by default (stop 16, screen_order.h).
      {"vfray", "VF-Ray", "visible-face driven ray casting (Ribeiro et al. 2007)", makeVfRay, 5},
#endif
#if UMVR_HAVE_BUNYK
      // 3: edge functions on vertices relative to the pixel, the exit test inline (stop 12);
      // 4: a face's planes and cells in one record (stop 13); 5: pixels in the shared screen
      // order (stop 16).
      {"bunyk", "Bunyk", "ray casting with precomputed faces (Bunyk, Kaufman, Silva 1997)", makeBunyk, 6},
#endif
#if UMVR_HAVE_MERAY
      // 4 (and EME-Ray's): pixels in the shared screen order (stop 16).
      {"meray", "ME-Ray", "memory-efficient ray casting (Pina et al. 2007)", makeMeRay, 5},
#endif
#if UMVR_HAVE_EMERAY
      {"emeray", "EME-Ray", "ME-Ray without a face store (Pina et al. 2007)", makeEmeRay, 5},
#endif
#if UMVR_HAVE_ZSWEEP
      // 2: units in blocks of six (stop 8); 3 (stop 11, above) also covers stop 12's rounding of
      // its rows per vertex without libm (the same rows, bit-identical images); 5 (stop 19): the
      // shared coverage's per-box edge set-up, the depth rounding and the unit shifts without
      // libm or memmove calls (bit-identical images; 5 % fewer instructions a step). The shared
      // coverage moved the ray casters' counts by 0.1 % or less (they scan only boundary faces
      // with it), so their revisions stand. 6 (stop 21): the shared coverage's rows by selects
      // instead of branches (bit-identical images; SPX 512² 12 % faster); the ray casters'
      // frames moved within their noise, so again their revisions stand.
      {"zsweep", "ZSweep", "sweep-plane cell projection (Farias, Mitchell, Silva 2000)", makeZSweep, 6},
#endif
  };
  return table;
}

const AlgorithmEntry* findAlgorithm(std::string_view key) {
  for (const auto& a : algorithms())
    if (a.key == key) return &a;
  return nullptr;
}

std::vector<std::string> algorithmKeys(bool withReference) {
  std::vector<std::string> keys;
  for (const auto& a : algorithms())
    if (withReference || a.key != "reference") keys.emplace_back(a.key);
  return keys;
}

std::string algorithmList() {
  std::string s;
  for (const auto& a : algorithms()) s += (s.empty() ? "" : ", ") + std::string(a.key);
  return s;
}

std::string optionSummary(const AlgorithmEntry& entry) {
  Options none;
  entry.create(none);
  std::string s;
  for (const Options::Declared& d : none.declared())
    s += (s.empty() ? "" : ", ") + d.key + "=" + (d.accepted.empty() ? "VALUE" : d.accepted) + " (default " +
         d.fallback + ")";
  return s.empty() ? "none" : s;
}

std::unique_ptr<Renderer> createRenderer(std::string_view key, Options options) {
  const AlgorithmEntry* a = findAlgorithm(key);
  if (!a) throw InputError("--algorithm: unknown algorithm '" + std::string(key) + "' (" + algorithmList() + ")");
  auto r = a->create(options);
  options.requireAllUsed(std::string(key));
  return r;
}

}  // namespace umvr
