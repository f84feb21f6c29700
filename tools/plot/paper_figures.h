// The paper's metric figures and tables built from one plain struct of evaluation results, so
// that Fig. 7, 9, 10 and Tables III, IV all show the same numbers the same way:
//   Fig. 7    metric_bars     (one category per environment)
//   Fig. 9/10 metric_lines    (x = density x_d or area factor x_a)
//   Table III metric_table    (blocks = environments), markdown_metric_rows
//   Table IV  metric_table    (blocks = refresh intervals), markdown_metric_columns
//   Fig. 5    convergence_chart
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tools/eval/stats.h"
#include "tools/plot/figure.h"
#include "tools/plot/tables.h"

namespace sdnav::tools::plot {

// One evaluation (missions x scenes) of one algorithm in one setting. Rates are fractions.
struct MetricPoint {
  Proportion success, collision, stray;  // with Wilson intervals
  double path_length = std::numeric_limits<double>::quiet_NaN();  // m, successful missions; NaN: none
  std::optional<Interval> path_length_ci;
};

struct AlgorithmMetrics {
  std::string key;                  // palette key
  std::vector<MetricPoint> points;  // one per category / x value / table block
};

// A 2x2 grid: (a) success, (b) collision, (c) stray rate in %, (d) path length in m; one bar
// group per category (environment), one bar per algorithm, Wilson intervals as error bars.
PanelGrid metric_bars(const std::string& title, const std::vector<std::string>& categories,
                      const std::vector<AlgorithmMetrics>& algorithms);

// The same four panels as line charts against `x` (x_label with its unit), with the intervals
// as bands and a marker on every point.
PanelGrid metric_lines(const std::string& title, const std::string& x_label, const std::vector<double>& x,
                       const std::vector<AlgorithmMetrics>& algorithms);

// Four metric rows per block (success, collision, stray: Wilson intervals; path length: its
// interval if given), one column per algorithm; best values bold.
ComparisonTable metric_table(const std::string& block_header, const std::vector<std::string>& block_labels,
                             const std::vector<AlgorithmMetrics>& algorithms);

struct SeedCurves {
  std::string key;
  std::vector<std::vector<double>> runs;  // one reward curve per seed, one value per episode
};

// Fig. 5: episode reward vs episode, each seed smoothed by a trailing moving average of
// `smoothing_window` episodes, then mean ± std across seeds as a band.
LineChart convergence_chart(const std::string& title, const std::vector<SeedCurves>& algorithms,
                            int smoothing_window);

}  // namespace sdnav::tools::plot
