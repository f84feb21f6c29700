// The sdnav sub-commands. Each add_* function lives in its own file in tools/cli/,
// declares its options on the given CLI11 app and sets the callback that runs it.
// A command reports failure by throwing; main() turns that into one line and exit status 1, or 2
// for a usage error (tools/cli/flags.h).
#pragma once

#include <CLI/CLI.hpp>

#include <csignal>
#include <stdexcept>
#include <string>

namespace sdnav::cli {

// A command stopped by SIGINT or SIGTERM after leaving its work resumable: main() prints the
// message and exits with the shell's convention, 128 + the signal (130, 143).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int exit_status() const { return 128 + signal_; }

 private:
  int signal_;
};

// SIGINT and SIGTERM no longer end the process; stop_signal() then returns the signal's number
// (0 while none arrived), for the command to stop at its next safe point.
void catch_stop_signals();
int stop_signal();
const char* signal_name(int signal);  // "SIGTERM"

void add_bench_commands(CLI::App& app);  // sdnav bench update|env
void add_act_command(CLI::App& app);     // sdnav act (batch inference from a model file)
void add_train_command(CLI::App& app);   // sdnav train
void add_config_command(CLI::App& app);  // sdnav config
void add_eval_command(CLI::App& app);       // sdnav eval (missions x scenes, sweeps)
void add_figures_command(CLI::App& app);    // sdnav figures (paper figures and tables)
void add_reproduce_command(CLI::App& app);  // sdnav reproduce (train, evaluate, draw)

}  // namespace sdnav::cli
