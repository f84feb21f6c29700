// The reward of eq. (11-13), its alternative forms and the terminal terms, as a pure function so
// each term can be checked by hand. The outcome is the one this step ends with (none while flying).
//
// Every term's form and size is an EnvConfig setting with the paper's value as the default
// (docs/paper-notes.md, "Observation and reward"); a reward setting changes only what training
// pays, never what an observation means, so a model flies in any world whatever reward it was
// trained with.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "envs/env_config.h"
#include "envs/outcome.h"

namespace sdnav::envs {

struct RewardTerms {
  double target = 0;    // r_tag, eq. (11), or its linear / potential form
  double obstacle = 0;  // r_obs, eq. (12), or its potential form
  double step = 0;      // r_step
  double terminal = 0;  // arrival / collision term (not in the paper)
  double ground = 0;    // ground-clearance term (not in the paper; 0 unless ground_penalty_scale > 0)
  double overspeed = 0; // speed the sensors cannot justify (not in the paper; 0 unless overspeed_penalty_scale > 0)
  double total() const { return target + obstacle + step + terminal + ground + overspeed; }
};

// Each term's name, in the order total() sums them: Python's info["reward_terms"] keys and
// episodes.csv's return_<name> columns.
inline constexpr std::array<std::pair<std::string_view, double RewardTerms::*>, 6> kRewardTerms{{
    {"target", &RewardTerms::target},
    {"obstacle", &RewardTerms::obstacle},
    {"step", &RewardTerms::step},
    {"terminal", &RewardTerms::terminal},
    {"ground", &RewardTerms::ground},
    {"overspeed", &RewardTerms::overspeed},
}};

// What one step's reward depends on, measured before and after the move.
struct RewardInputs {
  double previous_approach = 0;  // d_t of r_tag (EnvConfig::approach_distance) before the move, m
  double approach = 0;           // and after it
  double distance = 0;           // 3-D distance to the goal after the move, m
  double previous_nearest = 0;   // r_obs's min_i d_i before the move (what the UAV saw), m
  double nearest = 0;            // and after it
  double altitude = 0;           // after the move, m
  double speed = 0;              // the speed of the move (eq. 1's new v), m/step
  Outcome outcome = Outcome::none;
};

// r_tag: stray_penalty when distance > d_0, else by target_reward with the gain Δd =
//   previous_approach - approach:
//   paper      sign(Δd) exp(approach_exponent |Δd|) (eq. 11); Δd = 0, the paper's 0/0, gives 0
//   linear     target_reward_scale · Δd
//   potential  γ Φ(s') - Φ(s) with Φ = -target_reward_scale · d_t (Ng et al. 1999; γ = shaping_gamma,
//              Φ = 0 after a terminal step)
//   approach_gain_limit "stopping" caps Δd of the paper and linear forms at stopping_speed of the
//   nearest reading before the move: speed the sensors cannot justify earns nothing more.
// r_obs: by obstacle_reward, with Φ_obs = σ (nearest / D_r - 1) and nearest = 0 on a collision:
//   paper      Φ_obs(s') (eq. 12)
//   potential  γ Φ_obs(s') - Φ_obs(s), Φ_obs = 0 after a terminal step
// r_step: the constant. terminal: arrival_reward on success, collision_reward on collision.
// ground: -ground_penalty_scale · max(0, 1 - altitude / ground_clearance).
// overspeed: -overspeed_penalty_scale · max(0, speed - stopping_speed(previous_nearest)): the move
//   was faster than the UAV could have stopped within what it saw.
// Sparse mode keeps only the terminal term.
RewardTerms compute_reward(const EnvConfig& config, const RewardInputs& in);

// The highest speed (m/step) from which braking at max_speed_change per step stops the UAV within
// `clear` metres: v with v (v / b + 1) / 2 = clear, b = max_speed_change (29.2 m/step for the
// paper's 100 m range and 5 m/step).
double stopping_speed(const EnvConfig& config, double clear);

}  // namespace sdnav::envs
