#include "nets/agent/action_mapping.h"

#include <algorithm>
#include <cmath>

#include "envs/reward.h"

namespace sdnav::nets {

float clamp_unit(float a) { return std::isnan(a) ? 0.0f : std::clamp(a, -1.0f, 1.0f); }

ActionMapping::ActionMapping(SpeedAction speed, const envs::EnvConfig& world)
    : speed_(speed),
      scales_(world.observation_scales()),
      min_speed_(world.min_speed),
      top_speed_(speed == SpeedAction::stoppable_target
                     ? std::clamp(envs::stopping_speed(world, world.range_finder_max_range), world.min_speed, world.max_speed)
                     : world.max_speed),
      max_speed_change_(world.max_speed_change) {}

void ActionMapping::to_world(const float* observation, float* action) const {
  for (int i = 0; i < envs::kActionSize; ++i) action[i] = clamp_unit(action[i]);
  if (speed_ == SpeedAction::change) return;
  const double speed = observation[envs::kSpeed] * scales_.max_speed;  // envs::decode's reading of kSpeed
  const double target = min_speed_ + 0.5 * (action[envs::kSpeedChange] + 1.0) * (top_speed_ - min_speed_);
  const double change = max_speed_change_ > 0 ? (target - speed) / max_speed_change_ : 0.0;
  action[envs::kSpeedChange] = static_cast<float>(std::clamp(change, -1.0, 1.0));
}

envs::Action ActionMapping::to_actor(const envs::Observation& observation, envs::Action world_action) const {
  for (float& a : world_action) a = clamp_unit(a);
  if (speed_ == SpeedAction::change) return world_action;
  const double speed = observation[envs::kSpeed] * scales_.max_speed;
  const double next = std::clamp(speed + world_action[envs::kSpeedChange] * max_speed_change_, min_speed_, top_speed_);
  const double span = top_speed_ - min_speed_;
  world_action[envs::kSpeedChange] = span > 0 ? clamp_unit(static_cast<float>(2.0 * (next - min_speed_) / span - 1.0)) : 0.0f;
  return world_action;
}

}  // namespace sdnav::nets
