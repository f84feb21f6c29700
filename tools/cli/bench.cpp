// sdnav bench: the parent of the speed benchmarks (update, env).
#include "tools/cli/bench.h"

namespace sdnav::cli {

void add_bench_commands(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Speed benchmarks; the last line printed is the measurement");
  bench->require_subcommand(1);
  add_bench_update(*bench);
  add_bench_env(*bench);
}

}  // namespace sdnav::cli
