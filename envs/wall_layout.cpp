#include "envs/wall_layout.h"

#include <algorithm>
#include <array>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>

#include "core/base/number_text.h"
#include "core/base/settings.h"
#include "envs/free_space.h"
#include "envs/spatial_grid.h"

namespace sdnav::envs {
namespace {

constexpr double kPi = std::numbers::pi;
// Positions tried for one structure or long wall before it is left out (the world is full).
constexpr int kPlacementTries = 200;

// A structure in its own frame (+x from the start's side toward the goal's).
struct Built {
  std::vector<Rect> walls;
  std::vector<TaskSite> sites;
  Rect outline;  // the rectangle its walls fill
};

// Walls of thickness t along the frame's axes, from one end's outer face to the other's.
Rect wall_along_x(double y, double x0, double x1, double t) { return {(x0 + x1) / 2, y, (x1 - x0) / 2, t / 2, 0}; }
Rect wall_along_y(double x, double y0, double y1, double t) { return {x, (y0 + y1) / 2, (y1 - y0) / 2, t / 2, kPi / 2}; }
// The area x in [x0, x1], |y| <= half_y.
Rect area_along_x(double x0, double x1, double half_y) { return {(x0 + x1) / 2, 0, (x1 - x0) / 2, half_y, 0}; }

// A U whose inner room is [-depth/2, depth/2] x [-width/2, width/2], open toward -x. Start and goal
// lie across the middle half of its mouth and of its back, so the line runs into the U and meets
// its back wall.
Built dead_end(double width, double depth, const WallSettings& w) {
  const double t = w.thickness, near = w.site_distance_min, far = w.site_distance_max;
  const double back = depth / 2 + t;  // the back wall's outer face
  Built b;
  b.walls = {wall_along_y(depth / 2 + t / 2, -(width / 2 + t), width / 2 + t, t),
             wall_along_x(-(width / 2 + t / 2), -depth / 2, back, t), wall_along_x(width / 2 + t / 2, -depth / 2, back, t)};
  b.outline = {t / 2, 0, depth / 2 + t / 2, width / 2 + t, 0};
  b.sites = {{area_along_x(-depth / 2 - far, -depth / 2 - near, width / 4), area_along_x(back + near, back + far, width / 4)}};
  return b;
}

// A yard [-side/2, side/2]^2 inside four walls, the gate in the one at -x; tasks from the half of
// the yard away from the gate to the outside beyond the +x wall, and back.
Built courtyard(double side, const WallSettings& w) {
  const double t = w.thickness, h = side / 2, outer = h + t, g = w.gate_width / 2;
  Built b;
  b.walls = {wall_along_y(h + t / 2, -outer, outer, t),     wall_along_x(-(h + t / 2), -outer, outer, t),
             wall_along_x(h + t / 2, -outer, outer, t),     wall_along_y(-(h + t / 2), -outer, -g, t),
             wall_along_y(-(h + t / 2), g, outer, t)};
  b.outline = {0, 0, outer, outer, 0};
  const Rect inside{h / 2, 0, h / 2, h, 0};
  const Rect outside = area_along_x(outer + w.site_distance_min, outer + w.site_distance_max, h / 2);
  b.sites = {{inside, outside}, {outside, inside}};
  return b;
}

Rect to_world(const Rect& r, double x, double y, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * r.x - s * r.y, y + s * r.x + c * r.y, r.half_x, r.half_y, r.yaw + yaw};
}

Rect grown(const Rect& r, double margin) { return {r.x, r.y, r.half_x + margin, r.half_y + margin, r.yaw}; }

bool inside_world(const Rect& r, double side) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  for (const double u : {-r.half_x, r.half_x})
    for (const double v : {-r.half_y, r.half_y}) {
      const double x = r.x + c * u - s * v, y = r.y + s * u + c * v;
      if (x < 0 || y < 0 || x > side || y > side) return false;
    }
  return true;
}

// An axis-aligned rectangle spanning [u0, u1] along a long wall and [v0, v1] across it.
Rect span(bool along_y, double u0, double u1, double v0, double v1) {
  const Rect along_x{(u0 + u1) / 2, (v0 + v1) / 2, (u1 - u0) / 2, (v1 - v0) / 2, 0};
  return along_y ? Rect{along_x.y, along_x.x, along_x.half_y, along_x.half_x, 0} : along_x;
}

// Parallel long walls across the world, each at least two site depths from the others so that the
// sites between two of them fit.
void add_long_walls(const EnvConfig& c, base::Rng& rng, WallStructures& out, std::vector<Rect>& occupied) {
  const WallSettings& w = c.walls;
  if (w.long_walls == 0) return;
  const double side = c.world_side(), t = w.thickness, g = w.gate_width / 2;
  const bool along_y = rng.uniform() < 0.5;
  std::vector<double> placed;
  for (int k = 0; k < w.long_walls; ++k)
    for (int tries = 0; tries < kPlacementTries; ++tries) {
      const double p = rng.uniform(w.street_width + t / 2, side - w.street_width - t / 2);
      const bool apart = std::all_of(placed.begin(), placed.end(),
                                     [&](double q) { return std::abs(p - q) >= 2 * w.site_distance_max + t; });
      if (!apart) continue;
      const double reach = rng.uniform(g + t, w.gap_reach);  // the piece by the end is a thickness long, at least
      const bool gap_near_zero = rng.uniform() < 0.5;
      const double gap = gap_near_zero ? reach : side - reach;  // the gap's centre along the wall
      for (const auto& [u0, u1] : {std::pair{0.0, gap - g}, std::pair{gap + g, side}}) {
        if (u1 <= u0) continue;
        const Rect piece = span(along_y, u0, u1, p - t / 2, p + t / 2);
        out.walls.push_back(wall_on(piece, w.height));
        occupied.push_back(piece);
      }
      // In the half of the world away from the gap, a task's line crosses the wall far from it.
      const double m = c.task_clearance;
      const double u0 = gap_near_zero ? side / 2 : m, u1 = gap_near_zero ? side - m : side / 2;
      const Rect below = span(along_y, u0, u1, p - t / 2 - w.site_distance_max, p - t / 2 - w.site_distance_min);
      const Rect above = span(along_y, u0, u1, p + t / 2 + w.site_distance_min, p + t / 2 + w.site_distance_max);
      out.sites.push_back({below, above});
      out.sites.push_back({above, below});
      placed.push_back(p);
      break;
    }
}

Built draw_structure(const WallSettings& w, base::Rng& rng) {
  const double pick = rng.uniform(0.0, w.dead_end_weight + w.courtyard_weight + w.canyon_weight);
  const double size = rng.uniform(w.size_min, w.size_max);
  if (pick < w.dead_end_weight) return dead_end(size, size, w);
  if (pick < w.dead_end_weight + w.courtyard_weight) return courtyard(size, w);
  return dead_end(w.canyon_width, size, w);
}

void add_structures(const EnvConfig& c, base::Rng& rng, WallStructures& out, std::vector<Rect>& occupied) {
  const WallSettings& w = c.walls;
  const double side = c.world_side();
  const int count = static_cast<int>(structure_count(c));
  for (int k = 0; k < count; ++k) {
    const Built b = draw_structure(w, rng);
    for (int tries = 0; tries < kPlacementTries; ++tries) {
      const double yaw = rng.uniform(-kPi, kPi), x = rng.uniform(0.0, side), y = rng.uniform(0.0, side);
      const Rect outline = to_world(b.outline, x, y, yaw);
      const Rect keep = grown(outline, w.street_width);
      if (!inside_world(keep, side)) continue;
      if (std::any_of(occupied.begin(), occupied.end(), [&](const Rect& o) { return rects_overlap(keep, o); })) continue;
      for (const Rect& r : b.walls) out.walls.push_back(wall_on(to_world(r, x, y, yaw), w.height));
      for (const TaskSite& s : b.sites) out.sites.push_back({to_world(s.start, x, y, yaw), to_world(s.goal, x, y, yaw)});
      occupied.push_back(outline);
      break;
    }
  }
}

}  // namespace

Obstacle wall_on(const Rect& r, double height) {
  Obstacle o;
  o.shape = Shape::wall;
  o.x = r.x;
  o.y = r.y;
  o.height = height;
  // Its length along its yaw, as scene.json names it (half_length >= half_width).
  const bool turned = r.half_x < r.half_y;
  o.size = turned ? r.half_y : r.half_x;
  o.half_width = turned ? r.half_x : r.half_y;
  o.yaw = turned ? r.yaw + kPi / 2 : r.yaw;
  return o;
}

void draw_point_in(const Rect& r, base::Rng& rng, double& x, double& y) {
  const double u = rng.uniform(-r.half_x, r.half_x), v = rng.uniform(-r.half_y, r.half_y);
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  x = r.x + c * u - s * v;
  y = r.y + s * u + c * v;
}

bool rects_overlap(const Rect& a, const Rect& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const std::array<double, 2> axis_yaw{a.yaw, b.yaw};
  for (const double yaw : axis_yaw)
    for (const double turn : {0.0, kPi / 2}) {
      const double ux = std::cos(yaw + turn), uy = std::sin(yaw + turn);
      // Each rectangle's half extent along the axis, from its two half sides.
      const auto extent = [&](const Rect& r) {
        return r.half_x * std::abs(std::cos(r.yaw) * ux + std::sin(r.yaw) * uy) +
               r.half_y * std::abs(-std::sin(r.yaw) * ux + std::cos(r.yaw) * uy);
      };
      if (std::abs(dx * ux + dy * uy) > extent(a) + extent(b)) return false;
    }
  return true;
}

WallStructures generate_wall_structures(const EnvConfig& config, base::Rng& rng) {
  WallStructures out;
  std::vector<Rect> occupied;
  add_long_walls(config, rng, out, occupied);
  add_structures(config, rng, out, occupied);
  return out;
}

// The rules of the walls layout: its walls out of reach from above, its passages wide enough for
// the check that a path exists (envs/free_space.h) to find them, start and goal in that check's free cells.
void validate_wall_settings(const EnvConfig& c) {
  const WallSettings& w = c.walls;
  const auto rule = [](bool ok, std::string_view key, std::string_view what, double value) {
    base::require_setting(ok, "env.walls." + std::string(key), what, base::setting_value_text(value));
  };
  rule(w.size_max >= w.size_min, "size_max", ">= walls.size_min", w.size_max);
  rule(w.height > c.ceiling, "height", "> ceiling (a wall the UAV could climb over is no wall)", w.height);
  rule(w.site_distance_max >= w.site_distance_min, "site_distance_max", ">= walls.site_distance_min", w.site_distance_max);
  const double passage = 2 * w.path_cell;
  for (const auto& [key, width] : {std::pair<std::string_view, double>{"gate_width", w.gate_width},
                                   {"canyon_width", w.canyon_width}, {"street_width", w.street_width}})
    rule(width > passage, key, "> 2 * walls.path_cell (a passage the path check can see)", width);
  rule(w.path_cell * std::numbers::sqrt2 <= c.task_clearance, "path_cell",
       "<= task_clearance / sqrt(2) (start and goal lie in the path check's free cells)", w.path_cell);
  rule(grid_cells(c.world_side(), c.world_side(), w.path_cell) <= kMaxPathCells, "path_cell",
       "coarse enough for at most " + base::short_text(kMaxPathCells) + " cells in a " +
           base::short_text(c.world_side()) + " m world",
       w.path_cell);
  rule(w.long_walls == 0 || (w.gap_reach >= w.gate_width / 2 + w.thickness && w.gap_reach <= c.world_side() / 4),
       "gap_reach", "in [walls.gate_width / 2 + walls.thickness, world side / 4] (the gap lies in a quarter by one end)",
       w.gap_reach);
  rule(structure_count(c) <= kMaxStructures, "structures_per_km2",
       "small enough for at most " + base::short_text(kMaxStructures) + " structures in a " +
           base::short_text(c.world_side()) + " m world",
       w.structures_per_km2);
  const double kinds = w.dead_end_weight + w.courtyard_weight + w.canyon_weight;
  rule(w.structures_per_km2 == 0 || kinds > 0, "dead_end_weight",
       "+ walls.courtyard_weight + walls.canyon_weight > 0 when there are structures", kinds);
  rule(w.structures_per_km2 > 0 || w.long_walls > 0, "structures_per_km2", "> 0 or walls.long_walls > 0 (tasks are drawn around them)",
       w.structures_per_km2);
}

}  // namespace sdnav::envs
