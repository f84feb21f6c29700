// What the top view and the 3-D view share: start and goal markers, the marker at a path's end
// by its outcome, and the legend entries that explain them.
#pragma once

#include <optional>
#include <vector>

#include "tools/plot/canvas.h"
#include "tools/plot/legend.h"
#include "tools/plot/scene.h"

namespace sdnav::tools::plot {

// The scene's start, or else the first point of the first non-empty path.
std::optional<Point3> start_of(const SceneView& scene, const std::vector<PathView>& paths);

void draw_start(Canvas& canvas, cv::Point2d p);
void draw_goal(Canvas& canvas, cv::Point2d p);
// Marks the last point of a path: X for a collision, a square for a stray, a dot for a flight
// in progress, nothing for a success (the goal marker is there).
void draw_outcome(Canvas& canvas, cv::Point2d end, const PathView& path);

// Series (in canonical order), then start, goal and the outcome markers present.
std::vector<LegendEntry> scene_legend(const SceneView& scene, const std::vector<PathView>& paths);

}  // namespace sdnav::tools::plot
