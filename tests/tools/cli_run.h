// Runs the built sdnav binary (SDNAV_BINARY) with arguments and collects its exit status and output;
// or starts it as a child process, for tests that run several at once, stop or kill them.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sdnav::testing_cli {

struct CliRun {
  int status = -1;  // exit status; -1 when killed by a signal
  std::string out, err;
  int err_lines() const {
    int n = 0;
    for (char c : err) n += c == '\n';
    return n;
  }
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Arguments are single-quoted for the shell, so they reach sdnav exactly as given.
inline CliRun run_sdnav(const std::vector<std::string>& args) {
  const std::filesystem::path base =
      std::filesystem::temp_directory_path() / ("sdnav_cli_run_" + std::to_string(::getpid()));
  std::string cmd = std::string("'") + SDNAV_BINARY + "'";
  for (const std::string& a : args) cmd += " '" + a + "'";
  cmd += " >'" + base.string() + ".out' 2>'" + base.string() + ".err'";
  const int s = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  std::filesystem::remove(base.string() + ".out");
  std::filesystem::remove(base.string() + ".err");
  return r;
}

// Starts sdnav with stdout and stderr into `log`, in a process group of its own (for a command
// that starts children: signal them all with kill(-pid, ...)).
inline pid_t start_sdnav(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<char*> argv = {const_cast<char*>(SDNAV_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execv(SDNAV_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

// The exit status of a started child, 128 + N when signal N ended it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace sdnav::testing_cli
