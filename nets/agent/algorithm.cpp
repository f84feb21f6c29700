#include "nets/agent/algorithm.h"

#include <stdexcept>

#include "nets/agent/algorithms/builtin.h"

namespace sdnav::nets {
namespace {

base::Registry<Algorithm>& registered() { return base::program_registry(builtin_algorithms, "algorithm"); }

}  // namespace

std::vector<Algorithm> builtin_algorithms() {
  return {sddpg_algorithm(), ddpg_algorithm(), td3_algorithm(), sddpg_twin_algorithm()};
}

const base::Registry<Algorithm>& algorithms() { return registered(); }

AlgorithmRegistration::AlgorithmRegistration(Algorithm algorithm) {
  if (!algorithm.configure) throw std::invalid_argument("algorithm '" + algorithm.name + "' configures nothing");
  registered().add(std::move(algorithm));
}

}  // namespace sdnav::nets
