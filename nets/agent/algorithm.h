// An algorithm is one configuration of the agent (nets/agent/agent_config.h): a word and what it
// sets of the agent's switches (its actor, critic loss, exploration noise and its decay, twin
// critics, policy delay, target smoothing) on Table II's settings, which every algorithm shares so
// that a comparison isolates what each one changes. Each of the library's algorithms is one file
// of nets/agent/algorithms/ that reads top to bottom as what it is, listed once by
// builtin_algorithms(); a program adds another with an AlgorithmRegistration in a file of its own
// (tests/tools/toy_algorithm.cpp). The recipes (nets/agent/recipe.h) then move its settings, and
// `sdnav config --algo NAME [--recipe R]` prints the whole result.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/registry.h"

namespace sdnav::nets {

struct AgentConfig;

struct Algorithm {
  std::string name;          // --algo, agent.algorithm, a model file's "algorithm", its series key
  std::string display_name;  // in figures and tables
  std::uint32_t colour = 0;  // 0xRRGGBB of its series in figures
  // Sets the algorithm's switches on a config that holds Table II's defaults.
  std::function<void(AgentConfig&)> configure;
};

// The library's own, in the order tables and figures list them: sddpg, ddpg, td3, sddpg-twin.
std::vector<Algorithm> builtin_algorithms();

// Every registered algorithm, the built-in ones first: find(name), names() (what --algo accepts)
// and choices() ("sddpg, ddpg, td3, sddpg-twin", for messages that list what is known).
const base::Registry<Algorithm>& algorithms();
inline const Algorithm* find_algorithm(std::string_view name) { return algorithms().find(name); }
inline std::vector<std::string> algorithm_words() { return algorithms().names(); }

// Registers an algorithm when a program starts: one object at namespace scope in the file that
// defines it. Throws naming it when its name is taken or empty, or it configures nothing.
struct AlgorithmRegistration {
  explicit AlgorithmRegistration(Algorithm algorithm);
};

}  // namespace sdnav::nets
