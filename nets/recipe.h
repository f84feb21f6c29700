// The two starting points of every run: `paper`, the paper's literal reading (Table II, eq. 1-13,
// as docs/paper-notes.md resolves its gaps), and `sdnav-1`, the learning recipe under which the
// agents learn the paper's task (docs/results.md, "Learning recipe"). The recipe is the default.
//
// Each departure of the recipe is its own setting elsewhere (envs::EnvConfig, AgentConfig,
// TrainSettings); this file only lists which settings the recipe moves and to what, so the
// paper's value of every one is one edit away and `recipe: "paper"` restores all of them.
// A config file names its recipe at the top level ({"recipe": "paper", ...}); absent keys take
// that recipe's defaults.
#pragma once

#include <string>
#include <string_view>

#include "envs/env_config.h"
#include "nets/agent_config.h"

namespace sdnav::nets {

enum class Recipe { paper, sdnav1 };

inline constexpr Recipe kDefaultRecipe = Recipe::sdnav1;

std::string_view to_string(Recipe recipe);
Recipe recipe_from_string(std::string_view text);  // throws naming the known recipes

// The world preset `name` (ENV-I..ENV-IV) with the recipe's departures for the UAV (sensors,
// speed action) and the reward: the world an agent of that recipe trains and flies in.
envs::EnvConfig recipe_world(Recipe recipe, std::string_view preset_name);
// The agent defaults of `algorithm` under the recipe. DDPG and TD3 take the recipe's departures
// too, and keep their own actor, critic loss and noise: the three ingredients the paper claims
// for SDDPG-NAV, so the comparison isolates those.
AgentConfig recipe_agent(Recipe recipe, const std::string& algorithm);

}  // namespace sdnav::nets
