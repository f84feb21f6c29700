// The benchmark sub-commands of `sdnav bench`, one file each.
#pragma once

#include <CLI/CLI.hpp>

#include "tools/cli/commands.h"

namespace sdnav::cli {

void add_bench_update(CLI::App& bench);  // bench_update.cpp
void add_bench_env(CLI::App& bench);     // bench_env.cpp

}  // namespace sdnav::cli
