// Line charts: one polyline per series with an optional shaded band (mean ± std over seeds),
// for Fig. 5 (episode reward vs episode) and the panels of Fig. 9 and 10 (a metric vs density or
// area factor).
#pragma once

#include <string>
#include <vector>

#include "tools/plot/axes.h"
#include "tools/plot/canvas.h"

namespace sdnav::tools::plot {

struct LineSeries {
  std::string key;                     // palette key ("sddpg", "td3", ...)
  std::string label;                   // legend text; empty: the palette's display name
  std::vector<double> x, y;
  std::vector<double> band_lo, band_hi;  // empty, or one per point: the shaded band
  bool markers = false;                // a dot on every point (sweeps with few x values)
};

struct LineChart {
  AxesSpec axes;
  std::vector<LineSeries> series;
  bool legend = true;
};

// Trailing moving average: out[i] = mean(y[max(0, i-window+1) .. i]); the first points average
// what is there. window 1 returns y. Throws when window < 1.
std::vector<double> moving_average(const std::vector<double>& y, int window);

// Mean ± sample std across runs (one vector per seed, all the same length), each run smoothed
// first with moving_average(window). Throws on no runs or runs of different lengths.
LineSeries series_over_seeds(const std::string& key, const std::vector<double>& x,
                             const std::vector<std::vector<double>>& runs, int smoothing_window);

// Throws when a series' x, y and band sizes disagree.
void validate(const LineChart& chart);

// Draws the chart into `region` of the canvas; the legend is drawn when chart.legend is set.
// Returns the axes (plot area and data-to-pixel transform) for annotations and tests.
Axes draw_line_chart(Canvas& canvas, cv::Rect region, const LineChart& chart);

}  // namespace sdnav::tools::plot
