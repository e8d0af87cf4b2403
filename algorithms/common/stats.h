// What one frame did, summed over threads (ARCHITECTURE.md §3). Algorithm-specific figures go in
// `extra` under a stable name (e.g. "visibleFaces", "maxComputedFaces", "unitsInserted").
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace umvr {

struct FrameStats {
  std::uint64_t rays = 0;               // pixel rays that entered the mesh at least once
  std::uint64_t cellSteps = 0;          // cells traversed (one per segment for ray casters)
  std::uint64_t segments = 0;           // segments handed to the integrator
  std::uint64_t facesCreated = 0;       // face records computed (VF-Ray, ME-Ray, Bunyk)
  std::vector<std::uint64_t> faceCreationHistogram;  // [k] = faces created exactly k times
  std::uint64_t degenerateEvents = 0;   // exactly-zero predicates resolved by perturbation
  std::uint64_t unresolvedPixels = 0;   // rays that lost their way (walk could not continue)
  std::uint64_t nanPixels = 0;
  int threads = 1;                      // render threads the frame really ran on
  std::map<std::string, double> extra;

  void add(const FrameStats& o);
  void addHistogram(std::uint64_t timesCreated, std::uint64_t faces = 1);
};

}  // namespace umvr
