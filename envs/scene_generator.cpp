#include "envs/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sdnav::envs {
namespace {

Obstacle draw_obstacle_shape(const EnvConfig& config, base::Rng& rng) {
  Obstacle o;
  const bool box = rng.uniform() < config.box_fraction;
  o.shape = box ? Shape::box : Shape::cylinder;
  o.size = box ? config.box_half_size : config.cylinder_radius;
  o.height = config.height_base + config.height_step * static_cast<double>(1 + rng.uniform_int(config.height_levels));
  o.yaw = box && config.box_random_yaw ? rng.uniform(0.0, std::numbers::pi / 2) : 0.0;
  return o;
}

bool respects_keep_outs(const Obstacle& o, const std::vector<KeepOut>& keep_outs) {
  for (const KeepOut& k : keep_outs)
    if (o.horizontal_clearance(k.x, k.y) < k.clearance) return false;
  return true;
}

// Cell centre plus a jitter of at most (grid_period - min_spacing) / 2 per axis: centres in
// neighbouring cells then differ by at least min_spacing along some axis, so no rejection is needed.
void place_in_cell(const EnvConfig& config, const ObstacleGrid& g, int cx, int cy, base::Rng& rng, Obstacle& o) {
  o.x = (cx + 0.5) * g.cell_x;
  o.y = (cy + 0.5) * g.cell_y;
  if (config.position_jitter == 0.0) return;
  o.x += rng.uniform(-config.position_jitter, config.position_jitter);
  o.y += rng.uniform(-config.position_jitter, config.position_jitter);
}

bool valid_point(const EnvConfig& config, const std::vector<Obstacle>& obstacles, const SpatialGrid& grid,
                 double x, double y) {
  return nearest_clearance(obstacles, grid, x, y, config.task_clearance) >= config.task_clearance;
}

Vec3 draw_point(const EnvConfig& config, double side, base::Rng& rng) {
  const double m = config.task_clearance;
  const double x = rng.uniform(m, side - m), y = rng.uniform(m, side - m);
  return {x, y, rng.uniform(config.start_goal_altitude_min, config.start_goal_altitude_max)};
}

}  // namespace

ObstacleGrid obstacle_grid(const EnvConfig& config) {
  const double side = config.world_side();
  ObstacleGrid g;
  g.cells_x = g.cells_y = std::max(1, static_cast<int>(std::floor(side / config.grid_period + 1e-9)));
  g.cell_x = side / g.cells_x;
  g.cell_y = side / g.cells_y;
  return g;
}

std::vector<Obstacle> generate_obstacles(const EnvConfig& config, base::Rng& rng, const std::vector<KeepOut>& keep_outs) {
  const ObstacleGrid g = obstacle_grid(config);
  const int cells = g.cell_count();
  const int wanted = static_cast<int>(std::lround(config.density * cells));
  std::vector<int> order(cells);
  for (int c = 0; c < cells; ++c) order[c] = c;
  std::vector<Obstacle> placed;
  placed.reserve(wanted);
  // A partial Fisher-Yates shuffle: the next cell is drawn uniformly from those not yet drawn.
  for (int i = 0; i < cells && static_cast<int>(placed.size()) < wanted; ++i) {
    const int j = i + static_cast<int>(rng.uniform_int(cells - i));
    std::swap(order[i], order[j]);
    const int cell = order[i];
    Obstacle o = draw_obstacle_shape(config, rng);
    place_in_cell(config, g, cell % g.cells_x, cell / g.cells_x, rng, o);
    if (!respects_keep_outs(o, keep_outs)) continue;
    placed.push_back(o);
  }
  return placed;
}

double nearest_clearance(const std::vector<Obstacle>& obstacles, const SpatialGrid& grid, double x, double y,
                         double search_radius) {
  thread_local std::vector<int> nearby;
  grid.query(x, y, search_radius, nearby);
  double best = std::numeric_limits<double>::infinity();
  for (int i : nearby) best = std::min(best, obstacles[i].horizontal_clearance(x, y));
  return best;
}

Task sample_task(const EnvConfig& config, const std::vector<Obstacle>& obstacles, const SpatialGrid& grid, base::Rng& rng) {
  const double side = config.world_side();
  constexpr int kMaxDraws = 100000;
  Task task;
  int draws = 0;
  do {
    if (++draws > kMaxDraws)
      throw std::runtime_error("no obstacle-free start found in 100000 draws (density " +
                               std::to_string(config.density) + ", task_clearance " +
                               std::to_string(config.task_clearance) + ")");
    task.start = draw_point(config, side, rng);
  } while (!valid_point(config, obstacles, grid, task.start.x, task.start.y));
  draws = 0;
  do {
    if (++draws > kMaxDraws)
      throw std::runtime_error("no goal found in 100000 draws at least min_start_goal_distance " +
                               std::to_string(config.min_start_goal_distance) + " m from the start");
    task.goal = draw_point(config, side, rng);
  } while (horizontal_distance(task.start, task.goal) < config.min_start_goal_distance ||
           !valid_point(config, obstacles, grid, task.goal.x, task.goal.y));
  task.start_heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
  return task;
}

Scene empty_scene(const EnvConfig& config) {
  Scene s;
  s.size_x = s.size_y = config.world_side();
  s.ceiling = config.ceiling;
  s.max_range = config.range_finder_max_range;
  s.angles_rad = config.range_finder_angles;
  return s;
}

Scene generate_scene(const EnvConfig& config, base::Rng& rng) {
  Scene s = empty_scene(config);
  s.obstacle_sets.push_back({0, generate_obstacles(config, rng)});
  SpatialGrid grid;
  grid.build(s.obstacle_sets[0].obstacles, s.size_x, s.size_y, config.grid_period);
  const Task task = sample_task(config, s.obstacle_sets[0].obstacles, grid, rng);
  s.start = task.start;
  s.goal = task.goal;
  s.start_heading = task.start_heading;
  return s;
}

}  // namespace sdnav::envs
