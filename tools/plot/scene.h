// Plain descriptions of a scene and of flown paths for the map figures (Fig. 6, 8, 11). They
// carry no envs/ types, so a figure can be drawn from any source (a scene.json, a fixture).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sdnav::tools::plot {

enum class ObstacleShape { kCircle, kBox, kWall };

struct ObstacleView {
  ObstacleShape shape = ObstacleShape::kCircle;
  double x = 0.0, y = 0.0;        // centre, m
  double radius_or_half = 60.0;   // circle radius, half the side of the square, or half a wall's length, m
  double height = 100.0;          // m above the ground
  double yaw = 0.0;               // rotation of a square or a wall, rad (counter-clockwise)
  double half_width = 0.0;        // half a wall's thickness, m
};

using Point3 = std::array<double, 3>;  // x, y, z in m

struct SceneView {
  double x_min = 0.0, y_min = 0.0;  // the world is [x_min, x_min+size_x] x [y_min, y_min+size_y]
  double size_x = 1800.0, size_y = 1800.0;
  double ceiling = 300.0;           // m: top of the allowed airspace, scales the height shading
  std::vector<ObstacleView> obstacles;
  std::optional<Point3> start, goal;  // unset: the first path's first point is the start
};

struct PathView {
  std::string series;   // palette key: colour and legend name
  std::string label;    // legend text; empty: the palette's display name
  std::vector<Point3> points;
  // "success", "collision" (an X at the end), "stray" (a square at the end), or "" for a
  // flight in progress (a dot marks the UAV's current position).
  std::string outcome;
};

// Corners of a box's or a wall's footprint, counter-clockwise from (-half length, -half width) in
// its own frame, m.
std::array<std::array<double, 2>, 4> box_corners(const ObstacleView& o);

// Throws when the world has no area, an obstacle has no size, or a path point is not finite.
void validate(const SceneView& scene, const std::vector<PathView>& paths);

}  // namespace sdnav::tools::plot
