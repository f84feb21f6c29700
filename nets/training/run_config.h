// One training run's whole configuration: the world, the agent, the loop.
//
// A config file (data/configs/<algo>.json) is this struct as JSON:
//   {"env_preset": "ENV-I", "env": {...}, "agent": {...}, "train": {...}}
// "env" overrides the preset's fields; every key of every section is documented in
// docs/configuration.md, and an unknown key or an out-of-range value is refused naming it.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/base/names.h"
#include "core/base/setting_range.h"

#include "envs/env_config.h"
#include "nets/agent/agent_config.h"
#include "nets/agent/recipe.h"

namespace sdnav::nets {

// The ranges of the loop's numbers that a flag also sets: `sdnav train` and `sdnav config` check
// their --episodes and --checkpoint-every with them (and --seed with base::kSeedRange).
inline constexpr base::SettingRange kEpisodesRange = base::SettingRange::above(0).whole_numbers();
inline constexpr base::SettingRange kCheckpointEveryRange =
    base::SettingRange::at_least(0).whole_numbers().noting("0 = only at the end");
inline constexpr base::SettingRange kValidateEveryRange = base::SettingRange::at_least(0).whole_numbers().noting("0 = none");

enum class SavedActor { target, online };
// The words a config file uses for them.
inline constexpr base::NameTable<SavedActor, 2> kSavedActorNames{
    {{"target", SavedActor::target}, {"online", SavedActor::online}}};

struct TrainSettings {
  int episodes = 2000;        // E in Algorithm 1 (§IV-A)
  uint64_t seed = 0;
  int checkpoint_every = 100;  // episodes; 0 = only the final checkpoint
  int keep_checkpoints = 2;    // older checkpoints are deleted (each holds the replay buffer)
  // Which actor model.safetensors holds: "target" (the Polyak-averaged one) or "online". The paper
  // does not say; frozen, the target actor flew better (docs/paper-notes.md, "Saved actor").
  SavedActor saved_actor = SavedActor::target;
  // A non-expert helper (the paper's [25] is "DRL with non-expert helpers"): in episode e the
  // controller `helper` ("none", or any controller's name: apf, wallfollow, ...) flies instead of
  // the actor with probability helper_share * (1 - (e - 1) / helper_episodes), so its share decays
  // to 0 after helper_episodes.
  // Its transitions train the agent like any other; the saved actor always flies alone.
  std::string helper = "none";  // the name is checked by the trainer, which links the controllers
  int helper_episodes = 0;
  double helper_share = 1.0;
  // A curriculum: the first curriculum_episodes episodes fly the training world of the preset
  // curriculum_world under the run's recipe (e.g. ENV-I, before a walls world), the rest the
  // config's world. "none" (the paper's): the config's world throughout. Both worlds must share
  // the observation's scales, since one actor reads both. After the curriculum, every
  // curriculum_revisit_every-th episode flies its world again, so the first world is not forgotten
  // (0: never; a departure of ours, the paper has no curriculum).
  std::string curriculum_world = "none";
  int curriculum_episodes = 0;
  int curriculum_revisit_every = 0;
  // Validation during training, as Stable-Baselines3's EvalCallback does: every validate_every
  // episodes the saved actor flies validation_scenes x validation_missions missions of
  // validation_seed in the training world, greedily; the scores go to validation.csv and the best
  // so far is kept as best.safetensors (nets/training/run_directory.h). 0 = none. The seed is never the
  // evaluation protocol's (1000) nor the tuning seed (777), so a best model is not picked on the
  // tasks it is judged or tuned on.
  int validate_every = 0;
  int validation_scenes = 2;
  int validation_missions = 25;
  uint64_t validation_seed = 4242;

  nlohmann::json to_json() const;
  // Keys absent from `j` keep `defaults`' value; an unknown key or a bad value throws naming it.
  static TrainSettings from_json(const nlohmann::json& j, const TrainSettings& defaults);
  void validate() const;
  // Whether episode `episode` (from 1) flies curriculum_world rather than the config's world.
  bool flies_curriculum_world(int episode) const;
};

struct RunConfig {
  Recipe recipe = kDefaultRecipe;  // whose defaults the absent keys take (nets/agent/recipe.h)
  std::string env_preset = "ENV-I";
  envs::EnvConfig env = recipe_training_world(kDefaultRecipe, "ENV-I");  // the world the run trains in
  AgentConfig agent = recipe_agent(kDefaultRecipe, "sddpg");
  TrainSettings train;

  // Built-in defaults of an algorithm under a recipe (equal to data/configs/<algo>.json for the
  // default recipe and data/configs/paper/<algo>.json for the paper's; a test keeps them so).
  static RunConfig defaults(const std::string& algorithm, Recipe recipe = kDefaultRecipe);
  nlohmann::json to_json() const;
  // Sections absent from j keep the defaults of j's "recipe" and "agent.algorithm" (or the
  // default recipe and sddpg).
  static RunConfig from_json(const nlohmann::json& j);
  static RunConfig load(const std::string& path);  // errors name the file
  // The world of train.curriculum_world under this run's recipe (not "none").
  envs::EnvConfig curriculum_world_config() const;
  void validate() const;
};

}  // namespace sdnav::nets
