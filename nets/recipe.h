// The starting points of every run: `paper`, the paper's literal reading (Table II, eq. 1-13, as
// docs/paper-notes.md resolves its gaps); `sdnav-1`, the first learning recipe (the ε floor); and
// `sdnav-2`, the recipe under which the agents learn the paper's task (docs/results.md, "Learning
// recipe"). sdnav-2 is the default.
//
// Each departure of a recipe is its own setting elsewhere (envs::EnvConfig's reward terms,
// AgentConfig, TrainSettings); this file only lists which settings the recipe moves and to what,
// so the paper's value of every one is one edit away and `recipe: "paper"` restores all of them.
// No recipe changes the world's geometry, the vehicle or the sensors: a model of any recipe flies
// in the ENV-I..IV presets as they are. A config file names its recipe at the top level
// ({"recipe": "paper", ...}); absent keys take that recipe's defaults.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "core/base/names.h"
#include "envs/env_config.h"
#include "nets/agent_config.h"

namespace sdnav::nets {

enum class Recipe { paper, sdnav1, sdnav2 };
// The words of the config file's "recipe" and of --recipe.
inline constexpr base::NameTable<Recipe, 3> kRecipeNames{
    {{"paper", Recipe::paper}, {"sdnav-1", Recipe::sdnav1}, {"sdnav-2", Recipe::sdnav2}}};

inline constexpr Recipe kDefaultRecipe = Recipe::sdnav2;

std::string_view to_string(Recipe recipe);
Recipe recipe_from_string(std::string_view text);  // throws naming the known recipes
std::string recipe_choices();                        // "paper | sdnav-1 | sdnav-2"

// The world preset `name` (ENV-I..ENV-IV) with the recipe's reward: the world an agent of that
// recipe trains in. Its geometry, vehicle and sensors are the preset's for every recipe.
envs::EnvConfig recipe_world(Recipe recipe, std::string_view preset_name);
// The agent defaults of `algorithm` under the recipe. DDPG and TD3 take the recipe's departures
// too, and keep their own actor, critic loss and noise: the three ingredients the paper claims
// for SDDPG-NAV, so the comparison isolates those.
AgentConfig recipe_agent(Recipe recipe, const std::string& algorithm);

}  // namespace sdnav::nets
