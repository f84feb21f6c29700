// The non-learning controllers: bounded actions, the flights they must manage, and their settings
// file.
#include "nets/controllers/baselines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/base/rng.h"
#include "envs/scene_generator.h"
#include "envs/uav_env.h"
#include "nets/controllers/controller_registry.h"
#include "tests/nets/fly_policy.h"

namespace sdnav::nets {
namespace {

using testing_support::empty_world;
using testing_support::fly;

// One tall obstacle (above the ceiling, so it cannot be overflown) on the line start -> goal.
envs::Scene blocked_line(const envs::EnvConfig& c, envs::Shape shape) {
  envs::Scene s = envs::empty_scene(c);
  s.start = {300, 900, 50};
  s.goal = {1500, 900, 60};
  s.start_heading = 0.0;
  envs::Obstacle o;
  o.shape = shape;
  o.x = 900;
  o.y = 900;
  o.size = 60;
  o.height = 237;
  s.obstacle_sets.push_back({0, {o}});
  return s;
}

TEST(Baselines, ActionsStayInTheUnitCubeForRandomObservations) {
  const envs::EnvConfig c;
  base::Rng rng(7);
  for (const char* name : {"straight", "apf", "wallfollow"}) {
    auto policy = make_baseline_policy(name, c);
    for (int episode = 0; episode < 20; ++episode) {
      policy->reset();
      for (int step = 0; step < 200; ++step) {
        envs::Observation o;
        // Beyond the documented ranges too, and now and then a non-finite value.
        for (float& v : o) v = static_cast<float>(rng.uniform(-1.5, 1.5));
        o[envs::kGoalDistance] = static_cast<float>(rng.uniform(0.0, 3.0));
        if (rng.uniform_int(50) == 0) o[rng.uniform_int(envs::kObservationSize)] = std::numeric_limits<float>::quiet_NaN();
        for (float a : policy->act(o)) {
          EXPECT_GE(a, -1.0f) << name;
          EXPECT_LE(a, 1.0f) << name;
          EXPECT_FALSE(std::isnan(a)) << name;
        }
      }
    }
  }
}

TEST(Baselines, StraightReachesTheGoalInAnEmptyWorld) {
  const envs::EnvConfig c = empty_world();
  envs::UavEnv env(c);
  auto policy = make_baseline_policy("straight", c);
  for (uint64_t seed = 1; seed <= 8; ++seed)
    EXPECT_EQ(fly(*policy, env, env.reset(seed)), envs::Outcome::success) << "seed " << seed;
}

TEST(Baselines, ApfReachesTheGoalInAnEmptyWorld) {
  const envs::EnvConfig c = empty_world();
  envs::UavEnv env(c);
  auto policy = make_baseline_policy("apf", c);
  for (uint64_t seed = 1; seed <= 8; ++seed)
    EXPECT_EQ(fly(*policy, env, env.reset(seed)), envs::Outcome::success) << "seed " << seed;
}

TEST(Baselines, ApfAvoidsASingleObstacleOnTheStraightLine) {
  const envs::EnvConfig c = empty_world();
  envs::UavEnv env(c);
  for (envs::Shape shape : {envs::Shape::cylinder, envs::Shape::box}) {
    const envs::Scene scene = blocked_line(c, shape);
    // The obstacle really is in the way: the straight controller hits it.
    auto straight = make_baseline_policy("straight", c);
    EXPECT_EQ(fly(*straight, env, env.reset(scene)), envs::Outcome::collision);
    auto apf = make_baseline_policy("apf", c);
    EXPECT_EQ(fly(*apf, env, env.reset(scene)), envs::Outcome::success);
  }
}

TEST(Baselines, ControllerStateIsResetBetweenMissions) {
  const envs::EnvConfig c;
  envs::UavEnv env(c);
  auto policy = make_baseline_policy("apf", c);
  auto actions_of = [&](uint64_t seed) {
    envs::Observation o = env.reset(seed).observation;
    policy->reset();
    std::vector<envs::Action> actions;
    for (int i = 0; i < 40 && !env.episode_over(); ++i) {
      actions.push_back(policy->act(o));
      o = env.step(actions.back()).observation;
    }
    return actions;
  };
  const auto first = actions_of(3);
  actions_of(4);
  EXPECT_EQ(actions_of(3), first);
}

TEST(Baselines, SettingsFileLoadsAndEqualsTheBuiltInDefaults) {
  const BaselineSettings file = read_baseline_settings(std::string(SDNAV_SOURCE_DIR) + "/data/configs/baselines.json");
  EXPECT_EQ(file.to_json(), BaselineSettings{}.to_json());
}

TEST(Baselines, SettingsRoundTripThroughJson) {
  BaselineSettings s;
  s.apf.influence_distance = 42.5;
  s.straight.cruise_below_ceiling = 10;
  EXPECT_EQ(BaselineSettings::from_json(s.to_json()).to_json(), s.to_json());
}

TEST(Baselines, UnknownSettingsKeysAreRejectedByName) {
  auto message_of = [](const char* text) {
    try {
      BaselineSettings::from_json(nlohmann::json::parse(text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of(R"({"apf": {"influense_distance": 50}})").find("apf.influense_distance"), std::string::npos);
  EXPECT_NE(message_of(R"({"straight": {"cruise_sped": 50}})").find("straight.cruise_sped"), std::string::npos);
  EXPECT_NE(message_of(R"({"bug": {}})").find("baselines.bug"), std::string::npos);
  EXPECT_NE(message_of(R"({"apf": {"min_speed": "fast"}})").find("apf.min_speed"), std::string::npos);
  EXPECT_NE(message_of(R"({"apf": {"braking_margin": 2}})").find("apf.braking_margin"), std::string::npos);
}

TEST(Baselines, UnknownControllerNameIsRejected) {
  EXPECT_THROW(make_baseline_policy("bug2", envs::EnvConfig{}), std::runtime_error);
  EXPECT_EQ(make_baseline_policy("straight", envs::EnvConfig{})->series(), "straight");
  EXPECT_EQ(make_baseline_policy("apf", envs::EnvConfig{})->series(), "apf");
}

}  // namespace
}  // namespace sdnav::nets
