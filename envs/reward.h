// The reward of eq. (11-13) plus the terminal terms, as a pure function so each term can be
// checked by hand. The outcome is the one this step ends with (none while flying).
#pragma once

#include "envs/env_config.h"
#include "envs/outcome.h"

namespace sdnav::envs {

struct RewardTerms {
  double target = 0;    // r_tag, eq. (11)
  double obstacle = 0;  // r_obs, eq. (12)
  double step = 0;      // r_step
  double terminal = 0;  // arrival / collision term (not in the paper)
  double total() const { return target + obstacle + step + terminal; }
};

// r_tag (eq. 11): stray_penalty when distance (3-D) > d_0, else sign(Δd) exp(k |Δd|) with Δd =
//   previous_approach - approach, the change of d_t as EnvConfig::approach_distance measures it;
//   Δd = 0 (the paper's 0/0) gives 0.
// r_obs (eq. 12): σ (min_range / D_r - 1); min_range is taken as 0 on a collision.
// r_step: the constant. terminal: arrival_reward on success, collision_reward on collision.
// Sparse mode keeps only the terminal term.
RewardTerms compute_reward(const EnvConfig& config, double previous_approach, double approach, double distance,
                           double min_range, Outcome outcome);

}  // namespace sdnav::envs
