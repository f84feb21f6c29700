// sdnav: train, evaluate and draw UAV navigation policies (see README.md).
#include <cstdio>
#include <exception>
#include <string>

#include "core/isa.h"
#include "nets/model_file.h"
#include "tools/cli/commands.h"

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A usage error is bad input too: one line, like every other error.
    std::fprintf(stderr, "sdnav: error: %s (see --help)\n", e.what());
    return e.get_exit_code();
  } catch (const std::exception& e) {
    // The one-line contract for bad input: name the problem, exit non-zero.
    std::fprintf(stderr, "sdnav: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
