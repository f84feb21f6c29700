#include "envs/reward.h"

#include <algorithm>
#include <cmath>

namespace sdnav::envs {

RewardTerms compute_reward(const EnvConfig& config, double previous_approach, double approach, double distance,
                           double min_range, Outcome outcome) {
  RewardTerms r;
  if (outcome == Outcome::success) r.terminal = config.arrival_reward;
  if (outcome == Outcome::collision) r.terminal = config.collision_reward;
  if (config.reward_mode == RewardMode::sparse) return r;

  if (distance > config.stray_distance) {
    r.target = config.stray_penalty;
  } else {
    const double gain = previous_approach - approach;
    r.target = gain == 0.0 ? 0.0 : std::copysign(std::exp(config.approach_exponent * std::abs(gain)), gain);
  }
  const double nearest = outcome == Outcome::collision ? 0.0 : std::clamp(min_range, 0.0, config.range_finder_max_range);
  r.obstacle = config.obstacle_penalty_scale * (nearest / config.range_finder_max_range - 1.0);
  r.step = config.step_reward;
  return r;
}

}  // namespace sdnav::envs
