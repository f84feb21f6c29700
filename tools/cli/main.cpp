// sdnav: train, evaluate and draw UAV navigation policies (see README.md).
#include <cstdio>
#include <exception>
#include <string>

#include "core/isa.h"
#include "nets/policies/model_file.h"
#include "tools/cli/commands.h"
#include "tools/cli/flags.h"

namespace {

// "sdnav train --help": the help of the deepest sub-command the command line reached.
std::string help_hint(const CLI::App& app) {
  std::string command = "sdnav";
  for (const CLI::App* level = &app; level;) {
    const auto chosen = level->get_subcommands();
    level = chosen.empty() ? nullptr : chosen.front();
    if (level) command += " " + level->get_name();
  }
  return command + " --help";
}

}  // namespace

#ifndef SDNAV_VERSION
#define SDNAV_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{"sdnav: UAV navigation policies in 3-D cluttered worlds (SDDPG-NAV, DDPG, TD3)"};
  app.require_subcommand(1);
  // The level decides which machines reproduce this binary's numbers bit for bit (docs/regression.md).
  app.set_version_flag("--version", std::string("sdnav ") + SDNAV_VERSION + "\nsource revision " +
                                        sdnav::nets::source_revision() + "\ninstruction-set level " +
                                        sdnav::core::isa_level());
  sdnav::cli::add_bench_commands(app);
  sdnav::cli::add_act_command(app);
  sdnav::cli::add_train_command(app);
  sdnav::cli::add_config_command(app);
  sdnav::cli::add_eval_command(app);
  sdnav::cli::add_figures_command(app);
  sdnav::cli::add_reproduce_command(app);
  // After the sub-commands, which would inherit it.
  app.footer("Exit status: 0 done, 1 runtime error (a bad file, a failed job), 2 usage error (a bad flag value,\n"
             "conflicting flags, an unknown option), 128+N killed by signal N. Errors are one line on stderr.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own refusals (unknown option, missing value, a flag's range) are usage errors too.
    std::fprintf(stderr, "sdnav: error: %s (see %s)\n", e.what(), help_hint(app).c_str());
    return sdnav::cli::kExitUsage;
  } catch (const sdnav::cli::UsageError& e) {
    std::fprintf(stderr, "sdnav: error: %s (see %s)\n", e.what(), help_hint(app).c_str());
    return sdnav::cli::kExitUsage;
  } catch (const sdnav::cli::Interrupted& e) {
    std::fprintf(stderr, "sdnav: %s\n", e.what());
    return e.exit_status();
  } catch (const std::exception& e) {
    // The one-line contract for bad input: name the problem, exit non-zero.
    std::fprintf(stderr, "sdnav: error: %s\n", e.what());
    return sdnav::cli::kExitRuntimeError;
  }
  return 0;
}
