// The one table of algorithms (algorithms/registry.cpp): registry key = folder name =
// result label; display names live here and nowhere else.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "options.h"
#include "renderer.h"

namespace umvr {

struct AlgorithmEntry {
  std::string_view key;          // "vfray"
  std::string_view displayName;  // "VF-Ray"
  std::string_view summary;
  // Consumes the options it understands; createRenderer rejects any left over.
  std::function<std::unique_ptr<Renderer>(Options&)> create;
  // Raised by a change that alters what the algorithm's runs measure (its time, memory or
  // image); every result records it, and the matrix measures a cell of another revision again.
  int revision = 1;
};

const std::vector<AlgorithmEntry>& algorithms();
const AlgorithmEntry* findAlgorithm(std::string_view key);
// Throws InputError for an unknown algorithm or an option it does not take.
std::unique_ptr<Renderer> createRenderer(std::string_view key, Options options);
std::string algorithmList();  // "reference, vfray, ..." for messages
// Every registered key, in registry order (the reference too unless asked not to): the
// parameters of the tests that run every algorithm.
std::vector<std::string> algorithmKeys(bool withReference = true);
// "precision=double|float (default double), neighbours=0|1 (default 0)", or "none": asked of
// the algorithm itself (its factory run on empty options), so the help cannot drift.
std::string optionSummary(const AlgorithmEntry& entry);

}  // namespace umvr
