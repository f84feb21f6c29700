#include "tools/plot/bar_chart.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tools/plot/legend.h"
#include "tools/plot/palette.h"

namespace sdnav::tools::plot {
namespace {

constexpr double kGroupWidth = 0.8;  // of one category slot
constexpr double kBarFill = 0.88;    // of one bar slot (a small gap between bars)
constexpr double kCapHalf = 4.0;     // error bar cap, px at scale 1

std::string format_value(const std::string& format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format.c_str(), v);
  return buf;
}

// The y extent the bars, their intervals and (with head room) their printed values need.
Extent value_extent(const BarChart& chart, double y_min) {
  Extent ye;
  for (const auto& s : chart.series) {
    for (double v : s.values) ye.add(v);
    for (double v : s.hi) ye.add(v);
    for (double v : s.lo) ye.add(v);
  }
  // Head room above the tallest bar for its printed value.
  if (!chart.value_format.empty() && !ye.empty() && !chart.axes.y.max) ye.add(ye.hi + 0.08 * (ye.hi - y_min));
  return ye;
}

// The interval [lo, hi] of a bar as a capped vertical line at pixel column px; returns the pixel
// row of its upper end.
double draw_interval(Canvas& plot, const Axes& axes, double px, double lo, double hi) {
  const double y0 = axes.px_y(lo), y1 = axes.px_y(hi), cap = plot.pxd(kCapHalf);
  plot.line({px, y0}, {px, y1}, kInk, 1.0);
  plot.line({px - cap, y0}, {px + cap, y0}, kInk, 1.0);
  plot.line({px - cap, y1}, {px + cap, y1}, kInk, 1.0);
  return y1;
}

// Bar g of series i (of n): the bar from `base` to its value, its interval, its printed value.
// What it covers goes into `occupied`, for the legend's placement.
void draw_bar(Canvas& plot, const Axes& axes, const BarChart& chart, std::size_t i, std::size_t g, double base,
              std::vector<cv::Point2d>& occupied) {
  const BarSeries& s = chart.series[i];
  const std::size_t n = chart.series.size();
  const double cx = bar_center(g, i, n), half_width = kGroupWidth / static_cast<double>(n) * kBarFill / 2;
  const cv::Point2d top_left = axes.to_pixel(cx - half_width, s.values[g]);
  const cv::Rect2d bar(top_left, axes.to_pixel(cx + half_width, base));
  plot.fill_rect(bar, series_style(s.key).color);
  add_samples(occupied, {bar.tl(), {bar.x + bar.width, bar.y}, bar.br()}, plot.pxd(4));
  double label_y = top_left.y;
  if (!s.lo.empty() && std::isfinite(s.lo[g]) && std::isfinite(s.hi[g])) {
    const double px = axes.px_x(cx);
    const double top = draw_interval(plot, axes, px, s.lo[g], s.hi[g]);
    occupied.push_back({px, top});
    label_y = std::min(label_y, top);
  }
  if (!chart.value_format.empty()) {
    plot.text(format_value(chart.value_format, s.values[g]), {axes.px_x(cx), label_y - plot.pxd(3)},
              TextRole::kNote, HAlign::kCenter, VAlign::kBottom, kInk);
  }
}

}  // namespace

double bar_center(std::size_t g, std::size_t i, std::size_t n) {
  const double slot = kGroupWidth / static_cast<double>(n);
  return static_cast<double>(g) - kGroupWidth / 2 + slot * (static_cast<double>(i) + 0.5);
}

void validate(const BarChart& chart) {
  const std::size_t n = chart.axes.x_categories.size();
  if (n == 0) throw std::runtime_error("bar chart: axes.x_categories must name at least one group");
  for (const auto& s : chart.series) {
    if (s.values.size() != n) {
      throw std::runtime_error("bar chart: series '" + s.key + "' needs " + std::to_string(n) +
                               " values (one per category), got " + std::to_string(s.values.size()));
    }
    const bool ci = !s.lo.empty() || !s.hi.empty();
    if (ci && (s.lo.size() != n || s.hi.size() != n)) {
      throw std::runtime_error("bar chart: series '" + s.key + "' needs one interval per category");
    }
  }
}

Axes draw_bar_chart(Canvas& c, cv::Rect region, const BarChart& chart) {
  validate(chart);
  AxesSpec spec = chart.axes;
  if (!spec.y.min) spec.y.min = 0.0;
  const Axes axes = layout_axes(c, region, spec, Extent{}, value_extent(chart, *spec.y.min));
  draw_grid(c, axes, spec);

  Canvas plot = c.clipped(axes.clip_rect());
  const double base = std::max(axes.y_ticks.lo, 0.0);
  std::vector<cv::Point2d> occupied;
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    for (std::size_t g = 0; g < chart.series[i].values.size(); ++g)
      if (std::isfinite(chart.series[i].values[g])) draw_bar(plot, axes, chart, i, g, base, occupied);
  }
  draw_frame(c, axes, spec);
  if (chart.legend) draw_series_legend(c, chart.series, Glyph::kPatch, axes.area, occupied);
  return axes;
}

}  // namespace sdnav::tools::plot
