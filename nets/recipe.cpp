#include "nets/recipe.h"

#include <stdexcept>

namespace sdnav::nets {

std::string_view to_string(Recipe recipe) { return recipe == Recipe::paper ? "paper" : "sdnav-1"; }

Recipe recipe_from_string(std::string_view text) {
  if (text == "paper") return Recipe::paper;
  if (text == "sdnav-1") return Recipe::sdnav1;
  throw std::runtime_error("unknown recipe '" + std::string(text) + "' (known: paper, sdnav-1)");
}

envs::EnvConfig recipe_world(Recipe recipe, std::string_view preset_name) {
  // sdnav-1 flies the paper's world and UAV: the world-side candidates (range_finder_beam_depth,
  // speed_action, approach_distance, walls_in_obstacle_reward, altitude_floor) were measured on
  // seed sets and none helped (docs/results.md, "Learning recipe"); they stay settings.
  (void)recipe;
  return envs::EnvConfig::preset(preset_name);
}

AgentConfig recipe_agent(Recipe recipe, const std::string& algorithm) {
  AgentConfig c = AgentConfig::defaults(algorithm);
  if (recipe == Recipe::paper) return c;
  // docs/paper-notes.md, "Learning recipe", gives the measurement behind each line.
  c.epsilon_min = 0.05;  // paper: 0.001 (Algorithm 1, line 23); moot for the constant-noise baselines
  return c;
}

}  // namespace sdnav::nets
