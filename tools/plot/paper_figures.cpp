#include "tools/plot/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sdnav::tools::plot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Value and interval of a metric in display units (rates in %).
struct Shown {
  double value, lo, hi;
};

Shown shown(const MetricPoint& p, int metric) {
  if (metric < kPathLengthMetric) {
    const Proportion& r = p.rate(metric);
    return {100 * r.rate, 100 * r.ci.lo, 100 * r.ci.hi};
  }
  // No value, no interval: a band or error bar without its line or bar would mislead.
  if (p.path_length_ci && std::isfinite(p.path_length)) {
    return {p.path_length, p.path_length_ci->lo, p.path_length_ci->hi};
  }
  return {p.path_length, kNaN, kNaN};
}

AxisSpec metric_axis(int metric) {
  AxisSpec axis;
  axis.label = std::string(kMetrics[metric].axis);
  if (metric < kPathLengthMetric) {
    axis.min = 0.0;
    axis.max = 100.0;
  }
  return axis;
}

// One panel per metric (success, collision and stray rate, path length): a Chart with the
// metric's title and y axis, its series added by add_series(chart, metric).
template <class Chart, class AddSeries>
PanelGrid metric_panels(const std::string& title, const AddSeries& add_series) {
  PanelGrid grid;
  grid.title = title;
  for (int m = 0; m < static_cast<int>(kMetrics.size()); ++m) {
    Chart chart;
    chart.axes.title = std::string(kMetrics[m].title);
    chart.axes.y = metric_axis(m);
    add_series(chart, m);
    grid.panels.push_back(chart);
  }
  return grid;
}

}  // namespace

PanelGrid metric_bars(const std::string& title, const std::vector<std::string>& categories,
                      const std::vector<AlgorithmMetrics>& algorithms) {
  require_points(algorithms, categories.size(), "metric_bars");
  return metric_panels<BarChart>(title, [&](BarChart& chart, int m) {
    chart.axes.x_categories = categories;
    for (const auto& a : algorithms) {
      BarSeries s{a.key, "", {}, {}, {}};
      for (const auto& p : a.points) {
        const Shown v = shown(p, m);
        s.values.push_back(v.value);
        s.lo.push_back(v.lo);
        s.hi.push_back(v.hi);
      }
      chart.series.push_back(s);
    }
  });
}

PanelGrid metric_lines(const std::string& title, const std::string& x_label, const std::vector<double>& x,
                       const std::vector<AlgorithmMetrics>& algorithms) {
  require_points(algorithms, x.size(), "metric_lines");
  return metric_panels<LineChart>(title, [&](LineChart& chart, int m) {
    chart.axes.x.label = x_label;
    for (const auto& a : algorithms) {
      LineSeries s{a.key, "", x, {}, {}, {}, true};
      bool has_band = false;
      for (const auto& p : a.points) {
        const Shown v = shown(p, m);
        s.y.push_back(v.value);
        s.band_lo.push_back(v.lo);
        s.band_hi.push_back(v.hi);
        has_band = has_band || (std::isfinite(v.lo) && std::isfinite(v.hi));
      }
      if (!has_band) {  // no interval anywhere: no band
        s.band_lo.clear();
        s.band_hi.clear();
      }
      chart.series.push_back(s);
    }
  });
}

LineChart convergence_chart(const std::string& title, const std::vector<SeedCurves>& algorithms,
                            int smoothing_window) {
  LineChart chart;
  chart.axes.title = title;
  chart.axes.x.label = "Episode";
  chart.axes.y.label = "Episode reward";
  for (const auto& a : algorithms) {
    if (a.runs.empty()) throw std::runtime_error("convergence_chart: algorithm '" + a.key + "' has no runs");
    // Seeds may have stopped at different episodes (an interrupted run): use the common part.
    std::size_t episodes = a.runs.front().size();
    for (const auto& r : a.runs) episodes = std::min(episodes, r.size());
    std::vector<std::vector<double>> runs;
    for (const auto& r : a.runs) runs.emplace_back(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(episodes));
    std::vector<double> x(episodes);
    for (std::size_t i = 0; i < episodes; ++i) x[i] = static_cast<double>(i + 1);
    chart.series.push_back(series_over_seeds(a.key, x, runs, smoothing_window));
  }
  return chart;
}

}  // namespace sdnav::tools::plot
