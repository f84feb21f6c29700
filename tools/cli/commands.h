// The sdnav sub-commands. Each add_* function lives in its own file in tools/cli/,
// declares its options on the given CLI11 app and sets the callback that runs it.
// A command reports failure by throwing; main() turns that into one line and exit 1.
#pragma once

#include <CLI/CLI.hpp>

namespace sdnav::cli {

void add_bench_commands(CLI::App& app);  // sdnav bench update|env
void add_act_command(CLI::App& app);     // sdnav act (batch inference from a model file)

}  // namespace sdnav::cli
