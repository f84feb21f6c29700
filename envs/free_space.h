// Which points of a world a path around every obstacle connects: the check that each task the walls
// layout draws can be flown (envs/wall_layout.h). The world is cut into square cells; a cell is free
// when no obstacle's footprint reaches into it (whatever the obstacle's height: a path that never
// climbs over anything exists, so a planner that knows the map gets through). Free cells that share
// a side are connected, and the straight move between their centres stays inside the two cells, so
// two points in one connected region are joined by a path that touches nothing. The check is
// conservative: it may miss a passage narrower than two cells, never report one that is not there.
#pragma once

#include <vector>

#include "envs/geometry.h"

namespace sdnav::envs {

// The most cells the raster may have (16 MB of labels; the largest world, x_a = 100, needs 3.24
// million at the default 10 m): EnvConfig::validate refuses a walls world whose walls.path_cell
// would need more.
inline constexpr double kMaxPathCells = 4e6;

class FreeSpace {
 public:
  // The free regions of [0, size_x] x [0, size_y] around `obstacles`, on cells of side `cell` m.
  // Throws when that would take more than kMaxPathCells cells.
  FreeSpace(const std::vector<Obstacle>& obstacles, double size_x, double size_y, double cell);

  // Whether a path around every obstacle leads from (ax, ay) to (bx, by): both lie in free cells
  // of one connected region.
  bool connected(double ax, double ay, double bx, double by) const;
  // The free region of the cell holding (x, y), or -1 for a blocked cell or a point outside the world.
  int region(double x, double y) const;

 private:
  void block(const Obstacle& obstacle);
  void label_regions();

  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<int> region_;  // per cell, row-major: kBlocked, or the label of its free region
};

}  // namespace sdnav::envs
