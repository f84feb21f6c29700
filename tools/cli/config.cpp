// sdnav config: print a run's effective configuration as JSON (what `sdnav train` with the same
// flags would use), the starting point of a config file.
#include <cstdio>
#include <memory>

#include "tools/cli/commands.h"
#include "tools/cli/run_config_flags.h"

namespace sdnav::cli {

void add_config_command(CLI::App& app) {
  auto flags = std::make_shared<RunConfigFlags>();
  CLI::App* cmd = app.add_subcommand("config", "Print the effective JSON config (defaults, a file, a preset, the flags)");
  flags->add_to(*cmd);
  cmd->callback([flags] { std::printf("%s\n", flags->resolve().to_json().dump(2).c_str()); });
}

}  // namespace sdnav::cli
