// `sdnav bench env`: the contract of its output (last line `steps_per_second <float>`) and of its
// errors (one line naming the bad value, exit status 2: a usage error). Speed itself is measured, not tested.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

struct CliRun {
  std::string out;
  int status = -1;
};

CliRun run(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string(SDNAV_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int s = pclose(pipe);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

std::string last_line(const std::string& text) {
  const size_t end = text.find_last_not_of('\n');
  const size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

TEST(BenchEnvCli, LastLineIsStepsPerSecond) {
  for (const char* env : {"ENV-I", "ENV-IV"}) {
    const CliRun r = run(std::string("bench env --env ") + env + " --steps 20000");
    ASSERT_EQ(r.status, 0) << r.out;
    const std::string line = last_line(r.out);
    double rate = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "steps_per_second %lf", &rate), 1) << line;
    EXPECT_GT(rate, 0.0);
    EXPECT_NE(r.out.find(std::string("env ") + env + " steps 20000"), std::string::npos) << r.out;
  }
}

TEST(BenchEnvCli, UnknownEnvironmentIsOneLineError) {
  const CliRun r = run("bench env --env ENV-IX --steps 10");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("ENV-IX"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << r.out;
}

}  // namespace
