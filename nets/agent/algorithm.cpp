#include "nets/agent/algorithm.h"

#include <stdexcept>

#include "core/base/registry.h"
#include "nets/agent/algorithms/builtin.h"

namespace sdnav::nets {
namespace {

// Made on first use, so an AlgorithmRegistration in another file's static initialisation finds
// the built-in ones already there, whatever the order the program initialises its files in.
base::Registry<Algorithm>& registry() {
  static base::Registry<Algorithm> algorithms(builtin_algorithms(), "algorithm");
  return algorithms;
}

}  // namespace

std::vector<Algorithm> builtin_algorithms() {
  return {sddpg_algorithm(), ddpg_algorithm(), td3_algorithm(), sddpg_twin_algorithm()};
}

void register_algorithm(Algorithm algorithm) {
  if (!algorithm.configure) throw std::invalid_argument("algorithm '" + algorithm.name + "' has no configure");
  registry().add(std::move(algorithm));
}

const Algorithm* find_algorithm(std::string_view name) { return registry().find(name); }

std::vector<std::string> algorithm_words() { return registry().names(); }

std::string algorithm_choices() { return registry().choices(); }

}  // namespace sdnav::nets
