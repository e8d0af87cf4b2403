#include "run_args.h"

#include <sstream>

namespace umvr {

void addRunOptions(CLI::App& app, RunArgs& a) {
  app.add_option("--algorithm", a.algorithm, "Algorithm (registry key)");
  app.add_option("--dataset", a.dataset, "Dataset name recorded in the result (label only)");
  addMeshOptions(app, a.scene);
  addViewOptions(app, a.scene);
  app.add_option("--option", a.options, algorithmOptionHelp());
  app.add_option("--threads", a.threads, "Render threads")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("--repeat", a.repeat, "Frames rendered; median and min kept")->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--counters", a.counters,
                 "perf (hardware counters around the render, when the machine has them), cachegrind "
                 "(re-run under valgrind's cache simulator, labelled simulated), none")
      ->check(CLI::IsMember({"perf", "cachegrind", "none", "valgrind-inside"}))
      ->capture_default_str();
  app.add_option("--out", a.out, "Result JSON (written atomically)")->required();
  app.add_option("--image", a.image, "Also save the last frame (.png, .exr, .pfm, .tif)");
  app.add_flag("--load-only", a.loadOnly, "Load the mesh and exit (the peak-RSS baseline)");
  app.add_flag("--statistics", a.statistics,
               "After the timed frames, render one more, untimed and uncounted, with the renderer's costly "
               "statistics on (VF-Ray's and EME-Ray's face-creation histograms); the frame statistics reported are its");
  // Test hooks: an empty group hides them from --help.
  app.add_option("--selftest-allocate", a.selftestAllocateBytes, "Allocate and touch BYTES, then exit")
      ->group("")
      ->each([&a](const std::string&) { a.selftestAllocate = true; });
  app.add_flag("--selftest-crash", a.selftestCrash, "Die of SIGSEGV after loading")->group("");
  app.add_option("--selftest-sleep", a.selftestSleepSeconds, "Sleep before rendering")->group("");
}

std::vector<std::string> toArgv(const RunArgs& a) {
  std::vector<std::string> v = {"run"};
  auto add = [&v](const std::string& flag, const std::string& value) {
    if (!value.empty()) v.insert(v.end(), {flag, value});
  };
  const SceneArgs& s = a.scene;
  add("--algorithm", a.algorithm);
  add("--dataset", a.dataset);
  add("--mesh", s.mesh);
  add("--q", s.qFile);
  add("--scalar", s.scalar);
  add("--split", s.split);
  if (s.meshOrder != "input") add("--mesh-order", s.meshOrder);
  add("--size", s.size);
  add("--dir", s.dir);
  add("--up", s.up);
  add("--center", s.center);
  // Zero is every number's default: left out.
  auto addNumber = [&add](const std::string& flag, double x) {
    if (x == 0) return;
    std::ostringstream text;
    text.precision(17);
    text << x;
    add(flag, text.str());
  };
  addNumber("--width", s.width);
  addNumber("--azimuth", s.azimuthDeg);
  addNumber("--elevation", s.elevationDeg);
  add("--tf", s.tf);
  add("--tf-range", s.tfRange);
  if (s.tfUnitDistance != 1) addNumber("--tf-unit-distance", s.tfUnitDistance);
  add("--integrator", s.integrator);
  if (s.earlyTermination) v.push_back("--early-termination");
  for (const auto& o : a.options) add("--option", o);
  add("--threads", std::to_string(a.threads));
  add("--repeat", std::to_string(a.repeat));
  add("--counters", a.counters);
  add("--out", a.out);
  add("--image", a.image);
  if (a.loadOnly) v.push_back("--load-only");
  if (a.statistics) v.push_back("--statistics");
  if (a.selftestAllocate) add("--selftest-allocate", std::to_string(a.selftestAllocateBytes));
  if (a.selftestCrash) v.push_back("--selftest-crash");
  if (a.selftestSleepSeconds > 0) add("--selftest-sleep", std::to_string(a.selftestSleepSeconds));
  return v;
}

nlohmann::json parametersJson(const RunArgs& a) {
  const SceneArgs& s = a.scene;
  nlohmann::json options = nlohmann::json::object();
  for (const auto& kv : a.options) {
    const auto eq = kv.find('=');
    options[kv.substr(0, eq)] = eq == std::string::npos ? "" : kv.substr(eq + 1);
  }
  return {{"algorithm", a.algorithm},
          {"dataset", a.dataset},
          {"options", options},
          {"mesh", s.mesh},
          {"q", s.qFile},
          {"scalar", s.scalar},
          {"split", s.split},
          {"meshOrder", s.meshOrder},
          {"size", s.size},
          {"dir", s.dir},
          {"up", s.up},
          {"center", s.center},
          {"viewWidth", s.width},
          {"azimuthDeg", s.azimuthDeg},
          {"elevationDeg", s.elevationDeg},
          {"tf", s.tf},
          {"tfRange", s.tfRange},
          {"tfUnitDistance", s.tfUnitDistance},
          {"integrator", s.integrator},
          {"earlyTermination", s.earlyTermination},
          {"threads", a.threads},
          {"repeat", a.repeat},
          {"counters", a.counters},
          {"loadOnly", a.loadOnly},
          {"statistics", a.statistics}};
}

}  // namespace umvr
