#include "timed_frame.h"

#include <chrono>
#include <ctime>

namespace umvr {

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

namespace {
using Clock = std::chrono::steady_clock;
double secondsBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

double renderFrame(Renderer& renderer, const View& view, const Integrator& integrator, Image& image,
                   FrameStats& stats, const MpiSession* mpi, double* ownSeconds) {
  image.clear();
  if (mpi) mpi->barrier();
  const auto t0 = Clock::now();
  renderer.render(view, integrator, image, stats);
  const auto t1 = Clock::now();
  if (mpi) mpi->assembleOnRoot(image);
  const auto t2 = Clock::now();
  if (ownSeconds) *ownSeconds = secondsBetween(t0, t1);
  return secondsBetween(t0, t2);
}

TimedFrame prepareAndRender(Renderer& renderer, const Mesh& mesh, CountingResource& memory, const View& view,
                            const Integrator& integrator, const MpiSession* mpi) {
  TimedFrame frame;
  const auto t0 = Clock::now();
  renderer.prepare(mesh, memory);
  frame.prepareSeconds = secondsBetween(t0, Clock::now());
  frame.image = Image(view.imageWidth, view.imageHeight);
  frame.renderSeconds = renderFrame(renderer, view, integrator, frame.image, frame.stats, mpi, &frame.ownRenderSeconds);
  return frame;
}

}  // namespace umvr
