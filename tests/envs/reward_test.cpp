// Each reward term of eq. (11-13) and the terminal terms on hand-made cases.
#include "envs/reward.h"

#include <gtest/gtest.h>

#include <cmath>

#include "envs/uav_env.h"

namespace sdnav::envs {
namespace {

TEST(Reward, ApproachingIsPaidExponentially) {
  const EnvConfig c;
  const RewardTerms r = compute_reward(c, 1000, 960, 960, 100, Outcome::none);
  EXPECT_DOUBLE_EQ(r.target, std::exp(0.05 * 40));
  EXPECT_DOUBLE_EQ(r.obstacle, 0.0);  // nothing within range
  EXPECT_DOUBLE_EQ(r.step, -5.0);
  EXPECT_DOUBLE_EQ(r.terminal, 0.0);
  EXPECT_DOUBLE_EQ(r.total(), std::exp(2.0) - 5.0);
}

TEST(Reward, RecedingIsChargedWithTheSameMagnitude) {
  const RewardTerms r = compute_reward(EnvConfig{}, 960, 1000, 1000, 100, Outcome::none);
  EXPECT_DOUBLE_EQ(r.target, -std::exp(2.0));
}

TEST(Reward, NoChangeInDistanceGivesZeroTargetTerm) {
  EXPECT_EQ(compute_reward(EnvConfig{}, 500, 500, 500, 100, Outcome::none).target, 0.0);
}

TEST(Reward, BreakEvenGainIsAbout32Metres) {
  // exp(0.05 x) = 5 at x = 20 ln 5 = 32.19 m: the notes' balance point against r_step = -5.
  const EnvConfig c;
  const double x = 20.0 * std::log(5.0);
  const RewardTerms r = compute_reward(c, 1000, 1000 - x, 1000 - x, 100, Outcome::none);
  EXPECT_NEAR(r.target + r.step, 0.0, 1e-9);
}

TEST(Reward, StrayBeyondD0PaysThePenaltyInsteadOfTheApproachTerm) {
  const RewardTerms r = compute_reward(EnvConfig{}, 9990, 10010, 10010, 100, Outcome::stray);
  EXPECT_DOUBLE_EQ(r.target, -30.0);
  EXPECT_DOUBLE_EQ(r.terminal, 0.0);
}

TEST(Reward, ObstacleTermIsLinearInTheNearestReading) {
  const EnvConfig c;
  EXPECT_DOUBLE_EQ(compute_reward(c, 1, 1, 1, 25, Outcome::none).obstacle, 50.0 * (0.25 - 1.0));
  EXPECT_DOUBLE_EQ(compute_reward(c, 1, 1, 1, 0, Outcome::none).obstacle, -50.0);
  // A collision counts as a zero reading whatever the rays see from the contact point.
  EXPECT_DOUBLE_EQ(compute_reward(c, 1, 1, 1, 80, Outcome::collision).obstacle, -50.0);
}

TEST(Reward, TerminalTermsOnArrivalAndCollision) {
  EnvConfig c;
  c.arrival_reward = 123;
  c.collision_reward = -77;
  EXPECT_DOUBLE_EQ(compute_reward(c, 20, 10, 10, 100, Outcome::success).terminal, 123.0);
  EXPECT_DOUBLE_EQ(compute_reward(c, 20, 10, 10, 100, Outcome::collision).terminal, -77.0);
}

TEST(Reward, SparseModeKeepsOnlyTheTerminalTerm) {
  EnvConfig c;
  c.reward_mode = RewardMode::sparse;
  const RewardTerms flying = compute_reward(c, 1000, 950, 950, 10, Outcome::none);
  EXPECT_EQ(flying.total(), 0.0);
  EXPECT_DOUBLE_EQ(compute_reward(c, 20, 5, 5, 10, Outcome::success).total(), c.arrival_reward);
}

TEST(Reward, ConstantsAreSettings) {
  EnvConfig c;
  c.approach_exponent = 0.1;
  c.obstacle_penalty_scale = 10;
  c.step_reward = -1;
  c.range_finder_max_range = 50;
  const RewardTerms r = compute_reward(c, 100, 90, 90, 25, Outcome::none);
  EXPECT_DOUBLE_EQ(r.target, std::exp(1.0));
  EXPECT_DOUBLE_EQ(r.obstacle, -5.0);
  EXPECT_DOUBLE_EQ(r.step, -1.0);
}

}  // namespace
}  // namespace sdnav::envs
