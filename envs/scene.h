// One navigation task: the world's extent, the start and goal, and the obstacles, as a schedule of
// obstacle sets (one for a static scene; one per refresh for a dynamic one). This is exactly what
// scene.json holds (envs/scene_io.h).
#pragma once

#include <array>
#include <vector>

#include "envs/geometry.h"
#include "envs/observation.h"

namespace sdnav::envs {

struct ObstacleSet {
  int from_step = 0;                 // in force from this step on
  std::vector<Obstacle> obstacles;
};

struct Scene {
  double size_x = 0, size_y = 0, ceiling = 0;
  double max_range = 0;                                  // range finders, as flown
  std::array<double, kRangeFinderCount> angles_rad{};
  Vec3 start, goal;
  double start_heading = 0;                              // rad
  std::vector<ObstacleSet> obstacle_sets;                // sorted by from_step, the first at 0
};

}  // namespace sdnav::envs
