#include "timed_frame.h"

#include <chrono>
#include <ctime>

namespace umvr {

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

TimedFrame prepareAndRender(Renderer& renderer, const Mesh& mesh, CountingResource& memory, const View& view,
                            const Integrator& integrator) {
  using Clock = std::chrono::steady_clock;
  TimedFrame frame;
  const auto t0 = Clock::now();
  renderer.prepare(mesh, memory);
  const auto t1 = Clock::now();
  frame.image = Image(view.imageWidth, view.imageHeight);
  renderer.render(view, integrator, frame.image, frame.stats);
  const auto t2 = Clock::now();
  frame.prepareSeconds = std::chrono::duration<double>(t1 - t0).count();
  frame.renderSeconds = std::chrono::duration<double>(t2 - t1).count();
  return frame;
}

}  // namespace umvr
