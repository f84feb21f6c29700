// The starting points of every run: `paper`, the paper's literal reading (Table II, eq. 1-13, as
// docs/paper-notes.md resolves its gaps); `sdnav-1`, the first learning recipe (the ε floor);
// `sdnav-2`, which moves the reward's balance and the speed command; `sdnav-3`, which takes the
// hover out of the reward, shortens the replay window and trains in the denser world; and
// `sdnav-4`, which fits the single critics by least squares near their targets at a lower rate and
// clips the goal distance the networks see; and `sdnav-5`, which learns from 3-step returns
// (docs/paper-notes.md, "Learning recipe", gives each departure's measurement). sdnav-4 is the
// default (sdnav-5 waits for its paper budget to be shipped and the regression curves blessed);
// each recipe keeps the departures of the one before it.
//
// Each departure of a recipe is its own setting elsewhere (envs::EnvConfig's reward terms,
// AgentConfig, TrainSettings); this file only lists which settings the recipe moves and to what,
// so the paper's value of every one is one edit away and `recipe: "paper"` restores all of them.
// No recipe changes the evaluation worlds' geometry, the vehicle or the sensors: a model of any
// recipe flies in the ENV-I..IV presets as they are. A recipe may train in another world of the
// same family (sdnav-3 trains at ENV-II's density), which is why the world a run trains in
// (recipe_training_world) and the world a preset names (recipe_world) are two functions. A config
// file names its recipe at the top level ({"recipe": "paper", ...}); absent keys take that
// recipe's defaults.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "core/base/names.h"
#include "envs/env_config.h"
#include "nets/agent/agent_config.h"

namespace sdnav::nets {

enum class Recipe { paper, sdnav1, sdnav2, sdnav3, sdnav4, sdnav5, sdnav6 };
// The words of the config file's "recipe" and of --recipe.
inline constexpr base::NameTable<Recipe, 7> kRecipeNames{{{"paper", Recipe::paper},
                                                          {"sdnav-1", Recipe::sdnav1},
                                                          {"sdnav-2", Recipe::sdnav2},
                                                          {"sdnav-3", Recipe::sdnav3},
                                                          {"sdnav-4", Recipe::sdnav4},
                                                          {"sdnav-5", Recipe::sdnav5},
                                                          {"sdnav-6", Recipe::sdnav6}}};

inline constexpr Recipe kDefaultRecipe = Recipe::sdnav6;

std::string_view to_string(Recipe recipe);
Recipe recipe_from_string(std::string_view text);  // throws naming the known recipes
std::string recipe_choices();                        // "paper | sdnav-1 | ... | sdnav-6"

// The world preset `name` (ENV-I..ENV-IV) with the recipe's reward: the world `sdnav eval --env`
// and Python fly. Its geometry, vehicle and sensors are the preset's for every recipe.
envs::EnvConfig recipe_world(Recipe recipe, std::string_view preset_name);
// The world an agent of the recipe trains in when it is asked to train in `preset_name`:
// recipe_world, with the recipe's training-world departures (sdnav-3 on: density 0.8).
envs::EnvConfig recipe_training_world(Recipe recipe, std::string_view preset_name);
// The agent defaults of `algorithm` under the recipe. DDPG and TD3 take the recipe's departures
// too, and keep their own actor, critic loss and noise: the three ingredients the paper claims
// for SDDPG-NAV, so the comparison isolates those.
AgentConfig recipe_agent(Recipe recipe, const std::string& algorithm);

}  // namespace sdnav::nets
