// Every numeric flag of every sdnav command, walked through bad values (negative, zero where it is
// not allowed, a fraction for a whole number, too big, not a number): each is refused while the
// command line is parsed, with exit status 2, one stderr line naming the flag and its range in the
// words of the setting's range (the config key's), and no work done (no output file or folder, nothing
// on stdout). `sdnav <command> --help` lists every numeric flag with its range.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "core/base/setting_range.h"
#include "nets/training/run_config.h"
#include "tests/tools/cli_run.h"
#include "tools/scheduling/job_pool.h"
#include "tools/eval/missions.h"

namespace sdnav {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliRun;
using testing_cli::run_sdnav;

const base::SettingRange kWholeAtLeastOne = base::SettingRange::at_least(1).whole_numbers();
const base::SettingRange kWholeAtLeastZero = base::SettingRange::at_least(0).whole_numbers();
const base::SettingRange kWidth = base::SettingRange::closed(1, 4096).whole_numbers();

struct NumericFlag {
  std::string flag;
  base::SettingRange range;
  std::vector<std::string> bad;  // values the range refuses
};

struct Command {
  std::string name;                  // as in `sdnav <name> --help`
  std::vector<std::string> base;     // a command line that would run (and do work) without the bad flag
  std::vector<fs::path> not_created;  // outputs of that work
  std::vector<NumericFlag> flags;
};

fs::path scratch() {
  static const fs::path dir = fs::temp_directory_path() / ("sdnav_cli_flags_" + std::to_string(::getpid()));
  return dir;
}

const std::vector<std::string> kWholeBad = {"-1", "2.5", "99999999999", "1e3", "abc"};

std::vector<Command> commands() {
  const fs::path d = scratch();
  const std::vector<NumericFlag> run_config_flags = {
      {"--episodes", nets::kEpisodesRange, {"-3", "0", "2.5", "99999999999", "abc"}},
      {"--seed", base::kSeedRange, {"-1", "2.5", "18446744073709551616", "1e3"}},
      {"--checkpoint-every", nets::kCheckpointEveryRange, {"-5", "2.5", "99999999999"}}};
  return {
      {"train", {"train", "--algo", "sddpg", "--quiet", "--out", (d / "train").string()}, {d / "train"}, run_config_flags},
      {"config", {"config", "--algo", "td3"}, {}, run_config_flags},
      {"eval",
       {"eval", "--policy", "straight", "--scenes", "1", "--missions", "1", "--quiet", "--out", (d / "eval.json").string(),
        "--trajectories", (d / "trajectories").string()},
       {d / "eval.json", d / "trajectories"},
       {{"--scenes", tools::kScenesRange, {"0", "-1", "2.5", "10001", "99999999999"}},
        {"--missions", tools::kMissionsRange, {"0", "-1", "2.5", "100001", "99999999999"}},
        {"--seed", base::kSeedRange, {"-1", "2.5", "18446744073709551616"}},
        {"--trajectory-limit", tools::kTrajectoryLimitRange, {"-1", "0", "2.5", "99999999999"}},
        {"--density", envs::kDensityRange, {"-0.1", "7", "1e999", "nan", "abc"}},
        {"--area-factor", envs::kAreaFactorRange, {"0", "-1", "101", "1e999", "inf"}},
        {"--refresh-interval", envs::kRefreshIntervalRange, {"-4", "2.5", "99999999999"}}}},
      {"figures",
       {"figures", "--runs", (d / "runs").string(), "--out", (d / "figures").string()},
       {d / "figures"},
       {{"--scale", base::SettingRange::closed(0.5, 4), {"0", "-1", "0.4", "5", "1e999"}},
        {"--smoothing", kWholeAtLeastOne, {"0", "-1", "2.5", "99999999999"}}}},
      {"reproduce",
       {"reproduce", "--budget", "tiny", "--quiet", "--out", (d / "reproduce").string()},
       {d / "reproduce"},
       {{"--jobs", tools::kParallelJobsRange, {"0", "-1", "2.5", "99999999999"}}}},
      {"bench update",
       {"bench", "update", "--updates", "1", "--warmup", "0"},
       {},
       {{"--hidden", kWidth, {"0", "-1", "2.5", "4097", "99999999999"}},
        {"--batch", kWidth, {"0", "-1", "2.5", "4097"}},
        {"--updates", kWholeAtLeastOne, {"0", "-1", "2.5", "99999999999"}},
        {"--warmup", kWholeAtLeastZero, kWholeBad}}},
      {"bench env",
       {"bench", "env", "--steps", "10"},
       {},
       {{"--steps", kWholeAtLeastOne, {"0", "-1", "2.5", "99999999999999999999"}},
        {"--seed", base::kSeedRange, {"-1", "2.5", "18446744073709551616"}}}},
  };
}

class CliFlags : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(scratch());
    fs::create_directories(scratch() / "runs");
  }
  void TearDown() override { fs::remove_all(scratch()); }

  static void expect_usage_error(const CliRun& r, const std::string& what, const std::string& must_contain) {
    EXPECT_EQ(r.status, 2) << what << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << what << ": " << r.err;
    EXPECT_NE(r.err.find(must_contain), std::string::npos) << what << ": expected '" << must_contain << "' in " << r.err;
    EXPECT_EQ(r.out, "") << what << ": work was done";
  }
};

TEST_F(CliFlags, EveryBadNumberIsRefusedWithExitTwoOneLineAndNoWork) {
  for (const Command& c : commands()) {
    for (const NumericFlag& f : c.flags) {
      for (const std::string& value : f.bad) {
        std::vector<std::string> args = c.base;
        args.push_back(f.flag);
        args.push_back(value);
        const CliRun r = run_sdnav(args);
        const std::string what = "sdnav " + c.name + " " + f.flag + " " + value;
        // "--episodes: must be a whole number > 0, got -3", the setting's own words with the flag's name.
        expect_usage_error(r, what, f.flag + ": must be " + f.range.text() + ", got " + value);
        EXPECT_NE(r.err.find("(see sdnav " + c.name + " --help)"), std::string::npos) << what << ": " << r.err;
        for (const fs::path& p : c.not_created) EXPECT_FALSE(fs::exists(p)) << what << " created " << p;
      }
    }
  }
}

TEST_F(CliFlags, ANumberTooBigForItsTypeSaysTheLargestAllowed) {
  const CliRun r = run_sdnav({"train", "--episodes", "99999999999", "--out", (scratch() / "t").string()});
  expect_usage_error(r, "train --episodes 99999999999", "(at most 2147483647)");
}

// The flag says what the config key says, with its own name: the rule is the config's.
TEST_F(CliFlags, AFlagIsRefusedInTheWordsOfTheConfigKeyItOverrides) {
  const auto config_message = [](const nlohmann::json& j) {
    try {
      nets::RunConfig::from_json(j);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string episodes = config_message({{"train", {{"episodes", -3}}}});
  ASSERT_EQ(episodes.rfind("config key train.episodes ", 0), 0u) << episodes;
  const CliRun r = run_sdnav({"config", "--episodes", "-3"});
  EXPECT_NE(r.err.find("--episodes: " + episodes.substr(std::string("config key train.episodes ").size())), std::string::npos)
      << r.err << " vs " << episodes;

  const std::string density = config_message({{"env", {{"density", -0.1}}}});
  const std::string rule = density.substr(density.find("must be"));  // config key env.density must be ...
  const CliRun e = run_sdnav({"eval", "--policy", "apf", "--density", "-0.1"});
  EXPECT_NE(e.err.find("--density: " + rule), std::string::npos) << e.err << " vs " << density;
}

TEST_F(CliFlags, HelpListsEveryNumericFlagWithItsRange) {
  for (const Command& c : commands()) {
    std::vector<std::string> args;
    for (size_t i = 0; i < c.base.size() && c.base[i][0] != '-'; ++i) args.push_back(c.base[i]);  // the command words
    args.push_back("--help");
    const CliRun r = run_sdnav(args);
    ASSERT_EQ(r.status, 0) << c.name << ": " << r.err;
    const size_t table = r.out.find("Numeric flags and their ranges");
    ASSERT_NE(table, std::string::npos) << c.name << ": " << r.out;
    for (const NumericFlag& f : c.flags) {
      const size_t row = r.out.find("\n  " + f.flag + " ", table);
      ASSERT_NE(row, std::string::npos) << c.name << " " << f.flag << " not in the table:\n" << r.out;
      const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
      EXPECT_NE(line.find(f.range.text()), std::string::npos) << c.name << ": " << line;
    }
  }
}

// Counts, seeds and world settings out of their ranges, and an unknown budget, each given as a
// flag: every one is a usage error and nothing is written.
TEST_F(CliFlags, OutOfRangeFlagsAreRefusedBeforeAnythingIsWritten) {
  const std::string out = (scratch() / "D").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"train", "--algo", "sddpg", "--episodes", "-3", "--out", out},
        {"train", "--algo", "sddpg", "--seed", "-1", "--out", out},
        {"train", "--algo", "sddpg", "--checkpoint-every", "-5", "--out", out},
        {"eval", "--policy", "apf", "--refresh-interval", "-4"},
        {"eval", "--policy", "apf", "--density", "-0.1"},
        {"eval", "--policy", "apf", "--trajectories", out, "--trajectory-limit", "-1"},
        {"eval", "--policy", "apf", "--missions", "-1"},
        {"eval", "--policy", "apf", "--scenes", "0"},
        {"eval", "--policy", "apf", "--density", "7"},
        {"eval", "--policy", "apf", "--area-factor", "0"},
        {"reproduce", "--budget", "huge", "--out", out}}) {
    const CliRun r = run_sdnav(args);
    std::string what;
    for (const auto& a : args) what += a + " ";
    expect_usage_error(r, what, "sdnav: error: ");
    EXPECT_FALSE(fs::exists(out)) << what;
  }
}

TEST_F(CliFlags, SweepPointsAreCheckedBeforeTheFirstEvaluation) {
  const fs::path out = scratch() / "sweep.json";
  const std::vector<std::vector<std::string>> cases = {
      {"--sweep", "density", "--values", "0.2,1.5"},  // 0.2 would run first
      {"--sweep", "area", "--values", "1,0"},
      {"--sweep", "refresh", "--values", "10,2.5"},
      {"--sweep", "refresh", "--values", "10,abc"},
      {"--sweep", "speed"}};
  for (const auto& sweep : cases) {
    std::vector<std::string> args = {"eval", "--policy", "straight", "--scenes", "1", "--missions", "1", "--quiet",
                                     "--out", out.string()};
    args.insert(args.end(), sweep.begin(), sweep.end());
    const CliRun r = run_sdnav(args);
    expect_usage_error(r, sweep.back(), "sdnav: error: ");
    EXPECT_FALSE(fs::exists(out)) << sweep.back();
  }
}

TEST_F(CliFlags, ParseErrorsAndConflictingFlagsAreUsageErrorsToo) {
  const std::string states = (scratch() / "states.csv").string();
  const std::string actions = (scratch() / "actions.csv").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "A subcommand is required"},
      {{"frobnicate"}, "subcommand"},  // CLI11 reads an unknown word as a missing sub-command
      {{"train", "--algo", "sddpg"}, "--out is required"},
      {{"train", "--episodes"}, "--episodes"},
      {{"train", "--algo", "ppo", "--out", states}, "ppo"},
      {{"train", "--env", "ENV-IX", "--out", states}, "ENV-IX"},
      {{"eval", "--policy", "zigzag"}, "zigzag"},
      {{"eval", "--policy", "apf", "--values", "0.2"}, "--values requires --sweep"},
      {{"eval", "--policy", "apf", "--trajectory-limit", "1"}, "--trajectory-limit requires --trajectories"},
      {{"eval", "--policy", "apf", "--env", "ENV-II", "--config", states}, "--env excludes --config"},
      {{"eval", "--policy", "apf", "--policy", "straight"}, "exactly one of --model"},
      {{"bench", "env", "--env", "ENV-IX"}, "ENV-IX"},
      {{"bench"}, "A subcommand is required"},
      {{"act", "--input", states, "--output", actions}, "exactly one of --model"},
      {{"act", "--policy", "apf", "--model", "m.safetensors", "--input", states, "--output", actions}, "exactly one of --model"},
      {{"act", "--policy", "zigzag", "--input", states, "--output", actions}, "zigzag"},
      {{"act", "--policy", "apf", "--env", "ENV-IX", "--input", states, "--output", actions}, "ENV-IX"},
      {{"act", "--policy", "apf", "--input", states, "--output", actions, "--bogus"}, "--bogus"},
  };
  for (const auto& [args, part] : cases) {
    std::string what = "sdnav";
    for (const auto& a : args) what += " " + a;
    expect_usage_error(run_sdnav(args), what, part);
  }
  EXPECT_FALSE(fs::exists(actions));
}

TEST_F(CliFlags, HelpIsNotAnError) {
  const CliRun r = run_sdnav({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("2 usage error"), std::string::npos) << r.out;  // the exit-status convention
}

}  // namespace
}  // namespace sdnav
