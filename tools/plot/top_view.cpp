#include "tools/plot/top_view.h"

#include <algorithm>
#include <cmath>

#include "tools/plot/axes.h"
#include "tools/plot/palette.h"
#include "tools/plot/scene_marks.h"
#include "tools/plot/ticks.h"

namespace sdnav::tools::plot {
namespace {

constexpr double kGap = 6.0;
constexpr double kBarWidth = 10.0;
constexpr double kTickLength = 4.0;
constexpr int kHeightTicks = 4;
constexpr double kPathWidth = 2.0;
const std::string kHeightLabel = "Height (m)";

Ticks height_ticks(const SceneView& s) { return ticks_within(0.0, s.ceiling > 0 ? s.ceiling : 1.0, kHeightTicks); }

// Width the height colour bar needs at the right of the map.
double height_bar_width(const Canvas& c, const SceneView& s) {
  const Ticks t = height_ticks(s);
  int widest = 0;
  for (double v : t.values) widest = std::max(widest, c.text_size(format_tick(v, t.decimals), TextRole::kTick).width);
  return c.pxd(kGap * 2 + kBarWidth + kTickLength + kGap) + widest + c.pxd(kGap) +
         c.text_size(kHeightLabel, TextRole::kLabel).height + c.pxd(kGap);
}

void draw_height_bar(Canvas& c, const Axes& axes, const SceneView& s) {
  const Ticks t = height_ticks(s);
  const double x0 = axes.area.x + axes.area.width + c.pxd(2 * kGap);
  const double w = c.pxd(kBarWidth);
  const double top = axes.area.y;
  const double h = axes.area.height;
  const int steps = std::max(2, static_cast<int>(h));
  for (int i = 0; i < steps; ++i) {
    const double z = t.hi * (i + 0.5) / steps;
    const double y = top + h - h * (i + 1.0) / steps;
    c.fill_rect({x0, y, w, h / steps + 1.0}, obstacle_color(z, s.ceiling));
  }
  c.stroke_rect({x0, top, w, h}, kInk, 1.0);
  int widest = 0;
  for (double v : t.values) {
    const double y = top + h - h * (v - t.lo) / (t.hi - t.lo);
    c.line({x0 + w, y}, {x0 + w + c.pxd(kTickLength), y}, kInk, 1.0);
    const std::string label = format_tick(v, t.decimals);
    c.text(label, {x0 + w + c.pxd(kTickLength + kGap / 2), y}, TextRole::kTick, HAlign::kLeft, VAlign::kMiddle, kInk);
    widest = std::max(widest, c.text_size(label, TextRole::kTick).width);
  }
  const double label_h = c.text_size(kHeightLabel, TextRole::kLabel).height;
  c.text_vertical(kHeightLabel, {x0 + w + c.pxd(kTickLength + kGap) + widest + label_h / 2, top + h / 2},
                  TextRole::kLabel, kInk);
}

void draw_obstacle(Canvas& c, const Axes& axes, const ObstacleView& o, double ceiling) {
  const cv::Scalar fill = obstacle_color(o.height, ceiling);
  const cv::Scalar edge = fill * 0.7;
  if (o.shape == ObstacleShape::kCircle) {
    const cv::Point2d centre = axes.to_pixel(o.x, o.y);
    const double r = o.radius_or_half * axes.pixels_per_x();
    c.fill_circle_px(centre, r, fill);
    c.circle_px(centre, r, edge, 1.0);
    return;
  }
  std::vector<cv::Point2d> poly;
  for (const auto& p : box_corners(o)) poly.push_back(axes.to_pixel(p[0], p[1]));
  c.fill_polygon(poly, fill);
  c.polyline(poly, edge, 1.0, true);
}

std::vector<cv::Point2d> to_pixels(const Axes& axes, const PathView& p) {
  std::vector<cv::Point2d> px;
  px.reserve(p.points.size());
  for (const auto& q : p.points) px.push_back(axes.to_pixel(q[0], q[1]));
  return px;
}

}  // namespace

Axes draw_top_view(Canvas& c, cv::Rect region, const TopView& view) {
  const SceneView& s = view.scene;
  validate(s, view.paths);
  std::vector<LegendEntry> legend = view.legend ? scene_legend(s, view.paths) : std::vector<LegendEntry>{};
  cv::Rect map_region = region;
  const cv::Size legend_box = legend_size(c, legend, LegendLayout::kRow);
  if (!legend.empty()) map_region.height -= legend_box.height + c.px(kGap);
  if (view.height_bar) map_region.width -= static_cast<int>(height_bar_width(c, s));

  AxesSpec spec;
  spec.title = view.title;
  spec.x = {"x (m)", s.x_min, s.x_min + s.size_x, 5};
  spec.y = {"y (m)", s.y_min, s.y_min + s.size_y, 5};
  spec.equal_aspect = true;
  spec.grid = false;  // the obstacles are the texture of a map; a grid would add noise
  const Axes axes = layout_axes(c, map_region, spec, {}, {});
  draw_grid(c, axes, spec);

  Canvas map = c.clipped(axes.clip_rect());
  for (const auto& o : s.obstacles) draw_obstacle(map, axes, o, s.ceiling);
  for (const auto& p : view.paths) map.polyline(to_pixels(axes, p), series_style(p.series).color, kPathWidth);
  if (const auto start = start_of(s, view.paths)) draw_start(map, axes.to_pixel((*start)[0], (*start)[1]));
  if (s.goal) draw_goal(map, axes.to_pixel((*s.goal)[0], (*s.goal)[1]));
  for (const auto& p : view.paths) {
    if (!p.points.empty()) draw_outcome(map, axes.to_pixel(p.points.back()[0], p.points.back()[1]), p);
  }
  draw_frame(c, axes, spec);
  c.stroke_rect(axes.area, kInk, 2.0);  // the world boundary
  if (view.height_bar) draw_height_bar(c, axes, s);

  if (legend.empty()) return axes;
  const double cx = axes.area.x + axes.area.width / 2;
  const cv::Point tl(static_cast<int>(std::max<double>(region.x, cx - legend_box.width / 2.0)),
                     region.y + region.height - legend_box.height);
  draw_legend(c, legend, tl, LegendLayout::kRow);
  return axes;
}

}  // namespace sdnav::tools::plot
