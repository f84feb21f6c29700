// Random scenes and tasks (§IV-A), and the walls layout's (envs/wall_layout.h) beside them.
//
// Density x_d: the world is cut into a grid of floor(side / grid_period) cells per axis (each cell
// at least grid_period wide); round(x_d * cells) distinct cells, drawn uniformly, hold one obstacle
// each, at the cell centre plus an optional jitter that never brings two centres closer than
// min_spacing. So the measured density is the occupied fraction of that grid.
// Start and goal: uniform in the area, task_clearance from every obstacle's footprint and from the
// boundary, altitudes uniform in the start/goal band, at least min_start_goal_distance apart
// horizontally.
// The walls layout draws its wall structures first and then the grid's obstacles, each keeping
// walls.street_width from every wall (fewer than round(x_d * cells) when the walls rule cells out);
// its start and goal, under the same rules, lie at one structure's task site, and the direct line
// between them meets a wall and a path around every obstacle joins them (envs/free_space.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/base/rng.h"
#include "envs/env_config.h"
#include "envs/free_space.h"
#include "envs/geometry.h"
#include "envs/layouts.h"
#include "envs/scene.h"
#include "envs/scene_io.h"
#include "envs/spatial_grid.h"
#include "envs/wall_layout.h"

namespace sdnav::envs {

struct ObstacleGrid {
  int cells_x = 0, cells_y = 0;
  double cell_x = 0, cell_y = 0;  // m
  int cell_count() const { return cells_x * cells_y; }
};
ObstacleGrid obstacle_grid(const EnvConfig& config);

// The most obstacles one episode may hold in all its sets: a dynamic world keeps every set it
// draws (for scene.json and figures), so refresh_interval 1 in a large world would otherwise grow
// without bound with max_steps. As many as a scene file may hold, so every episode the world makes
// can be saved and replayed. EnvConfig::validate refuses settings beyond it.
inline constexpr double kMaxEpisodeObstacles = static_cast<double>(kSceneObstacleLimit);
// What the settings may ask for in one episode: round(density * cells) per set, plus the layout's
// fixed obstacles (the walls layout's walls, which a refreshed set keeps), times the first set and
// one per refresh within max_steps. config.layout must be registered.
inline double episode_obstacle_bound(const EnvConfig& config) {
  const double per_axis = std::max(1.0, std::floor(config.world_side() / config.grid_period + 1e-9));  // as obstacle_grid()
  const double sets = 1.0 + (config.refresh_interval > 0 ? std::floor(double(config.max_steps) / config.refresh_interval) : 0.0);
  const double fixed = layout_named(config.layout).fixed_obstacle_bound(config);
  return (std::round(config.density * per_axis * per_axis) + fixed) * sets;
}

// A point an obstacle's footprint must stay `clearance` away from (horizontally).
struct KeepOut {
  double x = 0, y = 0, clearance = 0;
};

// round(density * cells) obstacles of the grid, fewer only when keep-outs or `walls` (which they
// keep walls.street_width from) rule cells out.
std::vector<Obstacle> generate_obstacles(const EnvConfig& config, base::Rng& rng, const std::vector<KeepOut>& keep_outs = {},
                                         const std::vector<Obstacle>& walls = {});

// A dynamic scene's next obstacle set: the walls of `current` stay, the grid's obstacles are drawn
// anew around them, clear of the keep-outs.
std::vector<Obstacle> refreshed_obstacles(const EnvConfig& config, base::Rng& rng, const std::vector<KeepOut>& keep_outs,
                                          const std::vector<Obstacle>& current);

// The field of config.layout's kind (envs/layouts.h); throws when the settings leave no room for it
// (a walls layout that finds room for no structure).
Field generate_field(const EnvConfig& config, base::Rng& rng);

struct Task {
  Vec3 start, goal;
  double start_heading = 0;
};
// `grid` indexes field.obstacles. Throws when no valid start/goal is found in 100,000 draws (an
// impossibly dense setting).
Task sample_task(const EnvConfig& config, const Field& field, const SpatialGrid& grid, base::Rng& rng);

// Smallest horizontal clearance from (x, y) to any obstacle's footprint (+infinity if none near).
double nearest_clearance(const std::vector<Obstacle>& obstacles, const SpatialGrid& grid, double x, double y,
                         double search_radius);

// A whole static scene: the field, then the task (the order of draws the env uses).
Scene generate_scene(const EnvConfig& config, base::Rng& rng);
// The world part of a scene (size, ceiling, range finders) from the config.
Scene empty_scene(const EnvConfig& config);

}  // namespace sdnav::envs
