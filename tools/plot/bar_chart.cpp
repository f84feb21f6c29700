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

std::string label_of(const BarSeries& s) {
  return s.label.empty() ? series_style(s.key).display_name : s.label;
}

std::string format_value(const std::string& format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format.c_str(), v);
  return buf;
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
  Extent xe, ye;
  for (const auto& s : chart.series) {
    for (double v : s.values) ye.add(v);
    for (double v : s.hi) ye.add(v);
    for (double v : s.lo) ye.add(v);
  }
  // Head room above the tallest bar for its printed value.
  if (!chart.value_format.empty() && !ye.empty() && !spec.y.max) ye.add(ye.hi + 0.08 * (ye.hi - *spec.y.min));
  const Axes axes = layout_axes(c, region, spec, xe, ye);
  draw_grid(c, axes, spec);

  Canvas plot = c.clipped(axes.clip_rect());
  const std::size_t n = chart.series.size();
  const double bar_w = kGroupWidth / static_cast<double>(std::max<std::size_t>(n, 1)) * kBarFill;
  const double base = std::max(axes.y_ticks.lo, 0.0);
  std::vector<cv::Point2d> occupied;
  for (std::size_t i = 0; i < n; ++i) {
    const BarSeries& s = chart.series[i];
    const cv::Scalar color = series_style(s.key).color;
    for (std::size_t g = 0; g < s.values.size(); ++g) {
      if (!std::isfinite(s.values[g])) continue;
      const double cx = bar_center(g, i, n);
      const cv::Point2d top_left = axes.to_pixel(cx - bar_w / 2, s.values[g]);
      const cv::Point2d bottom_right = axes.to_pixel(cx + bar_w / 2, base);
      const cv::Rect2d bar(top_left, bottom_right);
      plot.fill_rect(bar, color);
      add_samples(occupied, {bar.tl(), {bar.x + bar.width, bar.y}, bar.br()}, c.pxd(4));
      double label_y = top_left.y;
      if (!s.lo.empty() && std::isfinite(s.lo[g]) && std::isfinite(s.hi[g])) {
        const double px = axes.px_x(cx);
        const double y0 = axes.px_y(s.lo[g]);
        const double y1 = axes.px_y(s.hi[g]);
        plot.line({px, y0}, {px, y1}, kInk, 1.0);
        plot.line({px - c.pxd(kCapHalf), y0}, {px + c.pxd(kCapHalf), y0}, kInk, 1.0);
        plot.line({px - c.pxd(kCapHalf), y1}, {px + c.pxd(kCapHalf), y1}, kInk, 1.0);
        occupied.push_back({px, y1});
        label_y = std::min(label_y, y1);
      }
      if (!chart.value_format.empty()) {
        plot.text(format_value(chart.value_format, s.values[g]), {axes.px_x(cx), label_y - c.pxd(3)},
                  TextRole::kNote, HAlign::kCenter, VAlign::kBottom, kInk);
      }
    }
  }
  draw_frame(c, axes, spec);

  if (!chart.legend) return axes;
  std::vector<LegendEntry> entries;
  for (const auto& s : chart.series) add_unique(entries, {label_of(s), series_style(s.key).color, Glyph::kPatch});
  const cv::Size size = legend_size(c, entries, LegendLayout::kColumn);
  draw_legend(c, entries, place_legend(axes.area, size, occupied, c.pxd(6)), LegendLayout::kColumn);
  return axes;
}

}  // namespace sdnav::tools::plot
