// The paper's metric figures, from the metric points that Tables III and IV are written from too
// (tools/results/metrics.h, tools/tables/tables.h):
//   Fig. 7    metric_bars     (one category per environment)
//   Fig. 9/10 metric_lines    (x = density x_d or area factor x_a)
//   Fig. 5    convergence_chart
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tools/plot/figure.h"
#include "tools/results/metrics.h"

namespace sdnav::tools::plot {

// A 2x2 grid: (a) success, (b) collision, (c) stray rate in %, (d) path length in m; one bar
// group per category (environment), one bar per algorithm, Wilson intervals as error bars.
PanelGrid metric_bars(const std::string& title, const std::vector<std::string>& categories,
                      const std::vector<AlgorithmMetrics>& algorithms);

// The same four panels as line charts against `x` (x_label with its unit), with the intervals
// as bands and a marker on every point.
PanelGrid metric_lines(const std::string& title, const std::string& x_label, const std::vector<double>& x,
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
