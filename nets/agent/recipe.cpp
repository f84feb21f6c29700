#include "nets/agent/recipe.h"

#include <algorithm>
#include <stdexcept>

#include "core/base/names.h"

namespace sdnav::nets {
namespace {

// ENV-II's density, the densest world of the paper's family.
constexpr double kSdnav3TrainingDensity = 0.8;

// Each recipe takes the departures of the ones before it in kRecipeNames' order.
bool includes(Recipe recipe, Recipe step) { return static_cast<int>(recipe) >= static_cast<int>(step); }

}  // namespace

std::string_view to_string(Recipe recipe) { return base::name_of(kRecipeNames, recipe); }

std::string recipe_choices() { return base::joined_names(kRecipeNames, " | ", " | "); }

Recipe recipe_from_string(std::string_view text) {
  if (const auto recipe = base::mode_named(kRecipeNames, text)) return *recipe;
  throw std::runtime_error("unknown recipe '" + std::string(text) + "' (known: " +
                           base::joined_names(kRecipeNames, ", ", ", ") + ")");
}

// docs/paper-notes.md, "Learning recipe", gives the measurement behind each line below; the
// comments say why, the measurements live there (they change with every screen).
envs::EnvConfig recipe_world(Recipe recipe, std::string_view preset_name) {
  envs::EnvConfig c = envs::EnvConfig::preset(preset_name);
  if (!includes(recipe, Recipe::sdnav2)) return c;  // sdnav-1 moves no world setting
  c.obstacle_penalty_scale = 0.0;  // paper σ = 50: every step through clutter costs more than approaching earns
  c.step_reward = -1.0;            // paper -5: a hover or a crash is the cheaper failure
  c.approach_gain_limit = envs::ApproachGainLimit::stopping;  // paper: r_tag pays for speed the sensors cannot justify
  if (!includes(recipe, Recipe::sdnav3)) return c;
  c.collision_reward = -100.0;  // -500: a bootstrapped hover is worth r_step / (1 - γ) = -100, so it beat trying
  return c;
}

envs::EnvConfig recipe_training_world(Recipe recipe, std::string_view preset_name) {
  envs::EnvConfig c = recipe_world(recipe, preset_name);
  if (!includes(recipe, Recipe::sdnav3)) return c;
  // paper 0.4: in ENV-I's clutter too few flights learn what dense clutter asks. The paper's family
  // only: a walls world's obstacles between its structures are its own preset's business.
  if (c.layout == "grid") c.density = std::max(c.density, kSdnav3TrainingDensity);
  return c;
}

AgentConfig recipe_agent(Recipe recipe, const std::string& algorithm) {
  AgentConfig c = AgentConfig::defaults(algorithm);
  if (!includes(recipe, Recipe::sdnav1)) return c;
  c.epsilon_min = 0.05;  // paper: 0.001 (Algorithm 1, line 23); moot for the constant-noise baselines
  if (!includes(recipe, Recipe::sdnav2)) return c;
  c.speed_action = SpeedAction::target;  // paper: eq. (1)'s Δv, flat at a hover, where braking does nothing
  if (!includes(recipe, Recipe::sdnav3)) return c;
  // sdnav-2's target: up to 50 m/step, faster than braking can stop within the 100 m the sensors see
  c.speed_action = SpeedAction::stoppable_target;
  // paper 10^6, more than the ~80,000 steps of 2000 episodes, so nothing is ever forgotten: the
  // single critic keeps fitting its first, worst flights and its estimate drifts upward; a
  // 50,000-step window keeps it on recent flights
  c.replay_capacity = 50'000;
  if (!includes(recipe, Recipe::sdnav4)) return c;
  // paper β = 1 (eq. 9): with TD errors in the hundreds at this reward scale smooth L1 is an L1
  // loss, a median fit whose steps never shrink, and the single critic's estimate climbs past the
  // arrival reward; quadratic within ±100 it is a least-squares fit near the target
  c.smooth_l1_beta = 100.0;
  c.critic_lr = 1e-3;  // paper 4e-3 (Table II): the single critic's steps chase its own estimate upward
  // paper: none. ENV-I's tasks never show a goal farther than ~2.5 km, so an actor extrapolates one
  // in ENV-III (up to 7 km) and dives; clipped at the world's side it sees what it was trained on
  c.goal_distance_limit = 1800.0;
  if (!includes(recipe, Recipe::sdnav5)) return c;
  // paper: one-step targets (Algorithm 1). Three steps of real reward before the bootstrap: less
  // of each target is the single critic's own estimate, so it has less of itself to climb on
  c.n_step = 3;
  if (!includes(recipe, Recipe::sdnav6) || !c.decomposed_actor) return c;
  // paper 32-16 (Fig. 4): the decomposed actor trailed DDPG's and TD3's 64-64 MLPs in the dense
  // world; both sub-networks as wide as theirs (the obstacle branch alone moved nothing)
  c.sddpg_actor.obstacle_hidden = {64, 64};
  c.sddpg_actor.target_hidden = {64, 64};
  return c;
}

}  // namespace sdnav::nets
