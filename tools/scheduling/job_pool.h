// Child processes of the sdnav binary run at most `parallel` at a time, with a progress line
// (done / running / left, ETA) on stderr. Parallelism lives here, across processes, never inside
// a numeric computation (docs/architecture.md, Determinism).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/base/setting_range.h"

namespace sdnav::tools {

// Processes at once (run_jobs checks `parallel` with it, `sdnav reproduce` its --jobs).
inline constexpr base::SettingRange kParallelJobsRange = base::SettingRange::at_least(1).whole_numbers();

struct Job {
  std::string label;              // shown when it fails
  std::vector<std::string> argv;  // argv[0] is the program path
  std::filesystem::path log;      // stdout and stderr of the child
};

struct PoolReport {
  int succeeded = 0;
  std::vector<std::string> failed;  // "label (exit N, log PATH)"
  int stopped_by = 0;               // the signal that stopped the pool early, or 0
};

// Fraction in [0, 1] of the phase's work done so far, read from the jobs' files (e.g. the rows of
// every episodes.csv), for an ETA before the first job ends. Empty: count finished jobs.
using WorkDone = std::function<double()>;

// The signal number once the pool should stop (SIGINT, SIGTERM), else 0.
using StopSignal = std::function<int()>;

// Runs every job; a failed job does not stop the others. `phase` names the progress line. When
// `stop` reports a signal, no further job starts, the running ones get that signal (a training
// run then checkpoints), and the pool returns once they have ended, with stopped_by set.
PoolReport run_jobs(const std::vector<Job>& jobs, int parallel, const std::string& phase, bool show_progress,
                    const WorkDone& work_done = {}, const StopSignal& stop = {});

// The progress line every scheduler shows on stderr (base::ProgressLine): done / running / left and
// an ETA from `fraction` of the work done (< 0: unknown, then from the mean finished job's time).
std::string progress_text(const std::string& phase, int done, int running, int left, double elapsed, int parallel,
                          double fraction);

// The running program's own path (/proc/self/exe), to spawn sdnav sub-commands.
std::string self_executable();

}  // namespace sdnav::tools
