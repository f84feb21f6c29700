// Runs the built sdnav binary (SDNAV_BINARY) with arguments and collects its exit status and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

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

}  // namespace sdnav::testing_cli
