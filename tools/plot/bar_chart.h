// Grouped bar charts with error bars: one group per category on the x axis (a metric, an
// environment), one bar per series inside a group, for Fig. 7.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tools/plot/axes.h"
#include "tools/plot/canvas.h"

namespace sdnav::tools::plot {

struct BarSeries {
  std::string key;    // palette key
  std::string label;  // legend text; empty: the palette's display name
  std::vector<double> values;         // one per category; NaN: no bar
  std::vector<double> lo, hi;         // empty, or absolute interval bounds per category
};

struct BarChart {
  AxesSpec axes;  // axes.x_categories names the groups; y starts at 0 unless axes.y.min is set
  std::vector<BarSeries> series;
  bool legend = true;
  // printf format of the value printed above each bar, e.g. "%.1f"; empty: no values.
  std::string value_format;
};

// Centre of bar `i` of `n` in group `g`, in x data units.
double bar_center(std::size_t g, std::size_t i, std::size_t n);

// Throws when a series has not one value (and interval) per category.
void validate(const BarChart& chart);

// Returns the axes: categories at x = 0 .. n-1, bar i of n centred at bar_center(g, i, n).
Axes draw_bar_chart(Canvas& canvas, cv::Rect region, const BarChart& chart);

}  // namespace sdnav::tools::plot
