// The wallfollow controller: it leaves the local minimum apf stays in, flies as apf does where the
// field makes progress, forgets its memory at reset, and names its settings' errors.
#include "nets/controllers/wall_follower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "envs/scene_generator.h"
#include "envs/uav_env.h"
#include "nets/controllers/controller_registry.h"
#include "tests/nets/fly_policy.h"

namespace sdnav::nets {
namespace {

using testing_support::empty_world;
using testing_support::fly;

// A wall taller than the ceiling, centred at (x, y), `length` long along `yaw`, 20 m thick.
envs::Obstacle wall(double x, double y, double length, double yaw) {
  envs::Obstacle o;
  o.shape = envs::Shape::wall;
  o.x = x;
  o.y = y;
  o.size = length / 2;
  o.half_width = 10;
  o.height = 200;
  o.yaw = yaw;
  return o;
}

// A dead end open toward the start, its back wall across the line to the goal: the field's local
// minimum in its back, as in WALLS-SPARSE's dead ends (300 m wide and deep).
envs::Scene dead_end(const envs::EnvConfig& c) {
  envs::Scene s = envs::empty_scene(c);
  s.start = {500, 900, 60};
  s.goal = {1300, 900, 60};
  s.start_heading = 0.0;
  const double across = std::numbers::pi / 2;
  s.obstacle_sets.push_back({0, {wall(1000, 900, 320, across), wall(850, 750, 300, 0), wall(850, 1050, 300, 0)}});
  return s;
}

// A long wall from the world's west edge to 200 m short of its east edge, the line to the goal
// meeting it 800 m from either end: the way round is east, and west it meets the world's edge.
envs::Scene long_wall(const envs::EnvConfig& c) {
  envs::Scene s = envs::empty_scene(c);
  s.start = {800, 500, 60};
  s.goal = {800, 1300, 60};
  s.start_heading = std::numbers::pi / 2;
  s.obstacle_sets.push_back({0, {wall(800, 900, 1600, 0)}});
  return s;
}

// apf strays in `scene` (it holds the field's minimum) and the follower arrives.
void expect_only_the_follower_arrives(const envs::EnvConfig& c, const envs::Scene& scene, const std::string& what = "") {
  envs::UavEnv env(c);
  EXPECT_EQ(fly(*make_baseline_policy("apf", c), env, env.reset(scene)), envs::Outcome::stray) << what;
  EXPECT_EQ(fly(*make_baseline_policy("wallfollow", c), env, env.reset(scene)), envs::Outcome::success) << what;
}

TEST(WallFollower, ArrivesBehindADeadEndWhereApfIsStuck) {
  const envs::EnvConfig c = empty_world();
  expect_only_the_follower_arrives(c, dead_end(c));
}

TEST(WallFollower, GoesRoundALongWallWhereApfIsStuckWhicheverSideItTriesFirst) {
  const envs::EnvConfig c = empty_world();
  envs::Scene scene = long_wall(c);
  expect_only_the_follower_arrives(c, scene, "east first");
  // Its mirror image: the way round is west, and east it meets the world's edge.
  for (envs::Obstacle& o : scene.obstacle_sets[0].obstacles) o.x = c.world_side() - o.x;
  scene.start.x = c.world_side() - scene.start.x;
  scene.goal.x = c.world_side() - scene.goal.x;
  expect_only_the_follower_arrives(c, scene, "mirrored");
}

// A long wall up from the world's south edge to 200 m short of its north edge, met 250 m from the
// south edge: the way round is north, and south the wall meets the edge, along which the follower
// must not go on (the edge is never the way), nor turn back at the corner on its way back.
TEST(WallFollower, TurnsBackAtTheWorldsEdgeWhereALongWallMeetsIt) {
  const envs::EnvConfig c = empty_world();
  for (const auto& [start_x, goal_x] : {std::pair{1100.0, 700.0}, std::pair{700.0, 1100.0}}) {
    envs::Scene s = envs::empty_scene(c);
    s.start = {start_x, 250, 60};
    s.goal = {goal_x, 250, 60};
    s.start_heading = 0.0;
    s.obstacle_sets.push_back({0, {wall(900, 800, 1600, std::numbers::pi / 2)}});
    expect_only_the_follower_arrives(c, s, "from x " + std::to_string(start_x));
  }
}

// Where the field never stalls, the follower's memory never takes over: apf's flight, exactly.
TEST(WallFollower, FliesAsApfWhileTheFieldMakesProgress) {
  const envs::EnvConfig c = empty_world();
  envs::UavEnv apf_env(c), follower_env(c);
  auto apf = make_baseline_policy("apf", c);
  auto follower = make_baseline_policy("wallfollow", c);
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    envs::Observation a = apf_env.reset(seed).observation;
    envs::Observation f = follower_env.reset(seed).observation;
    apf->reset();
    follower->reset();
    while (!apf_env.episode_over()) {
      const envs::Action action = apf->act(a);
      ASSERT_EQ(follower->act(f), action) << "seed " << seed;
      a = apf_env.step(action).observation;
      f = follower_env.step(action).observation;
    }
    EXPECT_EQ(apf_env.episode_over(), follower_env.episode_over());
  }
}

TEST(WallFollower, ResetForgetsTheWallMet) {
  const envs::EnvConfig c = empty_world();
  envs::UavEnv env(c);
  auto follower = make_baseline_policy("wallfollow", c);
  auto actions_in = [&](const envs::Scene& scene) {
    envs::Observation o = env.reset(scene).observation;
    follower->reset();
    std::vector<envs::Action> actions;
    while (!env.episode_over()) {
      actions.push_back(follower->act(o));
      o = env.step(actions.back()).observation;
    }
    return actions;
  };
  const auto first = actions_in(dead_end(c));
  ASSERT_GT(first.size(), 40u);  // long enough to have met the wall and followed it
  actions_in(long_wall(c));
  EXPECT_EQ(actions_in(dead_end(c)), first);
}

std::string error_of(const char* settings_json) {
  try {
    BaselineSettings::from_json(nlohmann::json::parse(settings_json));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(WallFollower, SettingsErrorsNameTheKey) {
  EXPECT_NE(error_of(R"({"wallfollow": {"folow_speed": 10}})").find("wallfollow.folow_speed"), std::string::npos);
  EXPECT_NE(error_of(R"({"wallfollow": {"follow_speed": -1}})").find("wallfollow.follow_speed"), std::string::npos);
  EXPECT_NE(error_of(R"({"wallfollow": {"stuck_steps": 0}})").find("wallfollow.stuck_steps"), std::string::npos);
  EXPECT_NE(error_of(R"({"wallfollow": {"turn_step_deg": "wide"}})").find("wallfollow.turn_step_deg"),
            std::string::npos);
  // The field's settings are the follower's own keys, checked under its name.
  EXPECT_NE(error_of(R"({"wallfollow": {"braking_margin": 2}})").find("wallfollow.braking_margin"), std::string::npos);
  EXPECT_NE(error_of(R"({"wallfollow": {"slow_distance": 10}})").find("wallfollow.slow_distance"), std::string::npos);
  WallFollowerSettings bad;
  bad.follow_distance = 0;
  EXPECT_THROW(make_wall_follower_policy(bad, envs::EnvConfig{}), std::runtime_error);
}

// Every key of the built-in defaults is in the shipped file with the same value (a key absent
// there would load as the default and hide that the file is behind).
TEST(WallFollower, TheSettingsFileHoldsExactlyTheBuiltInDefaults) {
  std::ifstream in(std::string(SDNAV_SOURCE_DIR) + "/data/configs/baselines.json");
  const nlohmann::json file = nlohmann::json::parse(in);
  EXPECT_EQ(file.at("wallfollow"), BaselineSettings{}.to_json()["wallfollow"]);
}

TEST(WallFollower, SettingsRoundTripAndDescribeThemselves) {
  BaselineSettings s;
  s.wall_follower.follow_distance = 35;
  s.wall_follower.influence_distance = 45;
  EXPECT_EQ(BaselineSettings::from_json(s.to_json()).to_json(), s.to_json());
  auto policy = make_wall_follower_policy(s.wall_follower, envs::EnvConfig{});
  EXPECT_EQ(policy->series(), "wallfollow");
  EXPECT_EQ(policy->describe()["settings"], s.to_json()["wallfollow"]);
  // Its field is apf's, with apf's defaults.
  const nlohmann::json defaults = BaselineSettings{}.to_json();
  EXPECT_EQ(defaults["wallfollow"]["cruise_speed"], defaults["apf"]["cruise_speed"]);
}

}  // namespace
}  // namespace sdnav::nets
