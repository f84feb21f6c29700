// The walls layout (EnvConfig::layout = walls; beyond the paper: docs/paper-notes.md, "Worlds of
// walls"): the concave obstacles in front of which a potential field has its local minima, built of
// walls taller than the ceiling. Each structure is built in its own frame, +x pointing from the
// side of the task's start to the side of its goal, and comes with its task sites, the areas its
// start and goal are drawn in, so that the direct line between them meets its walls:
//   dead end   a U of inner width and depth s, open toward the start; the goal lies behind its back.
//   canyon     a dead end walls.canyon_width wide and s deep: a street closed at the goal's end.
//   courtyard  a square of inner side s with one gate, in the wall opposite the task's other end:
//              the start inside and the goal outside, or the goal inside and the start outside.
//   long wall  across the whole world, with one gap centred at most walls.gap_reach from one end;
//              start and goal on either side of it, in the half of the world away from the gap.
// The long walls of a scene are parallel. Structures (at a random position and yaw) keep
// walls.street_width from each other, from the long walls and from the boundary, so that every
// street between them is open; a structure that finds no such place is left out.
#pragma once

#include <cmath>
#include <vector>

#include "core/base/rng.h"
#include "envs/env_config.h"
#include "envs/geometry.h"

namespace sdnav::envs {

// A rectangle on the ground: centre, half sides along its own x (the yaw's direction) and y, yaw.
struct Rect {
  double x = 0, y = 0, half_x = 0, half_y = 0, yaw = 0;
};

// Where one kind of task of a structure lies: its start in one area, its goal in the other.
struct TaskSite {
  Rect start, goal;
};

struct WallStructures {
  std::vector<Obstacle> walls;
  std::vector<TaskSite> sites;  // one or two per structure (a courtyard and a long wall have both directions)
};

// The most structures a scene may ask for: placing each one tests it against those placed before.
inline constexpr double kMaxStructures = 1000;
// The structures (dead ends, courtyards, canyons) a scene asks for: walls.structures_per_km2 times
// the world's area. Inline, so that EnvConfig::validate needs no more of envs/ than its header.
inline double structure_count(const EnvConfig& config) {
  return std::round(config.walls.structures_per_km2 * config.world_side() * config.world_side() / 1e6);
}
// The most walls a scene of the layout holds: five per structure (a courtyard's gate splits one of
// its four), two per long wall (its gap splits it).
inline double wall_count_bound(const EnvConfig& config) {
  return 5 * structure_count(config) + 2.0 * config.walls.long_walls;
}

// The rules of the walls layout's settings (env.walls.*), for EnvConfig::validate (envs/layouts.h).
void validate_wall_settings(const EnvConfig& config);

// The long walls, then the structures, drawn from `rng`.
WallStructures generate_wall_structures(const EnvConfig& config, base::Rng& rng);

// A wall whose footprint is `r`, standing walls.height high.
Obstacle wall_on(const Rect& r, double height);
// A point drawn uniformly in `r` (x, y).
void draw_point_in(const Rect& r, base::Rng& rng, double& x, double& y);
// Whether the rectangles overlap (touching counts), by the separating axis test.
bool rects_overlap(const Rect& a, const Rect& b);

}  // namespace sdnav::envs
