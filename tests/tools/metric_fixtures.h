// Evaluation numbers shared by the tests of the tables and of the paper's metric figures: two
// algorithms in two worlds, one of them with no success (its path length NaN).
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "tools/results/metrics.h"
#include "tools/results/stats.h"

namespace sdnav::tools::testing_metrics {

inline MetricPoint point(int success, int collision, int stray, double path) {
  const int n = success + collision + stray;
  return {proportion(success, n), proportion(collision, n), proportion(stray, n), path, std::nullopt};
}

inline std::vector<AlgorithmMetrics> two_algorithms() {
  return {{"sddpg", {point(936, 58, 6, 1176.11), point(893, 90, 17, 2387.69)}},
          {"ddpg", {point(358, 360, 282, 1217.89), point(0, 900, 100, NAN)}}};
}

}  // namespace sdnav::tools::testing_metrics
