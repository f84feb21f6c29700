// sdnav: train, evaluate and draw UAV navigation policies (see README.md).
#include <cstdio>
#include <exception>

#include "tools/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"sdnav: UAV navigation policies in 3-D cluttered worlds (SDDPG-NAV, DDPG, TD3)"};
  app.require_subcommand(1);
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
  } catch (const CLI::ParseError& e) {
    // A usage error is bad input too: one line, like every other error.
    std::fprintf(stderr, "sdnav: error: %s (see --help)\n", e.what());
    return 2;  // the shell's convention for a usage error
  } catch (const sdnav::cli::Interrupted& e) {
    std::fprintf(stderr, "sdnav: %s\n", e.what());
    return e.exit_status();
  } catch (const std::exception& e) {
    // The one-line contract for bad input: name the problem, exit non-zero.
    std::fprintf(stderr, "sdnav: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
