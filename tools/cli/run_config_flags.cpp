#include "tools/cli/run_config_flags.h"

#include "tools/cli/flags.h"

namespace sdnav::cli {

void RunConfigFlags::add_to(CLI::App& cmd) {
  cmd.add_option("--algo", algorithm,
                 algorithm_choices_text() + " (default: the config's, or sddpg)")
      ->check(CLI::IsMember(nets::algorithm_words()));
  cmd.add_option("--recipe", recipe,
                 nets::recipe_choices() + " (default: the config's, or " + std::string(nets::to_string(nets::kDefaultRecipe)) +
                     "): whose defaults apply")
      ->check(recipe_name());
  cmd.add_option("--env", env, "world preset replacing the config's world: " + env_preset_choices())
      ->check(env_preset_name());
  cmd.add_option("--config", config_path, "JSON config (default: the algorithm's built-in defaults, "
                                          "identical to data/configs/<algo>.json)");
  add_number(cmd, "--seed", seed, base::kSeedRange, "run seed", "the config's train.seed");
  add_number(cmd, "--episodes", episodes, nets::kEpisodesRange, "episodes to train", "the config's train.episodes");
  add_number(cmd, "--checkpoint-every", checkpoint_every, nets::kCheckpointEveryRange,
             "episodes between checkpoints (0: only at the end)", "the config's train.checkpoint_every");
  add_number(cmd, "--validate-every", validate_every, nets::kValidateEveryRange,
             "episodes between validations of the saved actor into validation.csv, the best kept as best.safetensors "
             "(0: none)",
             "the config's train.validate_every");
}

nets::RunConfig RunConfigFlags::resolve() const {
  const nets::Recipe chosen = recipe ? nets::recipe_from_string(*recipe) : nets::kDefaultRecipe;
  nets::RunConfig c = config_path.empty() ? nets::RunConfig::defaults(algorithm.value_or("sddpg"), chosen)
                                          : nets::RunConfig::load(config_path);
  if (algorithm && c.agent.algorithm != *algorithm)
    throw UsageError("--algo " + *algorithm + " but " + config_path + " configures " +
                     c.agent.algorithm);
  if (recipe && c.recipe != chosen)
    throw UsageError("--recipe " + *recipe + " but " + config_path + " is recipe " + std::string(nets::to_string(c.recipe)));
  if (env) {
    c.env_preset = *env;
    c.env = nets::recipe_training_world(c.recipe, *env);
  }
  if (seed) c.train.seed = *seed;
  if (episodes) c.train.episodes = *episodes;
  if (checkpoint_every) c.train.checkpoint_every = *checkpoint_every;
  if (validate_every) c.train.validate_every = *validate_every;
  c.validate();
  return c;
}

}  // namespace sdnav::cli
