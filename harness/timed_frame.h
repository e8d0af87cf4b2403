// One prepared, rendered and timed frame: what `umvr render` and `umvr demo` measure
// (`umvr run` times repeated frames and counters itself).
#pragma once
#include "../algorithms/common/image.h"
#include "../algorithms/common/memory.h"
#include "../algorithms/common/renderer.h"
#include "../algorithms/common/stats.h"
#include "mpi_session.h"

namespace umvr {

struct TimedFrame {
  Image image;
  FrameStats stats;
  double prepareSeconds = 0;  // steady clock around prepare
  double renderSeconds = 0;   // steady clock around render (with ranks: until rank 0 holds the image)
  double ownRenderSeconds = 0;  // this process's render alone (= renderSeconds without ranks)
};

// CPU time of the whole process (all render threads): robust where the machine is shared,
// unlike the wall clock, which also counts the time other processes held the cores.
double processCpuSeconds();

// Prepare `renderer` on `mesh` (its structures counted by `memory`, which must outlive the
// renderer) and render one frame of `view`. With an MPI session the renderer must have the
// session's share; the ranks start the frame together and rank 0 ends up with the image.
TimedFrame prepareAndRender(Renderer& renderer, const Mesh& mesh, CountingResource& memory, const View& view,
                            const Integrator& integrator, const MpiSession* mpi = nullptr);

// Render one frame into `image` (cleared here) and return its seconds: with an MPI session,
// from a barrier until rank 0 holds the assembled image; `ownSeconds` gets this process's
// render alone.
double renderFrame(Renderer& renderer, const View& view, const Integrator& integrator, Image& image,
                   FrameStats& stats, const MpiSession* mpi, double* ownSeconds = nullptr);

}  // namespace umvr
