// sbatch / squeue / sacct driven from C++: task files, submission, waiting, failure reports.
#include "tools/scheduling/slurm.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/base/csv.h"
#include "core/base/files.h"
#include "core/base/progress_line.h"

namespace sdnav::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Seconds of warning before a task's time limit (sbatch --signal): a training run finishes its
// episode and writes its checkpoint well within it, and Slurm delivers the signal up to a minute late.
constexpr int kWarningSeconds = 180;

// The task script (task file, status folder). Line SLURM_ARRAY_TASK_ID+1 of the task file is `'label' 'log' program args...`;
// the program's output is appended to its log, its exit status written to STATUS/ARRAY_TASK.exit.
// USR1 arrives ahead of the time limit: the task is asked to stop (a training run checkpoints) and
// requeued, and resumes. TERM (scancel, preemption) is passed on the same way, without a requeue.
constexpr const char* kTaskScript = R"SH(#!/bin/bash
# Written by `sdnav reproduce --scheduler slurm` (docs/cluster.md): runs one task of a job array.
set -u
task_file=$1 status_dir=$2
id=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}
line=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$task_file") && [ -n "$line" ] || { echo "sdnav task $id: no line in $task_file" >&2; exit 1; }
eval "set -- $line"
label=$1 log=$2
shift 2
if ! { mkdir -p "$(dirname "$log")" && rm -f "$status_dir/$id.exit" && echo "$SLURM_JOB_ID" > "$status_dir/$id.started"; } 2>/dev/null; then
  echo "sdnav task $id: cannot write $status_dir on $(hostname): the output folder must be on a filesystem every node can write" >&2
  exit 1
fi
echo "== $label: job $id ($SLURM_JOB_ID) on $(hostname), $(date -u +%FT%TZ)" >> "$log"
requeue=0
trap 'requeue=1; kill -TERM "$child" 2>/dev/null' USR1
trap 'kill -TERM "$child" 2>/dev/null' TERM INT
"$@" >> "$log" 2>&1 &
child=$!
while kill -0 "$child" 2>/dev/null; do wait "$child"; done  # a trapped signal ends `wait` early
wait "$child"
status=$?
if [ "$requeue" = 1 ] && [ "$status" -ne 0 ]; then
  echo "== $label: stopped ahead of the time limit, requeued" >> "$log"
  scontrol requeue "$id" && exit "$status"
fi
echo "$status" > "$status_dir/$id.exit"
exit "$status"
)SH";

struct CommandResult {
  int status = 0;
  std::string output;  // stdout and stderr together
};

// Runs a program found on PATH and collects its output.
CommandResult run_command(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed running " + argv[0]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed running " + argv[0]);
  if (pid == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    ::dup2(pipe_fds[1], STDERR_FILENO);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  CommandResult r;
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(pipe_fds[0], buf, sizeof buf);
    if (n > 0) r.output.append(buf, static_cast<size_t>(n));
    if (n == 0 || (n < 0 && errno != EINTR)) break;
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// A command's output as one line (sbatch's messages passed through verbatim, line breaks aside).
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at)) text.replace(at, 1, "; ");
  return text;
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The words of a line written by shell_quote (only single-quoted words and their '\'' escapes).
std::vector<std::string> shell_words(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool quoted = false, in_word = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '\'') quoted = false;
      else word += c;
    } else if (c == '\'') {
      quoted = in_word = true;
    } else if (c == '\\' && i + 1 < line.size()) {
      word += line[++i];
    } else if (c == ' ') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

struct Task {
  std::string phase, label;
  fs::path log;
  std::string array_id;
  int index = 0;
  std::string id() const { return array_id + "_" + std::to_string(index); }
};

// Every task of every array submitted into this folder, from submitted.tsv and the task files.
std::vector<Task> submitted_tasks(const fs::path& state) {
  std::vector<Task> tasks;
  const fs::path submitted = state / "submitted.tsv";
  const std::string text = fs::exists(submitted) ? base::read_file_bytes(submitted.string()) : "";
  for (const base::CsvLine& line : base::csv_lines(text, '\t')) {
    if (line.fields.size() != 3) continue;
    const std::string& phase = line.fields[0];
    const std::string& array_id = line.fields[1];
    std::ifstream file(state / line.fields[2]);
    int index = 0;
    for (std::string task; std::getline(file, task); ++index) {
      const std::vector<std::string> words = shell_words(task);
      if (words.size() >= 2) tasks.push_back({phase, words[0], words[1], array_id, index});
    }
  }
  return tasks;
}

// "ARRAY_TASK" -> state (PENDING, RUNNING, ...) of this user's queued and running array tasks.
// A controller that is briefly unreachable (a restart, a busy moment) gets a few more tries.
std::map<std::string, std::string> queued_tasks() {
  CommandResult r;
  for (int attempt = 0; attempt < 5; ++attempt) {
    r = run_command({"squeue", "--me", "--array", "--noheader", "--format=%F_%K %T"});
    if (r.status == 0) break;
    std::this_thread::sleep_for(std::chrono::seconds(3));
  }
  if (r.status != 0) throw std::runtime_error("squeue failed: " + one_line(r.output));
  std::map<std::string, std::string> out;
  std::stringstream lines(r.output);
  for (std::string id, state; lines >> id >> state;) out[id] = state;
  return out;
}

std::string read_word(const fs::path& p) {
  std::ifstream in(p);
  std::string w;
  in >> w;
  return w;
}

// "STATE (exit X:Y)" from sacct: the accounting database where there is one, else the
// job-completion log (`sacct --completion`, which knows jobs by their own id, not the array's).
std::string sacct_state(const Task& t, const fs::path& status_dir) {
  const auto parse = [](const std::string& output, const std::string& id) -> std::string {
    for (const base::CsvLine& line : base::csv_lines(output, '|'))
      if (line.fields.size() == 3 && line.fields[0] == id) return line.fields[1] + " (exit " + line.fields[2] + ")";
    return "";
  };
  const std::string format = "--format=JobID,State,ExitCode";
  std::string s = parse(run_command({"sacct", "--noheader", "--parsable2", "-X", format, "--jobs", t.id()}).output, t.id());
  const std::string raw = read_word(status_dir / (t.id() + ".started"));
  if (s.empty() && !raw.empty())
    s = parse(run_command({"sacct", "--completion", "--noheader", "--parsable2", format, "--jobs", raw}).output, raw);
  return s.empty() ? "ended" : s;
}

std::string submit(const fs::path& root, const std::string& phase, const std::vector<Job>& jobs,
                   const std::vector<std::string>& after, const SlurmOptions& o) {
  const fs::path state = root / "slurm";
  char stamp[64];
  std::snprintf(stamp, sizeof stamp, "%s-%ld-%d.tasks", phase.c_str(), static_cast<long>(std::time(nullptr)),
                static_cast<int>(::getpid()));
  std::string lines;
  for (const Job& j : jobs) {
    std::string line = shell_quote(j.label) + " " + shell_quote(j.log.string());
    for (const auto& a : j.argv) line.append(" ").append(shell_quote(a));
    lines += line + "\n";
  }
  base::write_file_atomic((state / stamp).string(), lines);
  std::vector<std::string> argv = {"sbatch", "--parsable", "--job-name=sdnav-" + phase,
                                   "--array=0-" + std::to_string(jobs.size() - 1),
                                   "--output=" + (root / "logs" / "slurm" / ("sdnav-" + phase + "_%A_%a.out")).string(),
                                   "--open-mode=append", "--requeue", "--signal=B:USR1@" + std::to_string(kWarningSeconds),
                                   "--kill-on-invalid-dep=yes", "--cpus-per-task=1", "--chdir=" + root.string()};
  if (!after.empty()) {
    std::string dep = "--dependency=afterok";
    for (const auto& id : after) dep += ":" + id;
    argv.push_back(dep);
  }
  if (!o.partition.empty()) argv.push_back("--partition=" + o.partition);
  if (!o.time.empty()) argv.push_back("--time=" + o.time);
  if (!o.account.empty()) argv.push_back("--account=" + o.account);
  for (const std::string& a : {(state / "task.sh").string(), (state / stamp).string(), (state / "tasks").string()})
    argv.push_back(a);
  const CommandResult r = run_command(argv);
  std::string id;  // --parsable prints "ID" or "ID;CLUSTER", possibly after warnings
  std::stringstream printed(r.output);
  for (std::string line; std::getline(printed, line);) {
    const std::string first = line.substr(0, line.find(';'));
    if (!first.empty() && first.find_first_not_of("0123456789") == std::string::npos) id = first;
  }
  if (r.status != 0 || id.empty())
    throw std::runtime_error(one_line(r.output.empty() ? "sbatch exited with " + std::to_string(r.status) : r.output));
  base::append_to_file((state / "submitted.tsv").string(), phase + '\t' + id + '\t' + stamp + '\n');
  return id;
}

// The folder a run's Slurm state lives in (DIR/slurm), with the task script written into it.
void prepare_state(const fs::path& root) {
  const fs::path state = root / "slurm";
  fs::create_directories(state / "tasks");
  fs::create_directories(root / "logs" / "slurm");
  base::write_file_atomic((state / "task.sh").string(), kTaskScript);
  fs::permissions(state / "task.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

// Tasks of earlier submissions still queued or running: they are waited for, not submitted again.
std::vector<Task> tasks_in_flight(const fs::path& state) {
  const std::map<std::string, std::string> queued = queued_tasks();
  std::vector<Task> tracked;
  for (const Task& t : submitted_tasks(state))
    if (queued.count(t.id())) tracked.push_back(t);
  return tracked;
}

// The tracked tasks of one phase: their labels and the arrays they belong to.
struct PhaseInFlight {
  std::set<std::string> labels, arrays;
};

PhaseInFlight phase_in_flight(const std::string& phase, const std::vector<Task>& tracked) {
  PhaseInFlight in_flight;
  for (const Task& t : tracked) {
    if (t.phase != phase) continue;
    in_flight.labels.insert(t.label);
    in_flight.arrays.insert(t.array_id);
  }
  return in_flight;
}

// The jobs of `phase` to submit now: those not in flight. A phase that follows new work (the
// figures job) is submitted whole when an earlier phase has new work, or has tasks in flight and
// this phase has none; an older submission of it still queued is then cancelled (it would draw
// before the new work is in).
std::vector<Job> jobs_to_submit(const SlurmPhase& phase, bool new_work, bool after_earlier_phases,
                                PhaseInFlight& in_flight, std::vector<Task>& tracked) {
  std::vector<Job> todo;
  if (!phase.after_new_work) {
    for (const Job& j : phase.jobs)
      if (!in_flight.labels.count(j.label)) todo.push_back(j);
    return todo;
  }
  if (new_work || (after_earlier_phases && in_flight.labels.empty())) todo = phase.jobs;
  if (!todo.empty() && !in_flight.labels.empty()) {
    std::vector<std::string> cancel = {"scancel"};
    cancel.insert(cancel.end(), in_flight.arrays.begin(), in_flight.arrays.end());
    run_command(cancel);
    std::erase_if(tracked, [&](const Task& t) { return t.phase == phase.name; });
    in_flight.arrays.clear();
  }
  return todo;
}

// Submits every phase's missing jobs, each array depending on the arrays of the phases before it,
// and tracks their tasks.
void submit_phases(const fs::path& root, const std::vector<SlurmPhase>& phases, const SlurmOptions& options,
                   std::vector<Task>& tracked, SlurmReport& report) {
  std::vector<std::string> earlier;  // array ids the next phase depends on
  bool new_work = false;
  for (const SlurmPhase& phase : phases) {
    PhaseInFlight in_flight = phase_in_flight(phase.name, tracked);
    const std::vector<Job> todo = jobs_to_submit(phase, new_work, !earlier.empty(), in_flight, tracked);
    std::vector<std::string> arrays(in_flight.arrays.begin(), in_flight.arrays.end());
    if (!todo.empty()) {
      const std::string id = submit(root, phase.name, todo, earlier, options);
      for (size_t i = 0; i < todo.size(); ++i)
        tracked.push_back({phase.name, todo[i].label, todo[i].log, id, static_cast<int>(i)});
      report.submitted.push_back(phase.name + " " + id + " (" + std::to_string(todo.size()) + " task" +
                                 (todo.size() == 1 ? ")" : "s)"));
      arrays.push_back(id);
      new_work = true;
    }
    earlier.insert(earlier.end(), arrays.begin(), arrays.end());
  }
}

// A phase's tracked tasks by state: done (no longer in the queue), running, left (queued).
struct TaskCounts {
  int done = 0, running = 0, left = 0;
};

TaskCounts count_tasks(const std::string& phase, const std::vector<Task>& tracked,
                       const std::map<std::string, std::string>& queued) {
  TaskCounts counts;
  for (const Task& t : tracked) {
    if (t.phase != phase) continue;
    const auto q = queued.find(t.id());
    if (q == queued.end())
      ++counts.done;
    else if (q->second == "RUNNING")
      ++counts.running;
    else
      ++counts.left;
  }
  return counts;
}

// The first phase with tasks still queued or running, and its counts; nullptr when none is left.
const SlurmPhase* current_phase(const std::vector<SlurmPhase>& phases, const std::vector<Task>& tracked,
                                TaskCounts& counts) {
  const std::map<std::string, std::string> queued = queued_tasks();
  for (const SlurmPhase& p : phases) {
    counts = count_tasks(p.name, tracked, queued);
    if (counts.running + counts.left > 0) return &p;
  }
  return nullptr;
}

// Waits until no tracked task is queued or running, with the progress line of the current phase;
// returns the signal that stopped the wait early, or 0.
int wait_for_tasks(const std::vector<SlurmPhase>& phases, const std::vector<Task>& tracked, bool show_progress,
                   const StopSignal& stop) {
  const auto start = Clock::now();
  std::map<std::string, double> initial;  // work done before this wait, per phase
  for (const SlurmPhase& p : phases) initial[p.name] = p.work_done ? std::min(p.work_done(), 0.999) : 0.0;
  std::string shown;
  base::ProgressLine line;
  int stopped_by = 0;
  while (true) {
    stopped_by = stop ? stop() : 0;
    if (stopped_by) break;
    TaskCounts counts;
    const SlurmPhase* phase = current_phase(phases, tracked, counts);
    if (!phase) break;
    if (show_progress) {
      if (!shown.empty() && shown != phase->name) line.finish();
      const double base = initial[phase->name];
      const double fraction = phase->work_done ? (phase->work_done() - base) / (1.0 - base) : -1.0;
      line.show(progress_text(phase->name, counts.done, counts.running, counts.left,
                              std::chrono::duration<double>(Clock::now() - start).count(), std::max(1, counts.running),
                              fraction));
      shown = phase->name;
    }
    for (int i = 0; i < 20 && !(stop && stop()); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  line.finish();
  return stopped_by;
}

// "label: job 12_3 FAILED (exit 1:0), log PATH" for a task that did not succeed.
std::string failure_line(const fs::path& root, const Task& t, const std::string& task_state, bool started) {
  std::string what = t.label + ": job " + t.id() + " " + task_state;
  if (started) return what + ", log " + t.log.string();
  return what + " before its task started (is " + root.string() + " on a filesystem every node can write?), log " +
         (root / "logs" / "slurm" / ("sdnav-" + t.phase + "_" + t.array_id + "_" + std::to_string(t.index) + ".out"))
             .string();
}

// Outcomes: a task succeeded when its script recorded exit 0, or when sacct says COMPLETED (a
// network filesystem may show the node's new file late). One that never started, after a failure
// in an earlier phase, was cancelled for its dependency and is only counted.
void collect_outcomes(const fs::path& root, const std::vector<SlurmPhase>& phases, const std::vector<Task>& tracked,
                      SlurmReport& report) {
  const fs::path status_dir = root / "slurm" / "tasks";
  bool earlier_failed = false;
  for (const SlurmPhase& p : phases) {
    bool failed_here = false;
    for (const Task& t : tracked) {
      if (t.phase != p.name || read_word(status_dir / (t.id() + ".exit")) == "0") continue;
      const std::string task_state = sacct_state(t, status_dir);
      if (task_state.rfind("COMPLETED", 0) == 0) continue;
      const bool started = fs::exists(status_dir / (t.id() + ".started"));
      if (!started && earlier_failed) {
        ++report.not_run;
        continue;
      }
      failed_here = true;
      report.failed.push_back(failure_line(root, t, task_state, started));
    }
    earlier_failed = earlier_failed || failed_here;
  }
}

}  // namespace

void require_slurm_commands() {
  for (const char* program : {"sbatch", "squeue", "sacct", "scontrol"})
    if (!on_path(program))
      throw std::runtime_error(std::string("--scheduler slurm needs the Slurm client commands, but ") + program +
                               " is not on PATH");
}

SlurmReport run_on_slurm(const fs::path& root, const std::vector<SlurmPhase>& phases, const SlurmOptions& options,
                         bool no_wait, bool show_progress, const StopSignal& stop) {
  require_slurm_commands();
  prepare_state(root);
  std::vector<Task> tracked = tasks_in_flight(root / "slurm");
  SlurmReport report;
  submit_phases(root, phases, options, tracked, report);
  report.anything_to_do = !tracked.empty();
  if (no_wait || tracked.empty()) return report;
  report.stopped_by = wait_for_tasks(phases, tracked, show_progress, stop);
  if (!report.stopped_by) collect_outcomes(root, phases, tracked, report);
  return report;
}

}  // namespace sdnav::tools
