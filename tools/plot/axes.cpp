#include "tools/plot/axes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tools/plot/palette.h"

namespace sdnav::tools::plot {
namespace {

constexpr double kPad = 8.0;       // region edge to the outermost text
constexpr double kTickLength = 5.0;
constexpr double kTextGap = 4.0;   // tick to its label, label to axis title

Ticks ticks_for(const AxisSpec& axis, Extent e) {
  if (axis.min && axis.max) return ticks_within(*axis.min, *axis.max, axis.target_ticks);
  if (e.empty()) {
    e.add(axis.min.value_or(0.0));
    e.add(axis.max.value_or(1.0));
  }
  if (axis.min) e.add(*axis.min);
  if (axis.max) e.add(*axis.max);
  Ticks t = nice_ticks(e.lo, e.hi, axis.target_ticks);
  // A prescribed limit stays exactly where it was asked for (e.g. rates from 0).
  if (axis.min) t.lo = *axis.min;
  if (axis.max) t.hi = *axis.max;
  std::erase_if(t.values, [&](double v) { return v < t.lo - 1e-9 * t.step || v > t.hi + 1e-9 * t.step; });
  return t;
}

Ticks categorical_ticks(std::size_t n) {
  Ticks t;
  t.lo = -0.5;
  t.hi = static_cast<double>(n) - 0.5;
  t.step = 1.0;
  for (std::size_t i = 0; i < n; ++i) t.values.push_back(static_cast<double>(i));
  t.decimals = 0;
  return t;
}

std::vector<std::string> x_labels(const Axes& axes) {
  if (!axes.x_categories.empty()) return axes.x_categories;
  std::vector<std::string> labels;
  for (double v : axes.x_ticks.values) labels.push_back(format_tick(v, axes.x_ticks.decimals));
  return labels;
}

int widest(const Canvas& c, const std::vector<std::string>& labels, TextRole role) {
  int w = 0;
  for (const auto& l : labels) w = std::max(w, c.text_size(l, role).width);
  return w;
}

std::vector<std::string> y_labels(const Axes& axes) {
  std::vector<std::string> labels;
  for (double v : axes.y_ticks.values) labels.push_back(format_tick(v, axes.y_ticks.decimals));
  return labels;
}

// Shrinks the plot area so one data unit has the same length on both axes, centred.
cv::Rect2d equalize_aspect(cv::Rect2d area, const Ticks& x, const Ticks& y) {
  const double sx = area.width / (x.hi - x.lo);
  const double sy = area.height / (y.hi - y.lo);
  const double s = std::min(sx, sy);
  const double w = s * (x.hi - x.lo);
  const double h = s * (y.hi - y.lo);
  return {area.x + (area.width - w) / 2, area.y + (area.height - h) / 2, w, h};
}

}  // namespace

void Extent::add(double v) {
  if (!std::isfinite(v)) return;
  if (!any) {
    lo = hi = v;
    any = true;
    return;
  }
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

cv::Rect Axes::clip_rect() const {
  // One pixel of slack so a line on the limit (a rate of exactly 0 or 1) stays visible.
  return {static_cast<int>(std::floor(area.x)) - 1, static_cast<int>(std::floor(area.y)) - 1,
          static_cast<int>(std::ceil(area.width)) + 3, static_cast<int>(std::ceil(area.height)) + 3};
}

void Axes::set_area(cv::Rect2d plot_area) {
  area = plot_area;
  x_lo_ = x_ticks.lo;
  y_lo_ = y_ticks.lo;
  sx_ = area.width / (x_ticks.hi - x_ticks.lo);
  sy_ = area.height / (y_ticks.hi - y_ticks.lo);
}

namespace {

// The plot area left inside `region` once the margins for these ticks' labels are taken.
cv::Rect2d plot_area(const Canvas& c, cv::Rect region, const AxesSpec& spec, const Axes& axes) {
  const double pad = c.pxd(kPad);
  const double gap = c.pxd(kTextGap);
  const double tick = c.pxd(kTickLength);
  const int tick_h = c.text_size("0123456789", TextRole::kTick).height;
  const std::vector<std::string> xl = x_labels(axes);

  double left = pad + tick + gap + widest(c, y_labels(axes), TextRole::kTick);
  if (!spec.y.label.empty()) left += gap + c.text_size(spec.y.label, TextRole::kLabel).height;
  double bottom = pad + tick + gap + tick_h;
  if (!spec.x.label.empty()) bottom += gap + c.text_size(spec.x.label, TextRole::kLabel).height;
  double top = pad + tick_h / 2.0;  // the top y tick label is centred on the spine's end
  if (!spec.title.empty()) top = pad + c.text_size(spec.title, TextRole::kTitle).height + 2 * gap;
  // The last x tick label is centred on the right spine: leave half of it.
  const double right = pad + (xl.empty() ? 0.0 : c.text_size(xl.back(), TextRole::kTick).width / 2.0);
  return {region.x + left, region.y + top, region.width - left - right, region.height - top - bottom};
}

// Whether neighbouring tick labels would touch: x labels need their width plus a gap, y labels
// one and a half text heights.
bool x_crowded(const Canvas& c, const Axes& axes, cv::Rect2d area) {
  const double room = area.width / std::max<std::size_t>(1, axes.x_ticks.values.size());
  return axes.x_categories.empty() && room < widest(c, x_labels(axes), TextRole::kTick) + c.pxd(3 * kTextGap);
}

bool y_crowded(const Canvas& c, const Axes& axes, cv::Rect2d area) {
  const double room = area.height / std::max<std::size_t>(1, axes.y_ticks.values.size());
  return room < 1.5 * c.text_size("0", TextRole::kTick).height;
}

}  // namespace

Axes layout_axes(const Canvas& c, cv::Rect region, const AxesSpec& spec, Extent x, Extent y) {
  Axes axes;
  axes.x_categories = spec.x_categories;
  AxisSpec xs = spec.x;
  AxisSpec ys = spec.y;
  cv::Rect2d area;
  // Fewer ticks until their labels fit (a small panel, wide labels such as "-1200").
  for (;;) {
    axes.x_ticks = spec.x_categories.empty() ? ticks_for(xs, x) : categorical_ticks(spec.x_categories.size());
    axes.y_ticks = ticks_for(ys, y);
    area = plot_area(c, region, spec, axes);
    if (area.width < 10 || area.height < 10) {
      throw std::runtime_error("layout_axes: the chart is too small for its labels (" +
                               std::to_string(region.width) + "x" + std::to_string(region.height) + " px)");
    }
    const bool fewer_x = x_crowded(c, axes, area) && xs.target_ticks > 1;
    const bool fewer_y = y_crowded(c, axes, area) && ys.target_ticks > 1;
    if (!fewer_x && !fewer_y) break;
    if (fewer_x) --xs.target_ticks;
    if (fewer_y) --ys.target_ticks;
  }
  if (spec.equal_aspect) area = equalize_aspect(area, axes.x_ticks, axes.y_ticks);
  axes.set_area(area);
  return axes;
}

void draw_grid(Canvas& c, const Axes& axes, const AxesSpec& spec) {
  c.fill_rect(axes.area, kBackground);
  if (!spec.grid) return;
  const cv::Rect2d& a = axes.area;
  if (axes.x_categories.empty()) {
    for (double v : axes.x_ticks.values) c.line({axes.px_x(v), a.y}, {axes.px_x(v), a.y + a.height}, kGridColor, 1.0);
  }
  for (double v : axes.y_ticks.values) c.line({a.x, axes.px_y(v)}, {a.x + a.width, axes.px_y(v)}, kGridColor, 1.0);
}

void draw_frame(Canvas& c, const Axes& axes, const AxesSpec& spec) {
  const cv::Rect2d& a = axes.area;
  const double gap = c.pxd(kTextGap);
  const double tick = c.pxd(kTickLength);
  c.stroke_rect(a, kInk, 1.0);

  const std::vector<std::string> xl = x_labels(axes);
  for (std::size_t i = 0; i < axes.x_ticks.values.size(); ++i) {
    const double px = axes.px_x(axes.x_ticks.values[i]);
    c.line({px, a.y + a.height}, {px, a.y + a.height + tick}, kInk, 1.0);
    c.text(xl[i], {px, a.y + a.height + tick + gap}, TextRole::kTick, HAlign::kCenter, VAlign::kTop, kInk);
  }
  const std::vector<std::string> yl = y_labels(axes);
  int widest_y = 0;
  for (std::size_t i = 0; i < axes.y_ticks.values.size(); ++i) {
    const double py = axes.px_y(axes.y_ticks.values[i]);
    c.line({a.x - tick, py}, {a.x, py}, kInk, 1.0);
    c.text(yl[i], {a.x - tick - gap, py}, TextRole::kTick, HAlign::kRight, VAlign::kMiddle, kInk);
    widest_y = std::max(widest_y, c.text_size(yl[i], TextRole::kTick).width);
  }

  const int tick_h = c.text_size("0123456789", TextRole::kTick).height;
  if (!spec.x.label.empty()) {
    c.text(spec.x.label, {a.x + a.width / 2, a.y + a.height + tick + 2 * gap + tick_h}, TextRole::kLabel,
           HAlign::kCenter, VAlign::kTop, kInk);
  }
  if (!spec.y.label.empty()) {
    const double h = c.text_size(spec.y.label, TextRole::kLabel).height;
    c.text_vertical(spec.y.label, {a.x - tick - 2 * gap - widest_y - h / 2, a.y + a.height / 2},
                    TextRole::kLabel, kInk);
  }
  if (!spec.title.empty()) {
    c.text(spec.title, {a.x + a.width / 2, a.y - 2 * gap}, TextRole::kTitle, HAlign::kCenter,
           VAlign::kBottom, kInk);
  }
}

}  // namespace sdnav::tools::plot
