// fork/exec job pool with a progress line.
#include "tools/scheduling/job_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

#include "core/base/progress_line.h"

namespace sdnav::tools {
namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn(const Job& job) {
  std::filesystem::create_directories(job.log.parent_path());
  const int fd = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open job log " + job.log.string());
  std::vector<char*> argv;
  for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd);
    throw std::runtime_error("fork failed for job " + job.label);
  }
  if (pid == 0) {  // child: only async-signal-safe calls until exec
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(fd);
  return pid;
}

// A descriptor that becomes readable when the child ends, so the pool sleeps until then instead of
// polling; -1 where the kernel has no pidfd_open (before Linux 5.3).
int exit_notice(pid_t pid) { return static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)); }

struct Running {
  size_t job;
  int notice;  // exit_notice(pid)
};

// The last line a failed job wrote (its error line), so the pool's one-line report says why; a
// job whose log stayed empty could not even write that (a full or read-only disk).
std::string last_log_line(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : 0;
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);  // a long log's last line is in its end
  std::string text(static_cast<size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(text.data(), tail);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const size_t from = text.find_last_of("\r\n");
  std::string line = from == std::string::npos ? text : text.substr(from + 1);
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line.empty() ? "its log is empty: could it be written?" : line;
}


using RunningJobs = std::map<pid_t, Running>;

// The exit code of a reaped child (128 + N after signal N, as a shell reports it).
int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// Moves every child that has ended from `running` into the report; true if any had.
bool reap_ended(RunningJobs& running, const std::vector<Job>& jobs, PoolReport& report) {
  bool reaped = false;
  for (auto it = running.begin(); it != running.end();) {
    int status = 0;
    if (::waitpid(it->first, &status, WNOHANG) != it->first) {
      ++it;
      continue;
    }
    const Job& job = jobs[it->second.job];
    const int code = exit_code(status);
    if (code == 0)
      ++report.succeeded;
    else
      report.failed.push_back(job.label + " (exit " + std::to_string(code) + ", log " + job.log.string() +
                              "): " + last_log_line(job.log));
    if (it->second.notice >= 0) ::close(it->second.notice);
    it = running.erase(it);
    reaped = true;
  }
  return reaped;
}

// Sleeps until a child ends, a stop signal interrupts the wait, or a second has passed (the
// progress line, and a signal that came just before the wait began).
void wait_for_an_exit(const RunningJobs& running) {
  std::vector<pollfd> notices;
  bool blind = false;  // a child without an exit notice: wake often enough to see it end
  for (const auto& [pid, r] : running) {
    notices.push_back({r.notice, POLLIN, 0});
    blind = blind || r.notice < 0;
  }
  ::poll(notices.data(), notices.size(), blind ? 50 : 1000);
}

// The pool's progress line, printed at most once a second. Work already done before the pool
// started (a resumed phase) does not count towards the speed.
class PoolProgress {
 public:
  PoolProgress(const std::string& phase, int parallel, const WorkDone& work_done, bool shown)
      : phase_(phase), parallel_(parallel), work_done_(work_done), shown_(shown),
        initial_(work_done ? std::min(work_done(), 0.999) : 0.0) {}

  void update(int done, int running, int left) {
    const auto now = Clock::now();
    if (!shown_ || now - last_print_ <= std::chrono::seconds(1)) return;
    const double fraction = work_done_ ? (work_done_() - initial_) / (1.0 - initial_) : -1.0;
    line_.show(progress_text(phase_, done, running, left, elapsed(), parallel_, fraction));
    last_print_ = now;
  }

  // The last line: all done, or (stopped) the line as it was.
  void finish(bool stopped, int jobs) {
    if (shown_ && !stopped) line_.show(progress_text(phase_, jobs, 0, 0, elapsed(), parallel_, 1.0), /*milestone=*/true);
    line_.finish();
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  const std::string& phase_;
  int parallel_;
  const WorkDone& work_done_;
  bool shown_;
  double initial_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_print_ = start_ - std::chrono::seconds(10);
  base::ProgressLine line_;
};

}  // namespace

std::string progress_text(const std::string& phase, int done, int running, int left, double elapsed, int parallel,
                          double fraction) {
  std::string eta = "?";
  if (fraction > 0.002) {
    eta = std::to_string(static_cast<long>(elapsed * (1 - fraction) / fraction + 0.5)) + " s";
  } else if (fraction < 0 && done > 0) {
    // Jobs of one phase cost about the same: the mean finished job's time, spread over the slots.
    const double per_job = elapsed * std::min(parallel, done + running) / done;
    const double remaining = per_job * (left + running * 0.5) / std::max(1, parallel);
    eta = std::to_string(static_cast<long>(remaining + 0.5)) + " s";
  }
  char text[160];
  std::snprintf(text, sizeof text, "%-10s done %3d  running %2d  left %3d  elapsed %5.0f s  ETA %s", phase.c_str(), done,
                running, left, elapsed, eta.c_str());
  return text;
}

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot resolve /proc/self/exe: " + ec.message());
  return p.string();
}

PoolReport run_jobs(const std::vector<Job>& jobs, int parallel, const std::string& phase, bool show_progress,
                    const WorkDone& work_done, const StopSignal& stop) {
  if (!kParallelJobsRange.contains(parallel))
    throw std::runtime_error(kParallelJobsRange.violation("parallel jobs", std::to_string(parallel)));
  PoolReport report;
  RunningJobs running;
  size_t next = 0;
  PoolProgress progress(phase, parallel, work_done, show_progress);
  while (next < jobs.size() || !running.empty()) {
    if (stop && !report.stopped_by) {
      report.stopped_by = stop();
      if (report.stopped_by) {
        next = jobs.size();  // start nothing more
        for (const auto& [pid, r] : running) ::kill(pid, report.stopped_by);
      }
    }
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const pid_t pid = spawn(jobs[next]);
      running[pid] = {next, exit_notice(pid)};
      ++next;
    }
    if (reap_ended(running, jobs, report)) continue;  // a free slot: start the next job at once
    const int done = report.succeeded + static_cast<int>(report.failed.size());
    progress.update(done, static_cast<int>(running.size()), static_cast<int>(jobs.size() - next));
    wait_for_an_exit(running);
  }
  progress.finish(report.stopped_by != 0, static_cast<int>(jobs.size()));
  return report;
}

}  // namespace sdnav::tools
