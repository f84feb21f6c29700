#include "tools/plot/flight_view.h"

#include <algorithm>

namespace sdnav::tools::plot {
namespace {

ObstacleShape shape_of(envs::Shape shape) {
  switch (shape) {
    case envs::Shape::cylinder: return ObstacleShape::kCircle;
    case envs::Shape::box: return ObstacleShape::kBox;
    case envs::Shape::wall: return ObstacleShape::kWall;
  }
  return ObstacleShape::kCircle;
}

}  // namespace

SceneView scene_view(const envs::Scene& scene, size_t obstacle_set) {
  SceneView v;
  v.size_x = scene.size_x;
  v.size_y = scene.size_y;
  v.ceiling = scene.ceiling;
  v.start = Point3{scene.start.x, scene.start.y, scene.start.z};
  v.goal = Point3{scene.goal.x, scene.goal.y, scene.goal.z};
  for (const envs::Obstacle& o : scene.obstacle_sets.at(obstacle_set).obstacles)
    v.obstacles.push_back({shape_of(o.shape), o.x, o.y, o.size, o.height, o.yaw, o.half_width});
  return v;
}

PathView path_view(const std::string& series, const std::vector<envs::TrajectoryRow>& rows, size_t up_to_row) {
  PathView p;
  p.series = series;
  const size_t end = std::min(up_to_row + 1, rows.size());
  for (size_t i = 0; i < end; ++i) p.points.push_back({rows[i].uav.position.x, rows[i].uav.position.y, rows[i].uav.position.z});
  const bool finished = end == rows.size() && !rows.empty() && rows.back().event != envs::Outcome::none;
  p.outcome = finished ? std::string(envs::to_string(rows.back().event)) : "";
  return p;
}

size_t set_in_force(const envs::Scene& scene, int step) {
  size_t set = 0;
  for (size_t i = 0; i < scene.obstacle_sets.size(); ++i)
    if (scene.obstacle_sets[i].from_step <= step) set = i;
  return set;
}

}  // namespace sdnav::tools::plot
