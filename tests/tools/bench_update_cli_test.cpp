// `sdnav --version` names the build's level; `sdnav bench update --agent` runs the real update,
// deterministically, and ends with the documented line. Speed itself is not tested here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <string>

#include "core/isa.h"

namespace {

struct CliRun {
  int status;
  std::string output;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(SDNAV_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  return {pclose(pipe), out};
}

std::string line_starting(const std::string& text, const std::string& key) {
  const std::regex line("(^|\n)" + key + " ([^\n]*)");
  std::smatch m;
  return std::regex_search(text, m, line) ? m[2].str() : "<none>";
}

TEST(VersionFlag, NamesTheInstructionSetLevel) {
  const CliRun r = run("--version");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(line_starting(r.output, "instruction-set level"), sdnav::core::isa_level()) << r.output;
}

TEST(BenchUpdateAgent, IsDeterministicAndEndsWithTheMeasurement) {
  for (const char* agent : {"sddpg", "td3"}) {
    const std::string args = std::string("bench update --agent ") + agent + " --updates 4 --warmup 2 --fill 300";
    const CliRun first = run(args), second = run(args);
    ASSERT_EQ(first.status, 0) << first.output;
    EXPECT_TRUE(std::regex_search(first.output, std::regex("\nus_per_update [0-9.]+\n$"))) << first.output;
    EXPECT_NE(line_starting(first.output, "config").find(std::string("agent=") + agent), std::string::npos);
    EXPECT_EQ(line_starting(first.output, "actor_parameter_sum"), line_starting(second.output, "actor_parameter_sum"));
  }
}

TEST(BenchUpdateAgent, AnUnknownAgentIsOneLineAndNonZero) {
  const CliRun r = run("bench update --agent ppo");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace
