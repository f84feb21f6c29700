// sdnav bench: the parent of the speed benchmarks (update, env), and their shared measurements.
#include "tools/cli/bench.h"

#include <cstdio>
#include <ctime>

#include "core/isa.h"

namespace sdnav::cli {

void add_bench_commands(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Speed benchmarks; the last line printed is the measurement");
  bench->require_subcommand(1);
  add_bench_update(*bench);
  add_bench_env(*bench);
}

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void print_update_results(const core::Module& actor, const std::string& config, double cpu_us, double wall_us,
                          int updates) {
  // Equal across runs of one build (determinism), different between instruction-set levels (FMA,
  // vector width).
  double checksum = 0.0;
  for (const core::Tensor& p : actor.parameters()) checksum += p.value().cast<double>().sum();
  std::printf("actor_parameter_sum %.17g\n", checksum);
  std::printf("config %s isa=%s\n", config.c_str(), core::isa_level());
  // Wall time last, as the anchors measure it; CPU time is the fairer number on a shared machine.
  std::printf("cpu_us_per_update %.1f\n", cpu_us / updates);
  std::printf("us_per_update %.1f\n", wall_us / updates);
}

}  // namespace sdnav::cli
