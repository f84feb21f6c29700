// A uniform grid over the world's footprint: each obstacle is filed in the cell that holds its
// centre, so the obstacles near a point are found by visiting the few cells around it, whatever
// the world's size (a step costs the same at x_a = 8 as at x_a = 1).
#pragma once

#include <vector>

#include "envs/geometry.h"

namespace sdnav::envs {

class SpatialGrid {
 public:
  // cell: the cell side in metres; obstacles' centres must lie inside [0, size_x] x [0, size_y].
  void build(const std::vector<Obstacle>& obstacles, double size_x, double size_y, double cell);

  // Appends to `out` the index of every obstacle whose footprint may come within `radius` of the
  // vertical line through (x, y) (a superset; callers test exactly). `out` is cleared first.
  void query(double x, double y, double radius, std::vector<int>& out) const;

  double max_footprint_radius() const { return max_footprint_; }

 private:
  double cell_ = 1, inv_cell_ = 1;
  int nx_ = 0, ny_ = 0;
  double max_footprint_ = 0;
  std::vector<int> cell_start_;  // CSR layout: obstacles of cell c are items_[cell_start_[c] ..
  std::vector<int> items_;       //   cell_start_[c + 1])
};

}  // namespace sdnav::envs
