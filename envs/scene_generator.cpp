#include "envs/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/base/number_text.h"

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

// The obstacle's footprint (its enclosing circle) stays `street` from every wall's.
bool clear_of_walls(const Obstacle& o, const std::vector<Obstacle>& walls, double street) {
  for (const Obstacle& w : walls)
    if (w.horizontal_clearance(o.x, o.y) < o.footprint_radius() + street) return false;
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

Vec3 draw_point_at(const EnvConfig& config, const Rect& area, base::Rng& rng) {
  Vec3 p;
  draw_point_in(area, rng, p.x, p.y);
  p.z = rng.uniform(config.start_goal_altitude_min, config.start_goal_altitude_max);
  return p;
}

// task_clearance inside the world's boundary, like draw_point's.
bool inside_margin(const EnvConfig& config, const Vec3& p) {
  const double m = config.task_clearance, side = config.world_side();
  return p.x >= m && p.y >= m && p.x <= side - m && p.y <= side - m;
}

// The horizontal segment a -> b crosses a wall.
bool meets_a_wall(const std::vector<Obstacle>& obstacles, const Vec3& a, const Vec3& b) {
  const double length = horizontal_distance(a, b);
  if (length == 0) return false;
  const Vec3 from{a.x, a.y, 0}, dir{(b.x - a.x) / length, (b.y - a.y) / length, 0};
  return std::any_of(obstacles.begin(), obstacles.end(),
                     [&](const Obstacle& o) { return o.shape == Shape::wall && ray_hit(o, from, dir, length); });
}

constexpr int kMaxDraws = 100000;

Task sample_uniform_task(const EnvConfig& config, const std::vector<Obstacle>& obstacles, const SpatialGrid& grid,
                         base::Rng& rng) {
  const double side = config.world_side();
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

// A site drawn uniformly, its start and goal drawn in its areas; redrawn until both are valid
// points, far enough apart, on either side of a wall and joined by a path.
Task sample_task_at_sites(const EnvConfig& config, const Field& field, const SpatialGrid& grid, base::Rng& rng) {
  for (int draws = 0; draws < kMaxDraws; ++draws) {
    const TaskSite& site = field.sites[rng.uniform_int(field.sites.size())];
    Task task;
    task.start = draw_point_at(config, site.start, rng);
    task.goal = draw_point_at(config, site.goal, rng);
    const bool valid = inside_margin(config, task.start) && inside_margin(config, task.goal) &&
                       valid_point(config, field.obstacles, grid, task.start.x, task.start.y) &&
                       valid_point(config, field.obstacles, grid, task.goal.x, task.goal.y) &&
                       horizontal_distance(task.start, task.goal) >= config.min_start_goal_distance &&
                       meets_a_wall(field.obstacles, task.start, task.goal) &&
                       field.free_space->connected(task.start.x, task.start.y, task.goal.x, task.goal.y);
    if (!valid) continue;
    task.start_heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    return task;
  }
  throw std::runtime_error("no task found in 100000 draws at the wall structures' sites (task_clearance " +
                           base::short_text(config.task_clearance) + " m, min_start_goal_distance " +
                           base::short_text(config.min_start_goal_distance) + " m)");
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

std::vector<Obstacle> generate_obstacles(const EnvConfig& config, base::Rng& rng, const std::vector<KeepOut>& keep_outs,
                                         const std::vector<Obstacle>& walls) {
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
    if (!respects_keep_outs(o, keep_outs) || !clear_of_walls(o, walls, config.walls.street_width)) continue;
    placed.push_back(o);
  }
  return placed;
}

std::vector<Obstacle> refreshed_obstacles(const EnvConfig& config, base::Rng& rng, const std::vector<KeepOut>& keep_outs,
                                          const std::vector<Obstacle>& current) {
  std::vector<Obstacle> walls;
  std::copy_if(current.begin(), current.end(), std::back_inserter(walls), [](const Obstacle& o) { return o.shape == Shape::wall; });
  std::vector<Obstacle> drawn = generate_obstacles(config, rng, keep_outs, walls);
  walls.insert(walls.end(), drawn.begin(), drawn.end());
  return walls;
}

Field generate_field(const EnvConfig& config, base::Rng& rng) { return layout_named(config.layout).generate(config, rng); }

double nearest_clearance(const std::vector<Obstacle>& obstacles, const SpatialGrid& grid, double x, double y,
                         double search_radius) {
  thread_local std::vector<int> nearby;
  grid.query(x, y, search_radius, nearby);
  double best = std::numeric_limits<double>::infinity();
  for (int i : nearby) best = std::min(best, obstacles[i].horizontal_clearance(x, y));
  return best;
}

Task sample_task(const EnvConfig& config, const Field& field, const SpatialGrid& grid, base::Rng& rng) {
  if (field.sites.empty()) return sample_uniform_task(config, field.obstacles, grid, rng);
  return sample_task_at_sites(config, field, grid, rng);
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
  const Field field = generate_field(config, rng);
  SpatialGrid grid;
  grid.build(field.obstacles, s.size_x, s.size_y, config.grid_period);
  const Task task = sample_task(config, field, grid, rng);
  s.obstacle_sets.push_back({0, field.obstacles});
  s.start = task.start;
  s.goal = task.goal;
  s.start_heading = task.start_heading;
  return s;
}

}  // namespace sdnav::envs
