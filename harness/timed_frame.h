// One prepared, rendered and timed frame: what `umvr render` and `umvr demo` measure
// (`umvr run` times repeated frames and counters itself).
#pragma once
#include "../algorithms/common/image.h"
#include "../algorithms/common/memory.h"
#include "../algorithms/common/renderer.h"
#include "../algorithms/common/stats.h"

namespace umvr {

struct TimedFrame {
  Image image;
  FrameStats stats;
  double prepareSeconds = 0;  // steady clock around prepare
  double renderSeconds = 0;   // steady clock around render
};

// CPU time of the whole process (all render threads): robust where the machine is shared,
// unlike the wall clock, which also counts the time other processes held the cores.
double processCpuSeconds();

// Prepare `renderer` on `mesh` (its structures counted by `memory`, which must outlive the
// renderer) and render one frame of `view`.
TimedFrame prepareAndRender(Renderer& renderer, const Mesh& mesh, CountingResource& memory, const View& view,
                            const Integrator& integrator);

}  // namespace umvr
