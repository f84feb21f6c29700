#include "nets/recipe.h"

#include <stdexcept>

#include "core/base/names.h"

namespace sdnav::nets {

std::string_view to_string(Recipe recipe) { return base::name_of(kRecipeNames, recipe); }

std::string recipe_choices() { return base::joined_names(kRecipeNames, " | ", " | "); }

Recipe recipe_from_string(std::string_view text) {
  if (const auto recipe = base::mode_named(kRecipeNames, text)) return *recipe;
  throw std::runtime_error("unknown recipe '" + std::string(text) + "' (known: " +
                           base::joined_names(kRecipeNames, ", ", ", ") + ")");
}

envs::EnvConfig recipe_world(Recipe recipe, std::string_view preset_name) {
  envs::EnvConfig c = envs::EnvConfig::preset(preset_name);
  if (recipe != Recipe::sdnav2) return c;
  // The reward only: docs/paper-notes.md, "Learning recipe", gives the measurement behind each line.
  c.obstacle_penalty_scale = 0.0;  // paper σ = 50: every step through clutter costs more than approaching earns
  c.step_reward = -1.0;            // paper -5: a hover or a crash is the cheaper failure
  c.approach_gain_limit = envs::ApproachGainLimit::stopping;  // paper: r_tag pays for speed the sensors cannot justify
  return c;
}

AgentConfig recipe_agent(Recipe recipe, const std::string& algorithm) {
  AgentConfig c = AgentConfig::defaults(algorithm);
  if (recipe == Recipe::paper) return c;
  // docs/paper-notes.md, "Learning recipe", gives the measurement behind each line.
  c.epsilon_min = 0.05;  // paper: 0.001 (Algorithm 1, line 23); moot for the constant-noise baselines
  if (recipe == Recipe::sdnav1) return c;
  c.speed_action = SpeedAction::target;  // paper: eq. (1)'s Δv, flat at a hover, where braking does nothing
  return c;
}

}  // namespace sdnav::nets
