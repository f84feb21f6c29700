// The benchmark sub-commands of `sdnav bench`, one file each, and what they share.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/module.h"
#include "tools/cli/commands.h"

namespace sdnav::cli {

void add_bench_update(CLI::App& bench);  // bench_update.cpp
void add_bench_env(CLI::App& bench);     // bench_env.cpp

// CPU seconds of this thread: unlike wall time it does not grow when other processes share the core.
double thread_cpu_seconds();

// What `bench update` prints of a timed loop: the determinism fingerprint (the sum of the trained
// actor's parameters), the configuration with the build's level, then CPU and, last (as the
// anchors measure it), wall time per update.
void print_update_results(const core::Module& actor, const std::string& config, double cpu_us, double wall_us,
                          int updates);

// The anchors' update mirrored on core's engine (bench_anchor_update.cpp says why it is a copy).
void run_anchor_update_bench(int hidden, int batch, int updates, int warmup);

}  // namespace sdnav::cli
