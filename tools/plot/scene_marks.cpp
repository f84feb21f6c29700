#include "tools/plot/scene_marks.h"

#include "tools/plot/palette.h"

namespace sdnav::tools::plot {
namespace {

constexpr double kEndpointRadius = 5.0;

std::string label_of(const PathView& p) {
  return p.label.empty() ? series_style(p.series).display_name : p.label;
}

}  // namespace

std::optional<Point3> start_of(const SceneView& scene, const std::vector<PathView>& paths) {
  if (scene.start) return scene.start;
  for (const auto& p : paths) {
    if (!p.points.empty()) return p.points.front();
  }
  return std::nullopt;
}

void draw_start(Canvas& c, cv::Point2d p) { c.disc(p, kEndpointRadius, kStartColor, kInk); }
void draw_goal(Canvas& c, cv::Point2d p) { c.disc(p, kEndpointRadius, kGoalColor, kInk); }

void draw_outcome(Canvas& c, cv::Point2d end, const PathView& path) {
  const cv::Scalar color = series_style(path.series).color;
  if (path.outcome == "collision") {
    c.cross(end, 5.0, kInk, 2.5);
    c.cross(end, 4.0, color, 1.5);
  } else if (path.outcome == "stray") {
    const double h = c.pxd(4.0);
    c.fill_rect({end.x - h, end.y - h, 2 * h, 2 * h}, color);
    c.stroke_rect({end.x - h, end.y - h, 2 * h, 2 * h}, kInk, 1.0);
  } else if (path.outcome.empty()) {
    c.disc(end, 4.0, color, kInk);
  }
}

std::vector<LegendEntry> scene_legend(const SceneView& scene, const std::vector<PathView>& paths) {
  std::vector<std::string> keys;
  for (const auto& p : paths) keys.push_back(p.series);
  std::vector<LegendEntry> entries;
  for (const auto& key : canonical_order(keys)) {
    for (const auto& p : paths) {
      if (p.series == key) add_unique(entries, {label_of(p), series_style(key).color, Glyph::kLine});
    }
  }
  if (start_of(scene, paths)) entries.push_back({"Start", kStartColor, Glyph::kDot});
  if (scene.goal) entries.push_back({"Goal", kGoalColor, Glyph::kDot});
  bool collision = false, stray = false;
  for (const auto& p : paths) {
    collision = collision || p.outcome == "collision";
    stray = stray || p.outcome == "stray";
  }
  if (collision) entries.push_back({"Collision", kInk, Glyph::kCross});
  if (stray) entries.push_back({"Stray", kInk, Glyph::kPatch});
  return entries;
}

}  // namespace sdnav::tools::plot
