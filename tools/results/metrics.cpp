#include "tools/results/metrics.h"

#include <stdexcept>

namespace sdnav::tools {

void require_points(const std::vector<AlgorithmMetrics>& algorithms, std::size_t n, const char* what) {
  for (const auto& a : algorithms)
    if (a.points.size() != n)
      throw std::runtime_error(std::string(what) + ": algorithm '" + a.key + "' needs " + std::to_string(n) +
                               " metric points, got " + std::to_string(a.points.size()));
}

}  // namespace sdnav::tools
