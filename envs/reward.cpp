#include "envs/reward.h"

#include <algorithm>
#include <cmath>

namespace sdnav::envs {
namespace {

bool is_terminal(Outcome outcome) { return outcome == Outcome::success || outcome == Outcome::collision; }

double target_term(const EnvConfig& c, const RewardInputs& in) {
  if (in.distance > c.stray_distance) return c.stray_penalty;
  if (c.target_reward == TargetReward::potential) {  // Φ(s) = -k d_t; Φ = 0 after a terminal step
    const double next = is_terminal(in.outcome) ? 0.0 : c.shaping_gamma * in.approach;
    return c.target_reward_scale * (in.previous_approach - next);
  }
  double gain = in.previous_approach - in.approach;
  if (c.approach_gain_limit == ApproachGainLimit::stopping)
    gain = std::min(gain, stopping_speed(c, std::clamp(in.previous_nearest, 0.0, c.range_finder_max_range)));
  if (c.target_reward == TargetReward::linear) return c.target_reward_scale * gain;
  return gain == 0.0 ? 0.0 : std::copysign(std::exp(c.approach_exponent * std::abs(gain)), gain);
}

double obstacle_potential(const EnvConfig& c, double nearest) {
  return c.obstacle_penalty_scale * (std::clamp(nearest, 0.0, c.range_finder_max_range) / c.range_finder_max_range - 1.0);
}

double obstacle_term(const EnvConfig& c, const RewardInputs& in) {
  const double after = obstacle_potential(c, in.outcome == Outcome::collision ? 0.0 : in.nearest);
  if (c.obstacle_reward == ObstacleReward::paper) return after;
  const double next = is_terminal(in.outcome) ? 0.0 : c.shaping_gamma * after;
  return next - obstacle_potential(c, in.previous_nearest);
}

}  // namespace

double stopping_speed(const EnvConfig& config, double clear) {
  const double b = config.max_speed_change;
  return 0.5 * (std::sqrt(b * b + 8.0 * b * std::max(clear, 0.0)) - b);
}

RewardTerms compute_reward(const EnvConfig& config, const RewardInputs& in) {
  RewardTerms r;
  if (in.outcome == Outcome::success) r.terminal = config.arrival_reward;
  if (in.outcome == Outcome::collision) r.terminal = config.collision_reward;
  if (config.reward_mode == RewardMode::sparse) return r;

  r.target = target_term(config, in);
  r.obstacle = obstacle_term(config, in);
  r.step = config.step_reward;
  if (config.ground_penalty_scale > 0)
    r.ground = -config.ground_penalty_scale * std::max(0.0, 1.0 - std::max(in.altitude, 0.0) / config.ground_clearance);
  if (config.overspeed_penalty_scale > 0) {
    const double allowed = stopping_speed(config, std::clamp(in.previous_nearest, 0.0, config.range_finder_max_range));
    r.overspeed = -config.overspeed_penalty_scale * std::max(0.0, in.speed - allowed);
  }
  return r;
}

}  // namespace sdnav::envs
