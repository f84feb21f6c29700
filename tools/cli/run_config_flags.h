// The flags that choose a training run's configuration, shared by `sdnav train` (the run it does)
// and `sdnav config` (the run it prints): the built-in defaults of --algo (sddpg) or a --config file, then
// --recipe, --env, --seed, --episodes and --checkpoint-every on top. A numeric flag that is absent leaves the
// config's value; a given one is checked with the config key's own range (nets/training/run_config.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "nets/training/run_config.h"

namespace sdnav::cli {

struct RunConfigFlags {
  std::optional<std::string> algorithm;  // absent: the config file's, or sddpg
  std::optional<std::string> recipe;     // absent: the config file's, or sdnav-1 (nets/agent/recipe.h)
  std::optional<std::string> env;
  std::string config_path;
  std::optional<std::uint64_t> seed;
  std::optional<int> episodes;
  std::optional<int> checkpoint_every;
  std::optional<int> validate_every;

  void add_to(CLI::App& cmd);
  // Throws a runtime error for a bad config file, a UsageError for flags that contradict it.
  nets::RunConfig resolve() const;
};

}  // namespace sdnav::cli
