// `sdnav eval --config F`: the file's env section (over its env_preset) is the world flown, the
// world flags still override it, and a bad file is one line with exit status 1 before any work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "nets/training/run_config.h"
#include "tests/tools/cli_run.h"
#include "tools/eval/missions.h"

namespace sdnav {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliRun;
using testing_cli::run_sdnav;

class EvalConfigCli : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // A run's config.json, as `sdnav train` writes it, with the world changed.
  std::string run_config(const std::string& name, double density) const {
    nets::RunConfig c = nets::RunConfig::defaults("sddpg");
    c.env.density = density;
    return write(name, c.to_json().dump(2));
  }
  tools::EvalResult eval(const std::string& name, std::vector<std::string> world_args) const {
    const std::string out = (dir_ / (name + ".json")).string();
    std::vector<std::string> args = {"eval", "--policy", "straight", "--scenes", "2", "--missions", "4", "--quiet", "--out", out};
    args.insert(args.end(), world_args.begin(), world_args.end());
    const CliRun r = run_sdnav(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return tools::read_eval_json(out);
  }
  static void expect_same_missions(const tools::EvalResult& a, const tools::EvalResult& b) {
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (size_t i = 0; i < a.rows.size(); ++i) {
      EXPECT_EQ(a.rows[i].outcome, b.rows[i].outcome) << i;
      EXPECT_EQ(a.rows[i].path_length, b.rows[i].path_length) << i;
    }
  }

  const fs::path dir_ = fs::temp_directory_path() / ("sdnav_eval_config_" + std::to_string(::getpid()));
};

TEST_F(EvalConfigCli, TheConfigsWorldIsTheWorldFlown) {
  // ENV-II is ENV-I with density 0.8: a config that makes that change flies ENV-II's missions.
  const tools::EvalResult dense = eval("dense", {"--config", run_config("dense.json", 0.8)});
  const tools::EvalResult env2 = eval("env2", {"--env", "ENV-II"});
  EXPECT_EQ(dense.env.density, 0.8);
  EXPECT_EQ(dense.env_name, "ENV-I");  // the preset the file's world starts from
  expect_same_missions(dense, env2);

  // An empty field: a different world than the preset the file names, and a different result.
  const tools::EvalResult empty = eval("empty", {"--config", write("empty.json", R"({"env": {"density": 0}})")});
  const tools::EvalResult env1 = eval("env1", {});
  EXPECT_EQ(empty.env.density, 0.0);
  EXPECT_EQ(empty.summary.collision.successes, 0);  // nothing to hit on the way
  EXPECT_GT(env1.summary.collision.successes, 0);
  EXPECT_NE(empty.summary.success.successes, env1.summary.success.successes);
}

TEST_F(EvalConfigCli, WorldFlagsOverrideTheConfig) {
  const tools::EvalResult r = eval("override", {"--config", run_config("empty.json", 0.0), "--density", "0.8"});
  EXPECT_EQ(r.env.density, 0.8);
  expect_same_missions(r, eval("env2", {"--env", "ENV-II"}));
}

TEST_F(EvalConfigCli, ABadFileIsOneLineAndExitOneBeforeAnyWork) {
  const std::string out = (dir_ / "earlier.json").string();
  std::ofstream(out) << "an earlier result\n";
  const std::string deep = R"({"env": )" + std::string(1000, '[') + std::string(1000, ']') + "}";
  const std::string spaces = (dir_ / "spaces.json").string();
  {
    std::ofstream f(spaces);
    const std::string block(1 << 20, ' ');
    for (int i = 0; i < 100; ++i) f << block;  // 100 MB of whitespace around an empty object
    f << "{}";
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir_ / "absent.json").string(), "cannot read config file"},
      {write("broken.json", "{\"env\": "), "is not valid JSON"},
      {write("range.json", R"({"env": {"density": 7}})"), "config key env.density must be in [0, 1], got 7"},
      {write("typo.json", R"({"env": {"densty": 0.3}})"), "unknown config key env.densty"},
      {write("section.json", R"({"world": {}})"), "unknown config key config.world"},
      {write("type.json", R"({"agent": {"batch_size": "64"}})"), "config key agent.batch_size must be"},
      {write("bool.json", R"({"env": {"box_random_yaw": 1}})"), "config key env.box_random_yaw must be true or false"},
      {write("fraction.json", R"({"agent": {"batch_size": 2.5}})"), "config key agent.batch_size must be a whole number"},
      {write("negative.json", R"({"train": {"seed": -1}})"), "config key train.seed must be a whole number >= 0"},
      {write("episodes.json", R"({"train": {"episodes": 0}})"), "config key train.episodes must be"},
      {write("list.json", R"({"env": {"range_finder_angles": [0, 1]}})"), "config key env.range_finder_angles must be a list of 12"},
      {write("duplicate.json", R"({"env": {"density": 0.3, "density": 0.9}})"), "key \"env.density\" appears twice"},
      {write("deep.json", deep), "nests deeper than 16 levels"},
      {spaces, "bytes, more than the"},
  };
  for (const auto& [file, part] : cases) {
    const CliRun r = run_sdnav({"eval", "--policy", "straight", "--quiet", "--config", file, "--out", out,
                                "--trajectories", (dir_ / "never").string()});
    EXPECT_EQ(r.status, 1) << file << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << "the line names the file: " << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(testing_cli::slurp(out), "an earlier result\n");
    EXPECT_FALSE(fs::exists(dir_ / "never"));
    // The same file given to training: refused before a run folder is made.
    const CliRun t = run_sdnav({"train", "--config", file, "--out", (dir_ / "run").string()});
    EXPECT_EQ(t.status, 1) << file << ": " << t.err;
    EXPECT_EQ(t.err_lines(), 1) << t.err;
    EXPECT_NE(t.err.find(part), std::string::npos) << t.err;
    EXPECT_FALSE(fs::exists(dir_ / "run"));
  }
}

TEST_F(EvalConfigCli, FlagsThatMakeTheConfigsWorldImpossibleAreAUsageError) {
  // Each flag alone is in range; a world of side 1800 m * sqrt(0.005) = 127 m cannot hold its 180 m grid cell.
  const CliRun r = run_sdnav({"eval", "--policy", "straight", "--config", run_config("c.json", 0.4), "--area-factor", "0.005"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("grid_period"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sdnav
