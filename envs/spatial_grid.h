// A uniform grid over the world's footprint: each obstacle is filed in the cell that holds its
// centre, so the obstacles near a point are found by visiting the few cells around it, whatever
// the world's size (a step costs the same at x_a = 8 as at x_a = 1). An obstacle wider than a cell
// (a long wall) is kept apart with its bounding box instead: filed by its centre it would widen
// every query to its half length, and filed in every cell it crosses it would be met more than once.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "envs/geometry.h"

namespace sdnav::envs {

// The most cells a grid may have. A grid keeps one offset per cell, and the scene generator one
// draw slot per cell of its own grid (never finer than this one), so this bounds what a tiny
// grid_period or a huge world may make the world allocate: 500,000 cells are 2 MB of offsets and,
// at density 1, as many obstacles as a scene file may hold (kSceneObstacleLimit), against 10,000
// cells in the largest preset-made world (x_a = 100). EnvConfig::validate refuses settings beyond it.
inline constexpr double kMaxGridCells = 500000;

// The cells of a grid of side `cell` over size_x x size_y, as build() makes them; a double, since
// settings may ask for astronomically many (or infinitely many: a zero or NaN cell gives +inf).
// Inline, so that EnvConfig::validate needs no more of envs/ than its header.
inline double grid_cells(double size_x, double size_y, double cell) {
  if (!(cell > 0)) return std::numeric_limits<double>::infinity();
  const double inv_cell = 1.0 / cell;  // as build() computes nx_ and ny_
  return std::max(1.0, std::ceil(size_x * inv_cell)) * std::max(1.0, std::ceil(size_y * inv_cell));
}

class SpatialGrid {
 public:
  // cell: the cell side in metres; obstacles' centres must lie inside [0, size_x] x [0, size_y].
  // Throws when the grid would have more than kMaxGridCells cells (a replayed scene's own world
  // size with the config's grid_period, say).
  void build(const std::vector<Obstacle>& obstacles, double size_x, double size_y, double cell);

  // Appends to `out` the index of every obstacle whose footprint may come within `radius` of the
  // vertical line through (x, y) (a superset; callers test exactly). `out` is cleared first.
  void query(double x, double y, double radius, std::vector<int>& out) const;

  // Calls f(index) for the same obstacles as query(), without collecting them (the hot path).
  // Each obstacle once: those filed in the cells first, then the wide ones.
  template <class F>
  void for_each_near(double x, double y, double radius, F&& f) const {
    if (!items_.empty()) {
      int x0, x1, y0, y1;
      cell_range(x, y, radius, x0, x1, y0, y1);
      for (int cy = y0; cy <= y1; ++cy)
        for (int i = cell_start_[cy * nx_ + x0]; i < cell_start_[cy * nx_ + x1 + 1]; ++i) f(items_[i]);
    }
    for (const Wide& w : wide_)
      if (x + radius >= w.box.x_min && x - radius <= w.box.x_max && y + radius >= w.box.y_min && y - radius <= w.box.y_max)
        f(w.index);
  }

 private:
  void cell_range(double x, double y, double radius, int& x0, int& x1, int& y0, int& y1) const;

  // An obstacle wider than a cell, with the axis-aligned bounding box of its footprint.
  struct Wide {
    int index;
    Bounds box;
  };

  double cell_ = 1, inv_cell_ = 1;
  int nx_ = 0, ny_ = 0;
  double max_footprint_ = 0;     // of the obstacles filed in the cells
  std::vector<int> cell_start_;  // CSR layout: obstacles of cell c are items_[cell_start_[c] ..
  std::vector<int> items_;       //   cell_start_[c + 1])
  std::vector<Wide> wide_;
};

}  // namespace sdnav::envs
