// A child process that runs only while a test lets it: it starts held (stopped before it execs),
// and each slice continues it for a moment and stops it again, waiting until it has stopped. A test
// then counts its moments in what the child has done (rows written, an owner record), checked while
// it stands still, never in wall time raced against the child's own pace: on a loaded machine the
// child is slower, so it takes more slices, and it cannot reach its end between two checks unless
// one slice lasts longer than the rest of its run.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace sdnav::testing_cli {

class SteppedChild {
 public:
  // Starts `binary args...` with stdout and stderr into `log` (appended to when `append`), in a
  // process group of its own (signals go to the group: a command that starts children holds them
  // too), held before it runs a single instruction of `binary`.
  SteppedChild(const std::string& binary, const std::vector<std::string>& args, const std::filesystem::path& log,
               bool append = false) {
    std::vector<char*> argv = {const_cast<char*>(binary.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::raise(SIGSTOP);
      ::execv(binary.c_str(), argv.data());
      ::_exit(127);
    }
    ::setpgid(pid_, pid_);  // also from here, so the group exists before the first signal to it
    wait_for_stop();
  }
  SteppedChild(const SteppedChild&) = delete;
  SteppedChild& operator=(const SteppedChild&) = delete;
  ~SteppedChild() {
    if (exited_) return;
    ::kill(-pid_, SIGKILL);
    finish();
  }

  pid_t pid() const { return pid_; }
  bool exited() const { return exited_; }

  // Lets it run for about `seconds`, then holds it again; false once it has exited.
  bool run_for(double seconds) {
    if (exited_) return false;
    ::kill(-pid_, SIGCONT);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    ::kill(-pid_, SIGSTOP);
    wait_for_stop();
    return !exited_;
  }
  // Runs it in short slices until `reached()` holds while it is held (true), or it exits (false).
  bool run_until(const std::function<bool()>& reached) {
    while (!reached())
      if (!run_for(kSliceSeconds)) return reached();
    return true;
  }
  // Sends `signal` to it, lets it run to its end and returns its exit status (128 + N when signal N
  // ended it).
  int finish(int signal = 0) {
    if (!exited_) {
      if (signal != 0) ::kill(pid_, signal);
      ::kill(-pid_, SIGCONT);
      wait(0);
    }
    return status_;
  }

  static constexpr double kSliceSeconds = 0.002;

 private:
  void wait_for_stop() { wait(WUNTRACED); }
  void wait(int options) {
    int status = 0;
    pid_t got;
    while ((got = ::waitpid(pid_, &status, options)) < 0 && errno == EINTR) {
    }
    if (got != pid_ || WIFSTOPPED(status)) return;
    exited_ = true;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = -1;
};

}  // namespace sdnav::testing_cli
