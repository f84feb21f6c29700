// The four metrics of the paper's figures and tables (Fig. 7, 9, 10, Tables III, IV) for one
// evaluation of one algorithm in one setting, with their intervals: what tools/plot draws and
// tools/tables writes, described once so that both show the same numbers under the same names.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/results/stats.h"

namespace sdnav::tools {

enum class Better { kHigher, kLower, kNone };  // which value of a metric is the better one

// One evaluation (missions x scenes). Rates are fractions.
struct MetricPoint {
  Proportion success, collision, stray;  // with Wilson intervals
  double path_length = std::numeric_limits<double>::quiet_NaN();  // m, successful missions; NaN: none
  std::optional<Interval> path_length_ci;

  // The rate of metric 0 (success), 1 (collision) or 2 (stray).
  const Proportion& rate(int metric) const { return metric == 0 ? success : metric == 1 ? collision : stray; }
};

struct MetricInfo {
  std::string_view title;  // a figure panel's: "(a) Success rate"
  std::string_view axis;   // its value axis: "Success rate (%)"
  std::string_view row;    // a table row's: "Success rate"
  Better better;
};
// kMetrics[0..2] are MetricPoint::rate(0..2); kMetrics[3] is the path length.
inline constexpr std::array<MetricInfo, 4> kMetrics{{
    {"(a) Success rate", "Success rate (%)", "Success rate", Better::kHigher},
    {"(b) Collision rate", "Collision rate (%)", "Collision rate", Better::kLower},
    {"(c) Stray rate", "Stray rate (%)", "Stray rate", Better::kLower},
    {"(d) Path length", "Path length (m)", "Path length (m)", Better::kLower},
}};
inline constexpr int kPathLengthMetric = 3;

struct AlgorithmMetrics {
  std::string key;                  // series key (tools/results/series.h)
  std::vector<MetricPoint> points;  // one per category / x value / table block
};

// Throws, naming `what` and the algorithm, unless every algorithm has `n` points.
void require_points(const std::vector<AlgorithmMetrics>& algorithms, std::size_t n, const char* what);

}  // namespace sdnav::tools
