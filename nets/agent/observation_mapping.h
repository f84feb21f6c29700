// What an actor sees of the world's observation.
//
// The identity, or with s_g's goal distance clipped at goal_distance_limit metres: every goal
// farther than the limit looks as far as the limit. Trained in ENV-I, whose goals are at most
// 2.5 km away, an actor meets distances in ENV-III (up to 7 km) that it never saw, where the
// single-MLP actors of DDPG and TD3 stop and hover; beyond a few kilometres the exact distance
// changes nothing a policy should do, so the clipped input keeps every world within what training
// showed (docs/paper-notes.md, "Learning recipe").
//
// Like ActionMapping it is the policy's, not the world's: the trainer applies it to what the
// agent sees (the replay buffer holds the clipped rows, so the critic sees them too), the model
// file records it (`goal_distance_limit` metadata), and eval, act, Python and tools/read_model.py
// apply it, so the world's observation stays the paper's.
#pragma once

#include <limits>

#include "envs/env_config.h"
#include "envs/observation.h"

namespace sdnav::nets {

class ObservationMapping {
 public:
  ObservationMapping() = default;  // the identity
  // `goal_distance_limit` in metres, 0 = none; the world's target_distance_scale says what an
  // observed distance of 1 means.
  ObservationMapping(double goal_distance_limit, const envs::EnvConfig& world);

  double goal_distance_limit() const { return limit_metres_; }
  void to_actor(float* observation) const;  // in place
  envs::Observation to_actor(envs::Observation observation) const {
    to_actor(observation.data());
    return observation;
  }

 private:
  double limit_metres_ = 0;
  float limit_ = std::numeric_limits<float>::infinity();  // in the observation's units
};

}  // namespace sdnav::nets
