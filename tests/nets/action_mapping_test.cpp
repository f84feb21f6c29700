// The actor's speed output as a change of speed (the paper's, the identity) or a target speed,
// carried out through the world's own eq. (1).
#include "nets/agent/action_mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "envs/uav_env.h"

namespace sdnav::nets {
namespace {

envs::Observation at_speed(double speed, const envs::EnvConfig& world) {
  envs::Observation o{};
  o[envs::kSpeed] = static_cast<float>(speed / world.max_speed);
  return o;
}

TEST(ActionMapping, ChangeIsTheIdentityUpToTheWorldsClamp) {
  const ActionMapping change;
  const envs::Observation obs = at_speed(20, envs::EnvConfig{});
  EXPECT_EQ(change.to_world(obs, {0.25f, -0.5f, 1.0f}), (envs::Action{0.25f, -0.5f, 1.0f}));
  EXPECT_EQ(change.to_world(obs, {3.0f, -2.0f, std::numeric_limits<float>::quiet_NaN()}), (envs::Action{1, -1, 0}));
  EXPECT_EQ(change.to_actor(obs, {0.25f, -0.5f, 1.0f}), (envs::Action{0.25f, -0.5f, 1.0f}));
}

TEST(ActionMapping, TargetSpeedApproachesTheCommandedSpeedInTheUnchangedWorld) {
  envs::EnvConfig c;  // the paper's UAV: the world takes eq. (1)'s change of speed
  c.density = 0;
  c.task_clearance = 100;  // nothing within the 20 m this test flies
  envs::UavEnv env(c);
  const ActionMapping target(SpeedAction::target, c);
  envs::Observation obs = env.reset(3).observation;
  const auto fly = [&](float a) {
    const envs::StepResult r = env.step(target.to_world(obs, {a, 0, 0}));
    obs = r.observation;
    return r.info.uav.speed;
  };
  EXPECT_NEAR(fly(1), 5.0, 1e-5);      // toward 50, by at most 5 a step
  EXPECT_NEAR(fly(-0.8f), 5.0, 1e-5);  // target 5: stays
  EXPECT_NEAR(fly(-1), 0.0, 1e-5);     // target 0: a hover
  // At a hover every output above -1 moves the UAV, where eq. (1)'s braking has no effect.
  EXPECT_NEAR(fly(-0.9f), 2.5, 1e-5);
  EXPECT_NEAR(fly(0), 7.5, 1e-5);
}

TEST(ActionMapping, TargetSpeedsSpanTheWorldsSpeedRange) {
  envs::EnvConfig c;
  c.min_speed = 10;
  const ActionMapping target(SpeedAction::target, c);
  // a = 0 names 30 m/step, halfway between 10 and 50; from 28 that is a change of +2 of 5.
  EXPECT_NEAR(target.to_world(at_speed(28, c), {0, 0, 0})[0], 0.4f, 1e-6);
  EXPECT_NEAR(target.to_world(at_speed(28, c), {-1, 0, 0})[0], -1.0f, 1e-6);  // 10: as fast as braking allows
}

TEST(ActionMapping, ToActorInvertsToWorldWhereTheTargetIsReachable) {
  const envs::EnvConfig c;
  const ActionMapping target(SpeedAction::target, c);
  for (double speed : {0.0, 3.0, 25.0, 48.0, 50.0})
    for (float world : {-1.0f, -0.4f, 0.0f, 0.7f, 1.0f}) {
      const envs::Observation obs = at_speed(speed, c);
      const double next = speed + world * c.max_speed_change;
      if (next < 0 || next > c.max_speed) continue;  // the world's clamp: another change does the same
      const envs::Action actor = target.to_actor(obs, {world, 0.5f, -0.5f});
      const envs::Action again = target.to_world(obs, actor);
      EXPECT_NEAR(again[0], world, 1e-5) << speed << " " << world;
      EXPECT_EQ(again[1], 0.5f);
      EXPECT_EQ(again[2], -0.5f);
    }
}

TEST(ActionMapping, StoppableTargetTopsOutWhereBrakingStopsWithinTheSensorsRange) {
  const envs::EnvConfig c;  // 100 m range finders, 5 m/step of braking per step
  const ActionMapping stoppable(SpeedAction::stoppable_target, c);
  // v (v / 5 + 1) / 2 = 100 gives v = 29.18 m/step; +1 names it, -1 names min_speed.
  const double top = 0.5 * (std::sqrt(25.0 + 8.0 * 5.0 * 100.0) - 5.0);
  EXPECT_NEAR(top * (top / c.max_speed_change + 1) / 2, c.range_finder_max_range, 1e-9);
  EXPECT_NEAR(stoppable.to_world(at_speed(top, c), {1, 0, 0})[0], 0.0f, 1e-5);  // there already: hold
  EXPECT_NEAR(stoppable.to_world(at_speed(top - 1, c), {1, 0, 0})[0], 0.2f, 1e-5);
  EXPECT_NEAR(stoppable.to_world(at_speed(40, c), {1, 0, 0})[0], -1.0f, 1e-6);  // above the top: brake
  EXPECT_NEAR(stoppable.to_world(at_speed(4, c), {-1, 0, 0})[0], -0.8f, 1e-5);
  // Flying at its top, the UAV stops before an obstacle first seen at the range's end.
  double speed = top, travelled = 0;
  while (speed > 0) {
    speed = std::max(0.0, speed + stoppable.to_world(at_speed(speed, c), {-1, 0, 0})[0] * c.max_speed_change);
    travelled += speed;
  }
  EXPECT_LE(travelled, c.range_finder_max_range);
  for (double v : {0.0, 10.0, 25.0})
    for (float world : {-1.0f, 0.0f, 0.8f}) {
      if (v + world * c.max_speed_change < 0 || v + world * c.max_speed_change > top) continue;
      EXPECT_NEAR(stoppable.to_world(at_speed(v, c), stoppable.to_actor(at_speed(v, c), {world, 0, 0}))[0], world, 1e-5);
    }
}

}  // namespace
}  // namespace sdnav::nets
