#include "nets/training/run_config.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/base/json_file.h"
#include "core/base/number_text.h"
#include "core/base/settings.h"

namespace sdnav::nets {

RunConfig RunConfig::defaults(const std::string& algorithm, Recipe recipe) {
  RunConfig c;
  c.recipe = recipe;
  c.env = recipe_training_world(recipe, c.env_preset);
  c.agent = recipe_agent(recipe, algorithm);
  return c;
}

namespace {

using base::SettingRange;

const auto visit_settings = [](auto& c, auto& v) {
  v("episodes", c.episodes, kEpisodesRange);
  v("seed", c.seed, base::kSeedRange);
  v("checkpoint_every", c.checkpoint_every, kCheckpointEveryRange);
  v("keep_checkpoints", c.keep_checkpoints, SettingRange::at_least(1));
  v("saved_actor", c.saved_actor, kSavedActorNames);
  v("helper", c.helper);
  v("helper_episodes", c.helper_episodes, SettingRange::at_least(0));
  v("helper_share", c.helper_share, SettingRange::closed(0, 1));
  v("curriculum_world", c.curriculum_world);  // "none" or a preset (RunConfig::validate)
  v("curriculum_episodes", c.curriculum_episodes, SettingRange::at_least(0));
  v("curriculum_revisit_every", c.curriculum_revisit_every, SettingRange::at_least(0));
  v("validate_every", c.validate_every, kValidateEveryRange);
  v("validation_scenes", c.validation_scenes, SettingRange::closed(1, 1000).whole_numbers());
  v("validation_missions", c.validation_missions, SettingRange::closed(1, 10000).whole_numbers());
  v("validation_seed", c.validation_seed, base::kSeedRange);
};

// The evaluation protocol's seed and the tuning seed (docs/evaluation.md): a best model picked on
// either would be judged or tuned on the tasks it was chosen by.
constexpr uint64_t kProtocolSeed = 1000, kTuningSeed = 777;

}  // namespace

nlohmann::json TrainSettings::to_json() const { return base::settings_to_json(*this, visit_settings); }

TrainSettings TrainSettings::from_json(const nlohmann::json& j, const TrainSettings& defaults) {
  TrainSettings t = defaults;
  base::load_settings(j, "train", t, visit_settings);
  return t;  // validated with the whole config
}

void TrainSettings::validate() const {
  base::check_setting_ranges("train", *this, visit_settings);
  if (validation_seed == kProtocolSeed || validation_seed == kTuningSeed)
    throw std::runtime_error("config key train.validation_seed must be neither the evaluation protocol's seed 1000 "
                             "nor the tuning seed 777, got " + std::to_string(validation_seed));
}

bool TrainSettings::flies_curriculum_world(int episode) const {
  if (curriculum_world == "none") return false;
  if (episode <= curriculum_episodes) return true;
  return curriculum_revisit_every > 0 && (episode - curriculum_episodes) % curriculum_revisit_every == 0;
}

nlohmann::json RunConfig::to_json() const {
  return {{"recipe", std::string(to_string(recipe))},
          {"env_preset", env_preset},
          {"env", env.to_json()},
          {"agent", agent.to_json()},
          {"train", train.to_json()}};
}

RunConfig RunConfig::from_json(const nlohmann::json& j) {
  base::SettingsReader r(j, "config");
  // The algorithm and the recipe choose the defaults of every absent key, so they are read first.
  std::string algorithm = "sddpg";
  const nlohmann::json& agent = r.child("agent");
  if (agent.is_object() && agent.contains("algorithm") && agent["algorithm"].is_string())
    algorithm = agent["algorithm"].get<std::string>();
  std::string recipe(to_string(kDefaultRecipe));
  r.read("recipe", recipe);
  RunConfig c = defaults(algorithm, recipe_from_string(recipe));
  r.read("env_preset", c.env_preset);
  c.env = envs::EnvConfig::from_json(r.child("env"), recipe_training_world(c.recipe, c.env_preset));
  c.agent = AgentConfig::from_json(agent, c.agent);
  c.train = TrainSettings::from_json(r.child("train"), c.train);
  r.finish();
  c.validate();
  return c;
}

envs::EnvConfig RunConfig::curriculum_world_config() const {
  return recipe_training_world(recipe, train.curriculum_world);
}

RunConfig RunConfig::load(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("cannot read config file " + path);
  nlohmann::json j;
  try {
    j = base::read_json_file(path);  // strict: no key twice, no 100 MB of whitespace
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("config file ") + e.what());
  }
  try {
    return from_json(j);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void RunConfig::validate() const {
  env.validate();
  agent.validate();
  train.validate();
  if (train.curriculum_world != "none") {
    const bool known = std::find(envs::kEnvPresets.begin(), envs::kEnvPresets.end(), train.curriculum_world) !=
                       envs::kEnvPresets.end();
    base::require_setting(known, "train.curriculum_world", "none or a preset", "'" + train.curriculum_world + "'");
    const envs::EnvConfig first = curriculum_world_config();
    base::require_setting(first.observation_scales() == env.observation_scales(), "train.curriculum_world",
                          "a world with the training world's observation scales", "'" + train.curriculum_world + "'");
  }
  // Potential-based shaping leaves the optimal policy unchanged only with the agent's own discount.
  const bool shaped_by_potential = env.target_reward == envs::TargetReward::potential ||
                                   env.obstacle_reward == envs::ObstacleReward::potential;
  base::require_setting(!shaped_by_potential || env.shaping_gamma == agent.gamma, "env.shaping_gamma",
                        "equal to agent.gamma (" + base::short_text(agent.gamma) + ") when a reward term is potential-based",
                        base::setting_value_text(env.shaping_gamma));
}

}  // namespace sdnav::nets
