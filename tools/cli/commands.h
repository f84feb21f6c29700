// The sdnav sub-commands. Each add_* function lives in its own file in tools/cli/,
// declares its options on the given CLI11 app and sets the callback that runs it.
// A command reports failure by throwing; main() turns that into one line and exit status 1, or 2
// for a usage error (tools/cli/flags.h).
#pragma once

#include <CLI/CLI.hpp>

namespace sdnav::cli {

void add_bench_commands(CLI::App& app);  // sdnav bench update|env
void add_act_command(CLI::App& app);     // sdnav act (batch inference from a model file)
void add_train_command(CLI::App& app);   // sdnav train
void add_config_command(CLI::App& app);  // sdnav config
void add_eval_command(CLI::App& app);       // sdnav eval (missions x scenes, sweeps)
void add_figures_command(CLI::App& app);    // sdnav figures (paper figures and tables)
void add_reproduce_command(CLI::App& app);  // sdnav reproduce (train, evaluate, draw)

}  // namespace sdnav::cli
