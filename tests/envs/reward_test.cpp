// Each reward term of eq. (11-13), its alternative forms and the terminal terms on hand-made cases.
#include "envs/reward.h"

#include <gtest/gtest.h>

#include <cmath>

#include "envs/uav_env.h"

namespace sdnav::envs {
namespace {

// A step that moves d_t from `before` to `after` (3-D, so distance = after), with the nearest
// reading `nearest` both before and after the move, at 50 m altitude.
RewardInputs moved(double before, double after, double nearest, Outcome outcome = Outcome::none) {
  return {before, after, after, nearest, nearest, 50.0, before - after, outcome};
}

TEST(Reward, ApproachingIsPaidExponentially) {
  const EnvConfig c;
  const RewardTerms r = compute_reward(c, moved(1000, 960, 100));
  EXPECT_DOUBLE_EQ(r.target, std::exp(0.05 * 40));
  EXPECT_DOUBLE_EQ(r.obstacle, 0.0);  // nothing within range
  EXPECT_DOUBLE_EQ(r.step, -5.0);
  EXPECT_DOUBLE_EQ(r.terminal, 0.0);
  EXPECT_DOUBLE_EQ(r.ground, 0.0);  // off in the paper's reward
  EXPECT_DOUBLE_EQ(r.total(), std::exp(2.0) - 5.0);
}

TEST(Reward, RecedingIsChargedWithTheSameMagnitude) {
  EXPECT_DOUBLE_EQ(compute_reward(EnvConfig{}, moved(960, 1000, 100)).target, -std::exp(2.0));
}

TEST(Reward, NoChangeInDistanceGivesZeroTargetTerm) {
  EXPECT_EQ(compute_reward(EnvConfig{}, moved(500, 500, 100)).target, 0.0);
}

TEST(Reward, BreakEvenGainIsAbout32Metres) {
  // exp(0.05 x) = 5 at x = 20 ln 5 = 32.19 m: the notes' balance point against r_step = -5.
  const double x = 20.0 * std::log(5.0);
  const RewardTerms r = compute_reward(EnvConfig{}, moved(1000, 1000 - x, 100));
  EXPECT_NEAR(r.target + r.step, 0.0, 1e-9);
}

TEST(Reward, StrayBeyondD0PaysThePenaltyInsteadOfTheApproachTerm) {
  for (TargetReward form : {TargetReward::paper, TargetReward::linear, TargetReward::potential}) {
    EnvConfig c;
    c.target_reward = form;
    const RewardTerms r = compute_reward(c, moved(9990, 10010, 100, Outcome::stray));
    EXPECT_DOUBLE_EQ(r.target, -30.0);
    EXPECT_DOUBLE_EQ(r.terminal, 0.0);
  }
}

TEST(Reward, ObstacleTermIsLinearInTheNearestReading) {
  const EnvConfig c;
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(1, 1, 25)).obstacle, 50.0 * (0.25 - 1.0));
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(1, 1, 0)).obstacle, -50.0);
  // A collision counts as a zero reading whatever the rays see from the contact point.
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(1, 1, 80, Outcome::collision)).obstacle, -50.0);
}

TEST(Reward, TerminalTermsOnArrivalAndCollision) {
  EnvConfig c;
  c.arrival_reward = 123;
  c.collision_reward = -77;
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(20, 10, 100, Outcome::success)).terminal, 123.0);
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(20, 10, 100, Outcome::collision)).terminal, -77.0);
}

TEST(Reward, SparseModeKeepsOnlyTheTerminalTerm) {
  EnvConfig c;
  c.reward_mode = RewardMode::sparse;
  c.ground_penalty_scale = 10;
  EXPECT_EQ(compute_reward(c, {1000, 950, 950, 10, 10, 1.0, 50, Outcome::none}).total(), 0.0);
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(20, 5, 10, Outcome::success)).total(), c.arrival_reward);
}

TEST(Reward, ConstantsAreSettings) {
  EnvConfig c;
  c.approach_exponent = 0.1;
  c.obstacle_penalty_scale = 10;
  c.step_reward = -1;
  c.range_finder_max_range = 50;
  const RewardTerms r = compute_reward(c, moved(100, 90, 25));
  EXPECT_DOUBLE_EQ(r.target, std::exp(1.0));
  EXPECT_DOUBLE_EQ(r.obstacle, -5.0);
  EXPECT_DOUBLE_EQ(r.step, -1.0);
}

TEST(Reward, LinearTargetTermPaysTheGainTimesItsScale) {
  EnvConfig c;
  c.target_reward = TargetReward::linear;
  c.target_reward_scale = 0.2;
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(1000, 960, 100)).target, 8.0);
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(960, 1000, 100)).target, -8.0);
}

TEST(Reward, PotentialTargetTermIsTheDiscountedChangeOfMinusKTimesTheDistance) {
  EnvConfig c;
  c.target_reward = TargetReward::potential;
  c.target_reward_scale = 0.2;
  c.shaping_gamma = 0.99;
  // γ Φ(s') - Φ(s) with Φ = -0.2 d: 0.2 (1000 - 0.99 * 960).
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(1000, 960, 100)).target, 0.2 * (1000 - 0.99 * 960));
  // After a terminal step Φ(s') = 0: the arrival pays k d_{t-1}, the crash too (Ng et al.'s
  // absorbing state), so the shaped returns of any two flights differ by their unshaped ones.
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(15, 9, 100, Outcome::success)).target, 0.2 * 15);
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(400, 390, 100, Outcome::collision)).target, 0.2 * 400);
  // A truncated flight (the step limit, outcome stray) is not terminal: Φ(s') counts.
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(400, 400, 100, Outcome::stray)).target, 0.2 * (400 - 0.99 * 400));
}

TEST(Reward, PotentialShapingSumsToTheStartPotentialAlongAnyFlight) {
  // With γ = 1 the shaped terms telescope: over a whole flight they sum to Φ_end - Φ_start,
  // whatever happens in between (the policy invariance the paper cites).
  EnvConfig c;
  c.target_reward = TargetReward::potential;
  c.obstacle_reward = ObstacleReward::potential;
  c.shaping_gamma = 1.0;
  const double d[] = {800, 760, 790, 700, 650, 655, 600};
  const double near[] = {100, 40, 70, 15, 90, 100, 60};
  double target = 0, obstacle = 0;
  for (int t = 1; t < 7; ++t) {
    const Outcome o = t == 6 ? Outcome::collision : Outcome::none;
    const RewardTerms r = compute_reward(c, {d[t - 1], d[t], d[t], near[t - 1], near[t], 50, 40, o});
    target += r.target;
    obstacle += r.obstacle;
  }
  EXPECT_NEAR(target, c.target_reward_scale * 800, 1e-9);
  EXPECT_NEAR(obstacle, -50.0 * (100.0 / 100.0 - 1.0), 1e-9);  // the start saw nothing: Φ = 0
}

TEST(Reward, PotentialObstacleTermPaysForGainingClearance) {
  EnvConfig c;
  c.obstacle_reward = ObstacleReward::potential;
  c.shaping_gamma = 0.99;
  // Φ = 50 (n / 100 - 1): from 40 m to 70 m of clearance.
  const RewardInputs in{500, 480, 480, 40, 70, 50, 20, Outcome::none};
  EXPECT_DOUBLE_EQ(compute_reward(c, in).obstacle, 0.99 * 50 * (0.7 - 1) - 50 * (0.4 - 1));
  // A collision is terminal: Φ(s') = 0.
  EXPECT_DOUBLE_EQ(compute_reward(c, {500, 480, 480, 40, 0, 50, 20, Outcome::collision}).obstacle, -50 * (0.4 - 1));
}

TEST(Reward, StoppingSpeedIsTheSpeedThatBrakesToRestWithinTheClearance) {
  const EnvConfig c;  // 5 m/step of braking
  // v (v / 5 + 1) / 2 = 100 m at v = 29.2 m/step; 20 m/step stops within 50 m.
  EXPECT_NEAR(stopping_speed(c, 100), 29.22, 0.01);
  EXPECT_DOUBLE_EQ(stopping_speed(c, 50), 20.0);
  EXPECT_DOUBLE_EQ(stopping_speed(c, 0), 0.0);
  const double v = stopping_speed(c, 73);
  EXPECT_NEAR(v * (v / 5 + 1) / 2, 73, 1e-9);
}

TEST(Reward, StoppingLimitCapsTheGainTheSensorsCannotJustify) {
  EnvConfig c;
  c.approach_gain_limit = ApproachGainLimit::stopping;
  // Nothing seen within 100 m: a 45 m gain is paid as 29.2 m.
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(1000, 955, 100)).target, std::exp(0.05 * stopping_speed(c, 100)));
  // The reading before the move decides: 50 m ahead allows 20 m.
  EXPECT_DOUBLE_EQ(compute_reward(c, {1000, 955, 955, 50, 100, 50, 45, Outcome::none}).target, std::exp(0.05 * 20));
  // Below the limit, and when receding, nothing changes.
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(1000, 985, 100)).target, std::exp(0.05 * 15));
  EXPECT_DOUBLE_EQ(compute_reward(c, moved(955, 1000, 100)).target, -std::exp(0.05 * 45));
  c.target_reward = TargetReward::linear;
  EXPECT_DOUBLE_EQ(compute_reward(c, {1000, 955, 955, 50, 100, 50, 45, Outcome::none}).target, 0.2 * 20);
}

TEST(Reward, GroundTermChargesLinearlyBelowTheClearance) {
  EnvConfig c;
  c.ground_penalty_scale = 10;
  c.ground_clearance = 20;
  EXPECT_DOUBLE_EQ(compute_reward(c, {500, 480, 480, 100, 100, 30, 20, Outcome::none}).ground, 0.0);
  EXPECT_DOUBLE_EQ(compute_reward(c, {500, 480, 480, 100, 100, 5, 20, Outcome::none}).ground, -7.5);
  EXPECT_DOUBLE_EQ(compute_reward(c, {500, 480, 480, 100, 100, 0, 20, Outcome::collision}).ground, -10.0);
}

TEST(Reward, OverspeedTermChargesSpeedAboveTheStoppingSpeedOfWhatWasSeen) {
  EnvConfig c;
  c.overspeed_penalty_scale = 0.5;
  // Saw 50 m before the move: 20 m/step could stop within it; 30 m/step is 10 too fast.
  EXPECT_DOUBLE_EQ(compute_reward(c, {500, 470, 470, 50, 100, 50, 30, Outcome::none}).overspeed, -5.0);
  EXPECT_DOUBLE_EQ(compute_reward(c, {500, 485, 485, 50, 100, 50, 15, Outcome::none}).overspeed, 0.0);
  c.overspeed_penalty_scale = 0;  // the paper: off
  EXPECT_DOUBLE_EQ(compute_reward(c, {500, 470, 470, 50, 100, 50, 30, Outcome::none}).overspeed, 0.0);
}

TEST(Reward, TermsAreNamedOnceInTheOrderTheTotalSumsThem) {
  RewardTerms r;
  double value = 1;
  for (const auto& [name, term] : kRewardTerms) {
    EXPECT_FALSE(name.empty());
    r.*term = value;
    value *= 10;
  }
  EXPECT_DOUBLE_EQ(r.total(), 111111.0);
  EXPECT_EQ(kRewardTerms.front().first, "target");
}

}  // namespace
}  // namespace sdnav::envs
