#include "tools/plot/scene.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sdnav::tools::plot {

std::array<std::array<double, 2>, 4> box_corners(const ObstacleView& o) {
  const double c = std::cos(o.yaw);
  const double s = std::sin(o.yaw);
  const double h = o.radius_or_half, w = o.shape == ObstacleShape::kWall ? o.half_width : h;
  std::array<std::array<double, 2>, 4> out{};
  const double local[4][2] = {{-h, -w}, {h, -w}, {h, w}, {-h, w}};
  for (int i = 0; i < 4; ++i) {
    out[i] = {o.x + c * local[i][0] - s * local[i][1], o.y + s * local[i][0] + c * local[i][1]};
  }
  return out;
}

void validate(const SceneView& scene, const std::vector<PathView>& paths) {
  if (!(scene.size_x > 0.0) || !(scene.size_y > 0.0)) {
    throw std::runtime_error("scene view: the world size must be positive, got " + std::to_string(scene.size_x) +
                             " x " + std::to_string(scene.size_y) + " m");
  }
  for (const auto& o : scene.obstacles) {
    const bool thick = o.shape != ObstacleShape::kWall || o.half_width > 0.0;
    if (!(o.radius_or_half > 0.0) || !thick || !std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.height)) {
      throw std::runtime_error("scene view: an obstacle needs a finite centre and a positive size, got radius " +
                               std::to_string(o.radius_or_half) + " m at (" + std::to_string(o.x) + ", " +
                               std::to_string(o.y) + ")");
    }
  }
  for (const auto& p : paths) {
    for (const auto& q : p.points) {
      if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2])) {
        throw std::runtime_error("scene view: path '" + p.series + "' has a non-finite point");
      }
    }
  }
}

}  // namespace sdnav::tools::plot
