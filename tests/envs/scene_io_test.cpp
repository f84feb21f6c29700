// scene.json and trajectory.csv: formats, round trips, exact replay of a saved task, bad input.
#include "envs/scene_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/base/files.h"
#include "envs/trajectory.h"

namespace sdnav::envs {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_envs_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

struct Flight {
  std::vector<Observation> observations;
  std::vector<double> rewards;
  EpisodeRecorder recorder;
};

// Flies one episode with actions drawn from `action_seed`; starts from reset_fn's result.
template <class ResetFn>
Flight fly(UavEnv& env, ResetFn reset_fn, uint64_t action_seed) {
  Flight f;
  base::Rng actions(action_seed);
  const ResetResult start = reset_fn();
  f.recorder.start(start);
  f.observations.push_back(start.observation);
  StepResult r;
  do {
    // Mostly forward and gentle, so that episodes last long enough to see refreshes.
    r = env.step({float(actions.uniform(-0.2, 1)), float(actions.uniform(-0.3, 0.3)), float(actions.uniform(-0.2, 0.2))});
    f.observations.push_back(r.observation);
    f.rewards.push_back(r.reward);
    f.recorder.record(r);
  } while (!r.terminated && !r.truncated);
  return f;
}

TEST(SceneFile, SaveLoadReplaysTheSameObservations) {
  const fs::path path = temp_dir() / "scene.json";
  for (const char* preset : {"ENV-I", "ENV-IV", "WALLS-DENSE", "WALLS-DYNAMIC"}) {
    for (uint64_t seed = 0; seed < 10; ++seed) {
      UavEnv original(EnvConfig::preset(preset), seed);
      const Flight first = fly(original, [&] { return original.reset(); }, seed);
      write_scene_json(path.string(), original.scene());
      const Scene loaded = read_scene_json(path.string());
      UavEnv replay(EnvConfig::preset(preset), 12345);  // another seed: nothing comes from its RNG
      const Flight second = fly(replay, [&] { return replay.reset(loaded); }, seed);
      ASSERT_EQ(first.observations, second.observations) << preset << " seed " << seed;
      ASSERT_EQ(first.rewards, second.rewards);
      EXPECT_EQ(loaded.obstacle_sets.size(), original.scene().obstacle_sets.size());
      EXPECT_EQ(scene_to_json(loaded), scene_to_json(original.scene()));
    }
  }
}

TEST(SceneFile, DynamicScenesGetOneSetPerRefresh) {
  EnvConfig c = EnvConfig::preset("ENV-IV");
  c.refresh_interval = 10;
  UavEnv env(c, 4);
  env.reset();
  for (int i = 0; i < 25 && !env.episode_over(); ++i) env.step({-1, 0, 0});
  const nlohmann::json j = scene_to_json(env.scene());
  ASSERT_EQ(j["obstacle_sets"].size(), 3u);
  EXPECT_EQ(j["obstacle_sets"][1]["from_step"], 10);
  EXPECT_EQ(j["obstacle_sets"][2]["from_step"], 20);
}

TEST(SceneFile, FormatHasTheDocumentedKeys) {
  UavEnv env(EnvConfig::preset("ENV-I"), 1);
  env.reset();
  const nlohmann::json j = scene_to_json(env.scene());
  EXPECT_EQ(j["world"]["size_x"], 1800.0);
  EXPECT_EQ(j["world"]["ceiling"], env.config().ceiling);
  EXPECT_EQ(j["range_finder"]["count"], 12);
  EXPECT_EQ(j["range_finder"]["max_range"], 100.0);
  EXPECT_EQ(j["range_finder"]["angles_rad"].size(), 12u);
  EXPECT_EQ(j["start"].size(), 3u);
  const nlohmann::json& o = j["obstacle_sets"][0]["obstacles"][0];
  EXPECT_TRUE(o["shape"] == "cylinder" || o["shape"] == "box");
  EXPECT_TRUE(o.contains(o["shape"] == "cylinder" ? "radius" : "half_size"));
  EXPECT_FALSE(o.contains("yaw"));  // axis-aligned boxes carry no yaw
}

TEST(SceneFile, FixtureLoadsAndReadsAnalyticRanges) {
  const Scene s = read_scene_json(std::string(SDNAV_TEST_DATA_DIR) + "/envs/two_obstacles_scene.json");
  EXPECT_EQ(s.size_y, 800.0);
  EXPECT_EQ(s.start_heading, 0.0);  // absent key
  ASSERT_EQ(s.obstacle_sets.size(), 2u);
  EXPECT_EQ(s.obstacle_sets[0].obstacles[1].shape, Shape::box);
  UavEnv env(EnvConfig{});
  const ResetResult r = env.reset(s);
  EXPECT_NEAR(r.info.ranges[0], 60.0, 1e-9);                           // cylinder surface at x = 260
  EXPECT_NEAR(r.info.ranges[3], 70.0 - 20.0 * std::sqrt(2.0), 1e-9);  // the yawed box's corner
  env.step({-1, 0, 0});
  const StepResult second = env.step({-1, 0, 0});  // the empty set takes over at step 2
  EXPECT_TRUE(second.info.refreshed);
  EXPECT_DOUBLE_EQ(second.info.ranges[0], 100.0);
  // A fresh episode forgets the replayed world and draws from the constructor's settings again.
  env.reset();
  EXPECT_EQ(env.scene().size_x, 1800.0);
  EXPECT_EQ(env.config().ceiling, EnvConfig{}.ceiling);
}

TEST(SceneFile, MalformedScenesNameTheProblem) {
  auto error_of = [](const nlohmann::json& j) {
    try {
      scene_from_json(j);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  UavEnv env(EnvConfig::preset("ENV-I"), 1);
  env.reset();
  const nlohmann::json good = scene_to_json(env.scene());
  nlohmann::json j = good;
  j.erase("goal");
  EXPECT_NE(error_of(j).find("goal"), std::string::npos);
  j = good;
  j["obstacle_sets"][0]["obstacles"][0]["shape"] = "sphere";
  EXPECT_NE(error_of(j).find("sphere"), std::string::npos);
  j = good;
  j["range_finder"]["count"] = 8;
  EXPECT_NE(error_of(j).find("range_finder.count"), std::string::npos);
  j = good;
  j["obstacle_sets"][0]["from_step"] = 3;
  EXPECT_NE(error_of(j).find("from_step"), std::string::npos);
  const fs::path bad = temp_dir() / "bad.json";
  base::write_file_atomic(bad.string(), "{not json");
  EXPECT_THROW(read_scene_json(bad.string()), std::runtime_error);
  EXPECT_THROW(read_scene_json((temp_dir() / "missing.json").string()), std::runtime_error);
}

TEST(SceneFile, WallsCarryTheirLengthWidthAndYaw) {
  UavEnv env(EnvConfig::preset("WALLS-SPARSE"), 3);
  env.reset();
  const nlohmann::json j = scene_to_json(env.scene());
  int walls = 0;
  for (const nlohmann::json& o : j["obstacle_sets"][0]["obstacles"]) {
    if (o["shape"] != "wall") continue;
    ++walls;
    EXPECT_GE(o["half_length"].get<double>(), o["half_width"].get<double>());
    EXPECT_EQ(o["half_width"], env.config().walls.thickness / 2);
    EXPECT_FALSE(o.contains("radius") || o.contains("half_size"));
  }
  EXPECT_GT(walls, 3);
  const Scene back = scene_from_json(j);
  ASSERT_EQ(back.obstacle_sets[0].obstacles.size(), env.obstacles().size());
  for (size_t i = 0; i < back.obstacle_sets[0].obstacles.size(); ++i) {
    const Obstacle& a = back.obstacle_sets[0].obstacles[i];
    const Obstacle& b = env.obstacles()[i];
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_EQ(a.size, b.size);
    EXPECT_EQ(a.half_width, b.half_width);
    EXPECT_EQ(a.yaw, b.yaw);
  }
}

TEST(SceneFile, ABadWallIsRefusedNamingItsField) {
  const Scene s = read_scene_json(std::string(SDNAV_TEST_DATA_DIR) + "/envs/two_obstacles_scene.json");
  nlohmann::json good = scene_to_json(s);
  good["obstacle_sets"][0]["obstacles"].push_back(
      {{"shape", "wall"}, {"x", 600}, {"y", 600}, {"half_length", 100}, {"half_width", 5}, {"height", 200}, {"yaw", 0.3}});
  EXPECT_NO_THROW(scene_from_json(good));
  const auto error_of = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json j = good;
    if (value.is_null())
      j["obstacle_sets"][0]["obstacles"][2].erase(key);
    else
      j["obstacle_sets"][0]["obstacles"][2][key] = value;
    try {
      scene_from_json(j);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const double nan = std::nan("");
  EXPECT_EQ(error_of("half_width", -5), "scene.json: obstacle_sets[0].obstacles[2].half_width must be > 0, got -5");
  EXPECT_EQ(error_of("half_length", 0), "scene.json: obstacle_sets[0].obstacles[2].half_length must be > 0, got 0");
  EXPECT_NE(error_of("half_length", nan).find("obstacles[2].half_length must be in"), std::string::npos);
  EXPECT_NE(error_of("half_width", nan).find("obstacles[2].half_width must be in"), std::string::npos);
  EXPECT_NE(error_of("yaw", nan).find("obstacles[2].yaw must be in"), std::string::npos);
  EXPECT_NE(error_of("yaw", "east").find("obstacles[2].yaw must be a number"), std::string::npos);
  EXPECT_NE(error_of("half_width", nullptr).find("obstacles[2] lacks \"half_width\""), std::string::npos);
  EXPECT_NE(error_of("height", -1).find("obstacles[2].height must be > 0"), std::string::npos);
}

TEST(TrajectoryFile, RowsFollowTheEpisodeAndRoundTrip) {
  UavEnv env(EnvConfig::preset("ENV-I"), 8);
  const Flight f = fly(env, [&] { return env.reset(); }, 8);
  const auto& rows = f.recorder.rows();
  ASSERT_EQ(rows.size(), f.observations.size());
  EXPECT_EQ(rows[0].step, 0);
  EXPECT_EQ(rows[0].reward, 0.0);
  EXPECT_DOUBLE_EQ(rows[0].uav.position.x, env.scene().start.x);
  EXPECT_EQ(rows.back().event, env.steps() == env.config().max_steps ? Outcome::stray : rows.back().event);
  EXPECT_NE(rows.back().event, Outcome::none);
  for (size_t i = 1; i + 1 < rows.size(); ++i) EXPECT_EQ(rows[i].event, Outcome::none);
  EXPECT_NEAR(f.recorder.total_reward(), [&] { double t = 0; for (double r : f.rewards) t += r; return t; }(), 1e-9);

  const fs::path path = temp_dir() / "trajectory.csv";
  write_trajectory_csv(path.string(), rows);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("step,x,y,z,heading,speed,climb,range_0,", 0), 0u);
  EXPECT_NE(header.find("range_11,reward,event"), std::string::npos);
  const auto back = read_trajectory_csv(path.string());
  ASSERT_EQ(back.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].step, rows[i].step);
    EXPECT_NEAR(back[i].uav.position.y, rows[i].uav.position.y, 1e-6);
    EXPECT_NEAR(back[i].ranges[7], rows[i].ranges[7], 1e-6);
    EXPECT_NEAR(back[i].reward, rows[i].reward, 1e-6 * (1 + std::abs(rows[i].reward)));
    EXPECT_EQ(back[i].event, rows[i].event);
  }
}

TEST(TrajectoryFile, MalformedRowNamesItsLine) {
  const fs::path path = temp_dir() / "broken.csv";
  base::write_file_atomic(path.string(), trajectory_csv_header() + "0,1,2\n");
  try {
    read_trajectory_csv(path.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sdnav::envs
