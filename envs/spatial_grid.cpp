#include "envs/spatial_grid.h"

#include <algorithm>
#include <cmath>

namespace sdnav::envs {

void SpatialGrid::build(const std::vector<Obstacle>& obstacles, double size_x, double size_y, double cell) {
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  nx_ = std::max(1, static_cast<int>(std::ceil(size_x * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size_y * inv_cell_)));
  max_footprint_ = 0;
  std::vector<int> cell_of(obstacles.size());
  cell_start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const int cx = std::clamp(static_cast<int>(obstacles[i].x * inv_cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(obstacles[i].y * inv_cell_), 0, ny_ - 1);
    cell_of[i] = cy * nx_ + cx;
    ++cell_start_[cell_of[i] + 1];
    max_footprint_ = std::max(max_footprint_, obstacles[i].footprint_radius());
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  items_.assign(obstacles.size(), 0);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < obstacles.size(); ++i) items_[fill[cell_of[i]]++] = static_cast<int>(i);
}

void SpatialGrid::query(double x, double y, double radius, std::vector<int>& out) const {
  out.clear();
  if (items_.empty()) return;
  // A centre farther than radius + the largest footprint cannot matter.
  const double reach = radius + max_footprint_;
  const int x0 = std::clamp(static_cast<int>(std::floor((x - reach) * inv_cell_)), 0, nx_ - 1);
  const int x1 = std::clamp(static_cast<int>(std::floor((x + reach) * inv_cell_)), 0, nx_ - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor((y - reach) * inv_cell_)), 0, ny_ - 1);
  const int y1 = std::clamp(static_cast<int>(std::floor((y + reach) * inv_cell_)), 0, ny_ - 1);
  for (int cy = y0; cy <= y1; ++cy) {
    const int row = cy * nx_;
    for (int c = row + x0; c <= row + x1; ++c)
      out.insert(out.end(), items_.begin() + cell_start_[c], items_.begin() + cell_start_[c + 1]);
  }
}

}  // namespace sdnav::envs
