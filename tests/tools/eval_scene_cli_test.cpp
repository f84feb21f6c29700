// `sdnav eval --scene FILE`: one saved task flown again exactly, and every kind of bad scene file
// refused in one line with exit status 1, leaving an earlier result in --out untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "envs/scene_io.h"
#include "tests/tools/cli_run.h"
#include "tools/eval/missions.h"

namespace sdnav {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing_cli::CliRun;
using testing_cli::run_sdnav;
using testing_cli::slurp;

class EvalSceneCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Three ENV-IV missions (a dynamic world: the saved scenes hold the refreshes flown).
    const CliRun r = run_sdnav({"eval", "--policy", "apf", "--env", "ENV-IV", "--scenes", "1", "--missions", "3",
                                "--quiet", "--trajectories", (dir_ / "flown").string(), "--out",
                                (dir_ / "protocol.json").string()});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static fs::path mission(int m) { return dir_ / "flown" / "scene_00" / ("mission_00" + std::to_string(m)); }
  static json good_scene() { return json::parse(slurp(mission(0) / "scene.json")); }
  static std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  static inline const fs::path dir_ = fs::temp_directory_path() / ("sdnav_eval_scene_" + std::to_string(::getpid()));
};

TEST_F(EvalSceneCli, ASavedTaskFliesAgainExactly) {
  const tools::EvalResult protocol = tools::read_eval_json((dir_ / "protocol.json").string());
  for (int m = 0; m < 3; ++m) {
    const fs::path again = dir_ / ("again_" + std::to_string(m));
    const CliRun r = run_sdnav({"eval", "--policy", "apf", "--env", "ENV-IV", "--scene", (mission(m) / "scene.json").string(),
                                "--quiet", "--trajectories", again.string(), "--out", (again / "result.json").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("success"), std::string::npos);  // the summary, as for any evaluation
    EXPECT_EQ(slurp(again / "trajectory.csv"), slurp(mission(m) / "trajectory.csv")) << "mission " << m;
    EXPECT_EQ(slurp(again / "scene.json"), slurp(mission(m) / "scene.json"));
    const tools::EvalResult one = tools::read_eval_json((again / "result.json").string());
    ASSERT_EQ(one.rows.size(), 1u);
    EXPECT_EQ(one.rows[0].outcome, protocol.rows[m].outcome);
    EXPECT_EQ(one.rows[0].steps, protocol.rows[m].steps);
    EXPECT_EQ(one.rows[0].path_length, protocol.rows[m].path_length);
    EXPECT_EQ(one.protocol.scene_file, (mission(m) / "scene.json").string());
  }
}

TEST_F(EvalSceneCli, ASavedWallsTaskFliesAgainExactly) {
  const fs::path flown = dir_ / "walls";
  const CliRun r = run_sdnav({"eval", "--policy", "apf", "--env", "WALLS-DYNAMIC", "--scenes", "1", "--missions", "2",
                              "--seed", "7", "--quiet", "--trajectories", flown.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  for (int m = 0; m < 2; ++m) {
    const fs::path saved = flown / "scene_00" / ("mission_00" + std::to_string(m));
    EXPECT_NE(slurp(saved / "scene.json").find("\"shape\": \"wall\""), std::string::npos);
    const fs::path again = dir_ / ("walls_again_" + std::to_string(m));
    const CliRun replay = run_sdnav({"eval", "--policy", "apf", "--env", "WALLS-DYNAMIC", "--scene",
                                     (saved / "scene.json").string(), "--quiet", "--trajectories", again.string()});
    ASSERT_EQ(replay.status, 0) << replay.err;
    EXPECT_EQ(slurp(again / "trajectory.csv"), slurp(saved / "trajectory.csv")) << "mission " << m;
    EXPECT_EQ(slurp(again / "scene.json"), slurp(saved / "scene.json"));
  }
}

TEST_F(EvalSceneCli, SceneExcludesTheRandomProtocolsCounts) {
  const CliRun r = run_sdnav({"eval", "--policy", "apf", "--scene", (mission(0) / "scene.json").string(), "--scenes", "2"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
}

struct BadScene {
  std::string name;
  std::string text;
  std::string message;  // what the one line must say
};

TEST_F(EvalSceneCli, BadSceneFilesAreRefusedInOneLineNamingTheField) {
  const json good = good_scene();
  const std::string text = good.dump(1);
  auto edited = [&](const std::function<void(json&)>& edit) {
    json j = good;
    edit(j);
    return j.dump();
  };
  const json& first = good["obstacle_sets"][0]["obstacles"][0];
  // A wall far from start and goal, one of its fields set to `value` (null: left out).
  const auto with_wall = [&](const char* key, const json& value) {
    json w = {{"shape", "wall"}, {"x", 5},   {"y", 5}, {"half_length", 4}, {"half_width", 1},
              {"height", 200},   {"yaw", 0.5}};
    if (value.is_null())
      w.erase(key);
    else
      w[key] = value;
    return w;
  };
  std::string duplicated = text;  // the same key twice: a hand edit that nlohmann would take silently
  duplicated.insert(duplicated.find("\"goal\""), "\"goal\": [1, 1, 1], ");
  // 10^6 obstacles (a 46 MB file, inside the size limit): refused by count, before a big allocation.
  json far = good;
  far["obstacle_sets"] = json::array({{{"from_step", 0}, {"obstacles", json::array()}}});
  std::string million = far.dump();
  std::string obstacles;
  for (int i = 0; i < 1000000; ++i) obstacles += R"({"shape":"cylinder","x":1,"y":1,"radius":1,"height":1},)";
  obstacles.pop_back();
  million.insert(million.find("\"obstacles\":[]") + 13, obstacles);
  std::string deep(100000, '[');
  const std::vector<BadScene> cases = {
      {"truncated", text.substr(0, text.size() / 2), "is not valid JSON"},
      {"empty", "", "is not valid JSON"},
      {"nan", edited([](json& j) { j["goal"][0] = 1; }).replace(edited([](json& j) { j["goal"][0] = 1; }).find("\"goal\":[1"), 9, "\"goal\":[NaN"), "is not valid JSON"},
      {"inf", edited([](json& j) { j["world"]["size_x"] = 1; }).replace(edited([](json& j) { j["world"]["size_x"] = 1; }).find("\"size_x\":1"), 10, "\"size_x\":1e999"), "number overflow parsing '1e999'"},
      {"huge_world", edited([](json& j) { j["world"]["size_x"] = 1e12; }), "world.size_x must be in"},
      {"huge_coordinate", edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0]["x"] = 1e300; }), "obstacles[0].x must be in"},
      {"negative_radius", edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0][first.contains("radius") ? "radius" : "half_size"] = -3; }), first.contains("radius") ? "obstacles[0].radius must be > 0, got -3" : "obstacles[0].half_size must be > 0, got -3"},
      {"negative_wall_width", edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0] = with_wall("half_width", -2); }), "obstacles[0].half_width must be > 0, got -2"},
      {"zero_wall_length", edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0] = with_wall("half_length", 0); }), "obstacles[0].half_length must be > 0, got 0"},
      {"wall_without_length", edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0] = with_wall("half_length", nullptr); }), "obstacles[0] lacks \"half_length\""},
      {"wall_yaw_text", edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0] = with_wall("yaw", "north"); }), "obstacles[0].yaw must be a number"},
      {"wall_nan_yaw", [&] { std::string t = edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0] = with_wall("yaw", 7); }); return t.replace(t.find("\"yaw\":7"), 7, "\"yaw\":NaN"); }(), "is not valid JSON"},
      {"wall_infinite_width", [&] { std::string t = edited([&](json& j) { j["obstacle_sets"][0]["obstacles"][0] = with_wall("half_width", 7); }); return t.replace(t.find("\"half_width\":7"), 14, "\"half_width\":1e999"); }(), "number overflow parsing '1e999'"},
      {"negative_height", edited([](json& j) { j["obstacle_sets"][0]["obstacles"][0]["height"] = -10; }), "obstacles[0].height must be"},
      {"obstacle_on_start", edited([](json& j) {
         j["obstacle_sets"][0]["obstacles"][0] = {{"shape", "cylinder"}, {"x", j["start"][0]}, {"y", j["start"][1]}, {"radius", 5}, {"height", 500}};
       }), "must not contain the start"},
      {"obstacle_on_goal", edited([](json& j) {
         j["obstacle_sets"].back()["obstacles"][0] = {{"shape", "box"}, {"x", j["goal"][0]}, {"y", j["goal"][1]}, {"half_size", 5}, {"height", 500}};
       }), "must not contain the goal"},
      {"goal_outside", edited([](json& j) { j["goal"][0] = -50.0; }), "goal must lie inside the world"},
      {"start_above_ceiling", edited([](json& j) { j["start"][2] = 1000.0; }), "start must lie inside the world"},
      {"refresh_in_the_past", edited([](json& j) { j["obstacle_sets"].push_back({{"from_step", 0}, {"obstacles", json::array()}}); }), "from_step must be 0 for the first set and increase"},
      {"from_step_overflow", edited([](json& j) { j["obstacle_sets"].push_back({{"from_step", 1LL << 40}, {"obstacles", json::array()}}); }), "from_step must be a whole number"},
      {"million_obstacles", million, "values (the limit is reached in obstacle_sets.obstacles"},
      {"deep", deep, "nests deeper than"},
      {"duplicated_key", duplicated, "key \"goal\" appears twice"},
      {"too_many_obstacles", edited([](json& j) {  // few enough to parse, too many to fly
         j["obstacle_sets"] = json::array({{{"from_step", 0}, {"obstacles", json::array()}}});
         for (int i = 0; i < 500001; ++i) j["obstacle_sets"][0]["obstacles"].push_back({{"shape", "cylinder"}, {"x", 1}, {"y", 1}, {"radius", 1}, {"height", 1}});
       }), "at most 500000 obstacles"},
      {"wrong_type", edited([](json& j) { j["world"]["ceiling"] = "high"; }), "world.ceiling must be a number"},
  };
  const fs::path out = dir_ / "earlier_result.json";
  fs::copy_file(dir_ / "protocol.json", out, fs::copy_options::overwrite_existing);
  const std::string earlier = slurp(out);
  for (const BadScene& c : cases) {
    const std::string path = write(c.name + ".json", c.text);
    const CliRun r = run_sdnav({"eval", "--policy", "apf", "--scene", path, "--quiet", "--out", out.string()});
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << c.name << ": the line names the file: " << r.err;
    EXPECT_LT(r.err.size(), 600u) << c.name;
    EXPECT_EQ(slurp(out), earlier) << c.name << ": the earlier result must be untouched";
  }
}

}  // namespace
}  // namespace sdnav
