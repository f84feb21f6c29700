#include "nets/agent/observation_mapping.h"

#include <algorithm>

namespace sdnav::nets {

ObservationMapping::ObservationMapping(double goal_distance_limit, const envs::EnvConfig& world)
    : limit_metres_(goal_distance_limit) {
  if (goal_distance_limit > 0) limit_ = static_cast<float>(goal_distance_limit / world.target_distance_scale);
}

void ObservationMapping::to_actor(float* observation) const {
  observation[envs::kGoalDistance] = std::min(observation[envs::kGoalDistance], limit_);
}

}  // namespace sdnav::nets
