#include "nets/run_config.h"

#include <filesystem>
#include <tuple>

#include "core/base/json_file.h"
#include "core/base/number_text.h"
#include "core/base/settings_reader.h"

namespace sdnav::nets {

RunConfig RunConfig::defaults(const std::string& algorithm, Recipe recipe) {
  RunConfig c;
  c.recipe = recipe;
  c.env = recipe_world(recipe, c.env_preset);
  c.agent = recipe_agent(recipe, algorithm);
  return c;
}

nlohmann::json RunConfig::to_json() const {
  return {{"recipe", std::string(to_string(recipe))},
          {"env_preset", env_preset},
          {"env", env.to_json()},
          {"agent", agent.to_json()},
          {"train",
           {{"episodes", train.episodes},
            {"seed", train.seed},
            {"checkpoint_every", train.checkpoint_every},
            {"keep_checkpoints", train.keep_checkpoints},
            {"saved_actor", base::choice_name(kSavedActorNames, train.saved_actor)},
            {"helper", base::choice_name(kTrainingHelperNames, train.helper)},
            {"helper_episodes", train.helper_episodes},
            {"helper_share", train.helper_share}}}};
}

RunConfig RunConfig::from_json(const nlohmann::json& j) {
  base::SettingsReader r(j, "config");
  std::string algorithm = "sddpg";
  const nlohmann::json& agent = r.child("agent");
  if (agent.is_object() && agent.contains("algorithm") && agent["algorithm"].is_string())
    algorithm = agent["algorithm"].get<std::string>();
  std::string recipe(to_string(kDefaultRecipe));
  r.read("recipe", recipe);
  RunConfig c = defaults(algorithm, recipe_from_string(recipe));
  r.read("env_preset", c.env_preset);
  c.env = envs::EnvConfig::from_json(r.child("env"), recipe_world(c.recipe, c.env_preset));
  c.agent = AgentConfig::from_json(agent, c.agent);
  base::SettingsReader t(r.child("train"), "train");
  t.read("episodes", c.train.episodes);
  t.read("seed", c.train.seed);
  t.read("checkpoint_every", c.train.checkpoint_every);
  t.read("keep_checkpoints", c.train.keep_checkpoints);
  t.read_choice("saved_actor", c.train.saved_actor, kSavedActorNames);
  t.read_choice("helper", c.train.helper, kTrainingHelperNames);
  t.read("helper_episodes", c.train.helper_episodes);
  t.read("helper_share", c.train.helper_share);
  t.finish();
  r.finish();
  c.validate();
  return c;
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
  for (auto [key, range, value] : {std::tuple{"train.episodes", kEpisodesRange, train.episodes},
                                   {"train.checkpoint_every", kCheckpointEveryRange, train.checkpoint_every}})
    if (!range.contains(value)) throw std::runtime_error(range.violation("config key " + std::string(key), std::to_string(value)));
  base::require_setting(train.helper_episodes >= 0, "train.helper_episodes", ">= 0", std::to_string(train.helper_episodes));
  base::require_setting(train.helper_share >= 0 && train.helper_share <= 1, "train.helper_share", "in [0, 1]",
                  std::to_string(train.helper_share));
  base::require_setting(train.keep_checkpoints >= 1, "train.keep_checkpoints", ">= 1", std::to_string(train.keep_checkpoints));
  // Potential-based shaping leaves the optimal policy unchanged only with the agent's own discount.
  const bool shaped_by_potential = env.target_reward == envs::TargetReward::potential ||
                                   env.obstacle_reward == envs::ObstacleReward::potential;
  base::require_setting(!shaped_by_potential || env.shaping_gamma == agent.gamma, "env.shaping_gamma",
                        "equal to agent.gamma (" + base::short_text(agent.gamma) + ") when a reward term is potential-based",
                        base::short_text(env.shaping_gamma));
}

}  // namespace sdnav::nets
