// sdnav config: print a run's effective configuration as JSON, the starting point of a config file.
#include <cstdio>
#include <string>

#include "nets/run_config.h"
#include "tools/cli/commands.h"

namespace sdnav::cli {

void add_config_command(CLI::App& app) {
  struct Args {
    std::string algorithm = "sddpg", env, config_path, recipe = "sdnav-1";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("config", "Print the effective JSON config (defaults, a file, a preset)");
  cmd->add_option("--algo", args->algorithm, "sddpg | ddpg | td3")->check(CLI::IsMember({"sddpg", "ddpg", "td3"}));
  cmd->add_option("--env", args->env, "world preset replacing the config's: ENV-I | ENV-II | ENV-III | ENV-IV");
  cmd->add_option("--config", args->config_path, "a config file to check and print in full");
  cmd->add_option("--recipe", args->recipe, "paper | sdnav-1 (default sdnav-1): whose defaults to print")
      ->check(CLI::IsMember({"paper", "sdnav-1"}));
  cmd->callback([args] {
    nets::RunConfig c = args->config_path.empty()
                            ? nets::RunConfig::defaults(args->algorithm, nets::recipe_from_string(args->recipe))
                            : nets::RunConfig::load(args->config_path);
    if (!args->env.empty()) {
      c.env_preset = args->env;
      c.env = nets::recipe_world(c.recipe, args->env);
    }
    std::printf("%s\n", c.to_json().dump(2).c_str());
  });
}

}  // namespace sdnav::cli
