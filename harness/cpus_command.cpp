// umvr cpus: how fast each CPU this process may use is, alone and with all of them busy, and
// so the speedup a perfectly parallel frame could reach here (the scaling report's ceiling);
// how fast the host serves each one memory, and how many instructions a cycle each one issues
// (the matrix's second and third probes, cpu_choice.h: the last is slow on a core shared with a
// busy neighbour).
// On a virtual machine the host may serve one virtual CPU more slowly than another, or slow
// both when both are busy: a thread-scaling target is then out of any renderer's reach, and
// this says by how much.
#include <iomanip>
#include <iostream>

#include "commands.h"
#include "cpu_choice.h"
#include "json_report.h"

namespace umvr {
namespace {

void addCpusCommand(CLI::App& root, CommandList& commands) {
  struct Args {
    int tries = 5;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* app = root.add_subcommand(
      "cpus",
      "Time a fixed probe on each allowed CPU alone and on all at once (the speedup this machine allows), and a "
      "memory probe and a throughput probe alone (a host slow to serve memory; a core shared with a busy neighbour)");
  app->add_option("--tries", args->tries, "Probes per CPU, the best counted (about 15 ms each; the memory probe about 25 ms, the throughput probe 16 ms)")
      ->check(CLI::Range(1, 1000));
  app->add_flag("--json", args->json, "Print one JSON object");
  commands.emplace_back(app, [args]() {
    const std::vector<int> cpus = allowedCpus();
    const std::vector<double> alone = probeCpus(cpus, args->tries);
    const std::vector<double> together = probeCpusTogether(cpus, args->tries);
    const std::vector<double> memory = probeCpus(cpus, args->tries, ProbeKind::Memory);
    const std::vector<double> throughput = probeCpus(cpus, args->tries, ProbeKind::Throughput);
    const double ceiling = parallelCeiling(alone, together);
    if (args->json) {
      const nlohmann::json j = {{"cpus", cpus},         {"aloneSeconds", alone},   {"togetherSeconds", together},
                                {"memorySeconds", memory}, {"throughputSeconds", throughput},
                                {"ceiling", ceiling},      {"tries", args->tries}};
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "cpu   alone ms   together ms   memory ms   throughput ms\n" << std::fixed << std::setprecision(2);
    for (std::size_t k = 0; k < cpus.size(); ++k)
      std::cout << std::setw(3) << cpus[k] << std::setw(11) << alone[k] * 1e3 << std::setw(14) << together[k] * 1e3
                << std::setw(12) << memory[k] * 1e3 << std::setw(16) << throughput[k] * 1e3 << "\n";
    std::cout << "ceiling on " << cpus.size() << " CPUs: " << ceiling
              << "x (the probe's speedup on all of them over one thread on the fastest)\n";
    return 0;
  });
}

const CommandRegistrar kRegistrar(60, "cpus", addCpusCommand);

}  // namespace
}  // namespace umvr
