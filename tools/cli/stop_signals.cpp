// SIGINT / SIGTERM as a request to stop at the next safe point (between training episodes, between
// pool polls) rather than an immediate death: a Slurm preemption or time limit, or a Ctrl-C,
// then leaves a checkpoint that --resume continues exactly.
#include <signal.h>

#include <csignal>

#include "tools/cli/commands.h"

namespace sdnav::cli {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void remember_signal(int signal) { g_stop_signal = signal; }

}  // namespace

void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = remember_signal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM}) ::sigaction(s, &action, nullptr);
}

int stop_signal() { return g_stop_signal; }

const char* signal_name(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal"; }

}  // namespace sdnav::cli
