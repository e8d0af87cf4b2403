// JSON views of the measurement types, and the run context every result carries.
#pragma once
#include <nlohmann/json.hpp>

#include <string>

#include "../algorithms/common/atomic_file.h"  // writeFileAtomic, for the result files
#include "../algorithms/common/memory.h"
#include "../algorithms/common/mesh_info.h"
#include "../algorithms/common/stats.h"

namespace umvr {

nlohmann::json toJson(const FrameStats& stats);
nlohmann::json toJson(const MemoryReport& report);
nlohmann::json toJson(const CountingResource& resource);
nlohmann::json toJson(const MeshInfo& info);
// How `umvr run` measures, written into every result as "measurementProtocol"; the matrix
// measures again an ok cell of an older protocol (its numbers mean something else).
//   1  (no field) peak RSS from the process start, the loader's transient buffers included
//   2  peak RSS from the moment the mesh was loaded (resetPeakRss, child_process.h)
constexpr int kMeasurementProtocol = 2;

// git sha, compiler, flags, build type, CPU model, host.
nlohmann::json buildContext();
const char* gitSha();

}  // namespace umvr
