#include "envs/spatial_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/base/number_text.h"

namespace sdnav::envs {

void SpatialGrid::build(const std::vector<Obstacle>& obstacles, double size_x, double size_y, double cell) {
  const double cells = grid_cells(size_x, size_y, cell);
  if (!(cells <= kMaxGridCells))
    throw std::runtime_error("an obstacle grid of " + base::short_text(cell) + " m cells over " + base::short_text(size_x) +
                             " x " + base::short_text(size_y) + " m would have " + base::short_text(cells) +
                             " cells, more than the " + base::short_text(kMaxGridCells) + " it may have");
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  nx_ = std::max(1, static_cast<int>(std::ceil(size_x * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size_y * inv_cell_)));
  max_footprint_ = 0;
  wide_.clear();
  constexpr int kWide = -1;
  std::vector<int> cell_of(obstacles.size());
  cell_start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    if (o.footprint_radius() > cell_) {
      wide_.push_back({static_cast<int>(i), footprint_bounds(o)});
      cell_of[i] = kWide;
      continue;
    }
    const int cx = std::clamp(static_cast<int>(o.x * inv_cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(o.y * inv_cell_), 0, ny_ - 1);
    cell_of[i] = cy * nx_ + cx;
    ++cell_start_[cell_of[i] + 1];
    max_footprint_ = std::max(max_footprint_, o.footprint_radius());
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  items_.assign(cell_start_.back(), 0);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < obstacles.size(); ++i)
    if (cell_of[i] != kWide) items_[fill[cell_of[i]]++] = static_cast<int>(i);
}

void SpatialGrid::cell_range(double x, double y, double radius, int& x0, int& x1, int& y0, int& y1) const {
  // A centre farther than radius + the largest footprint cannot matter.
  const double reach = radius + max_footprint_;
  x0 = std::clamp(static_cast<int>(std::floor((x - reach) * inv_cell_)), 0, nx_ - 1);
  x1 = std::clamp(static_cast<int>(std::floor((x + reach) * inv_cell_)), 0, nx_ - 1);
  y0 = std::clamp(static_cast<int>(std::floor((y - reach) * inv_cell_)), 0, ny_ - 1);
  y1 = std::clamp(static_cast<int>(std::floor((y + reach) * inv_cell_)), 0, ny_ - 1);
}

void SpatialGrid::query(double x, double y, double radius, std::vector<int>& out) const {
  out.clear();
  for_each_near(x, y, radius, [&](int i) { out.push_back(i); });
}

}  // namespace sdnav::envs
