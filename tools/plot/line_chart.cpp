#include "tools/plot/line_chart.h"

#include <cmath>
#include <stdexcept>

#include "tools/plot/legend.h"
#include "tools/plot/palette.h"

namespace sdnav::tools::plot {
namespace {

constexpr double kBandOpacity = 0.22;
constexpr double kLineWidth = 2.0;

void add_extents(const LineSeries& s, Extent& x, Extent& y) {
  for (double v : s.x) x.add(v);
  for (double v : s.y) y.add(v);
  for (double v : s.band_lo) y.add(v);
  for (double v : s.band_hi) y.add(v);
}

// Consecutive runs of finite points: a NaN (a missing value) breaks the line.
std::vector<std::vector<cv::Point2d>> pixel_runs(const Axes& axes, const std::vector<double>& x,
                                                 const std::vector<double>& y) {
  std::vector<std::vector<cv::Point2d>> runs(1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      runs.back().push_back(axes.to_pixel(x[i], y[i]));
    } else if (!runs.back().empty()) {
      runs.emplace_back();
    }
  }
  return runs;
}

// One polygon per run of points whose x and both band ends are finite (NaN breaks the band).
void draw_band(Canvas& c, const Axes& axes, const LineSeries& s, const cv::Scalar& color) {
  const auto finite = [&](std::size_t i) {
    return std::isfinite(s.x[i]) && std::isfinite(s.band_lo[i]) && std::isfinite(s.band_hi[i]);
  };
  for (std::size_t begin = 0; begin < s.x.size();) {
    if (!finite(begin)) {
      ++begin;
      continue;
    }
    std::size_t end = begin;
    while (end < s.x.size() && finite(end)) ++end;
    std::vector<cv::Point2d> poly;
    for (std::size_t i = begin; i < end; ++i) poly.push_back(axes.to_pixel(s.x[i], s.band_hi[i]));
    for (std::size_t i = end; i-- > begin;) poly.push_back(axes.to_pixel(s.x[i], s.band_lo[i]));
    c.fill_polygon(poly, color, kBandOpacity);
    begin = end;
  }
}

}  // namespace

std::vector<double> moving_average(const std::vector<double>& y, int window) {
  if (window < 1) throw std::runtime_error("moving_average: window must be >= 1, got " + std::to_string(window));
  std::vector<double> out(y.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    sum += y[i];
    if (i >= static_cast<std::size_t>(window)) sum -= y[i - window];
    const std::size_t count = std::min<std::size_t>(i + 1, window);
    out[i] = sum / static_cast<double>(count);
  }
  return out;
}

LineSeries series_over_seeds(const std::string& key, const std::vector<double>& x,
                             const std::vector<std::vector<double>>& runs, int smoothing_window) {
  if (runs.empty()) throw std::runtime_error("series_over_seeds: no runs for series '" + key + "'");
  for (const auto& r : runs) {
    if (r.size() != x.size()) {
      throw std::runtime_error("series_over_seeds: every run must have " + std::to_string(x.size()) +
                               " values (one per x), got " + std::to_string(r.size()));
    }
  }
  std::vector<std::vector<double>> smooth;
  for (const auto& r : runs) smooth.push_back(moving_average(r, smoothing_window));
  LineSeries s;
  s.key = key;
  s.x = x;
  const double n = static_cast<double>(runs.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double m = 0.0;
    for (const auto& r : smooth) m += r[i];
    m /= n;
    double ss = 0.0;
    for (const auto& r : smooth) ss += (r[i] - m) * (r[i] - m);
    const double sd = runs.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
    s.y.push_back(m);
    s.band_lo.push_back(m - sd);
    s.band_hi.push_back(m + sd);
  }
  if (runs.size() == 1) {  // one run has no spread: no band
    s.band_lo.clear();
    s.band_hi.clear();
  }
  return s;
}

void validate(const LineChart& chart) {
  for (const auto& s : chart.series) {
    if (s.x.size() != s.y.size()) {
      throw std::runtime_error("line chart: series '" + s.key + "' has " + std::to_string(s.x.size()) +
                               " x values but " + std::to_string(s.y.size()) + " y values");
    }
    const bool band = !s.band_lo.empty() || !s.band_hi.empty();
    if (band && (s.band_lo.size() != s.x.size() || s.band_hi.size() != s.x.size())) {
      throw std::runtime_error("line chart: series '" + s.key + "' band needs one low and one high per point");
    }
  }
}

Axes draw_line_chart(Canvas& c, cv::Rect region, const LineChart& chart) {
  validate(chart);
  Extent xe, ye;
  for (const auto& s : chart.series) add_extents(s, xe, ye);
  const Axes axes = layout_axes(c, region, chart.axes, xe, ye);
  draw_grid(c, axes, chart.axes);

  Canvas plot = c.clipped(axes.clip_rect());
  std::vector<cv::Point2d> occupied;
  for (const auto& s : chart.series) {
    if (s.band_lo.empty()) continue;
    draw_band(plot, axes, s, series_style(s.key).color);
    // The legend should not hide a band either.
    for (const auto* edge : {&s.band_lo, &s.band_hi}) {
      for (const auto& run : pixel_runs(axes, s.x, *edge)) add_samples(occupied, run, c.pxd(4));
    }
  }
  for (const auto& s : chart.series) {
    const cv::Scalar color = series_style(s.key).color;
    for (const auto& run : pixel_runs(axes, s.x, s.y)) {
      plot.polyline(run, color, kLineWidth);
      if (s.markers) for (const auto& p : run) plot.disc(p, 3.0, color);
      add_samples(occupied, run, c.pxd(4));
    }
  }
  draw_frame(c, axes, chart.axes);
  if (chart.legend) draw_series_legend(c, chart.series, Glyph::kLine, axes.area, occupied);
  return axes;
}

}  // namespace sdnav::tools::plot
