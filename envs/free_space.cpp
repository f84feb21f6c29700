#include "envs/free_space.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/base/number_text.h"
#include "envs/spatial_grid.h"

namespace sdnav::envs {
namespace {

constexpr int kBlocked = -1;
constexpr int kUnlabelled = -2;

}  // namespace

FreeSpace::FreeSpace(const std::vector<Obstacle>& obstacles, double size_x, double size_y, double cell) : cell_(cell) {
  const double cells = grid_cells(size_x, size_y, cell);
  if (!(cells <= kMaxPathCells))
    throw std::runtime_error("a path check of " + base::short_text(cell) + " m cells over " + base::short_text(size_x) +
                             " x " + base::short_text(size_y) + " m would have " + base::short_text(cells) +
                             " cells, more than the " + base::short_text(kMaxPathCells) + " it may have");
  nx_ = std::max(1, static_cast<int>(std::ceil(size_x / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size_y / cell)));
  region_.assign(static_cast<size_t>(nx_) * ny_, kUnlabelled);
  for (const Obstacle& o : obstacles) block(o);
  label_regions();
}

// A cell is blocked when the footprint comes within half its diagonal of the cell's centre, so a
// free cell's whole square is clear.
void FreeSpace::block(const Obstacle& o) {
  const double reach = cell_ * std::numbers::sqrt2 / 2;
  const Bounds b = footprint_bounds(o);
  const auto cell_of = [&](double v, int n) { return std::clamp(static_cast<int>(std::floor(v / cell_)), 0, n - 1); };
  const int x0 = cell_of(b.x_min - reach, nx_), x1 = cell_of(b.x_max + reach, nx_);
  const int y0 = cell_of(b.y_min - reach, ny_), y1 = cell_of(b.y_max + reach, ny_);
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx)
      if (o.horizontal_clearance((cx + 0.5) * cell_, (cy + 0.5) * cell_) < reach) region_[cy * nx_ + cx] = kBlocked;
}

// A flood fill from every free cell not yet labelled, across the sides of the cells.
void FreeSpace::label_regions() {
  std::vector<int> stack;
  int label = 0;
  for (int start = 0; start < nx_ * ny_; ++start) {
    if (region_[start] != kUnlabelled) continue;
    region_[start] = label;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % nx_, cy = c / nx_;
      const int neighbours[4][2] = {{cx - 1, cy}, {cx + 1, cy}, {cx, cy - 1}, {cx, cy + 1}};
      for (const auto& [x, y] : neighbours) {
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_ || region_[y * nx_ + x] != kUnlabelled) continue;
        region_[y * nx_ + x] = label;
        stack.push_back(y * nx_ + x);
      }
    }
    ++label;
  }
}

int FreeSpace::region(double x, double y) const {
  if (!(x >= 0 && y >= 0)) return kBlocked;
  const int cx = static_cast<int>(x / cell_), cy = static_cast<int>(y / cell_);
  if (cx >= nx_ || cy >= ny_) return kBlocked;
  return region_[cy * nx_ + cx];
}

bool FreeSpace::connected(double ax, double ay, double bx, double by) const {
  const int a = region(ax, ay);
  return a != kBlocked && a == region(bx, by);
}

}  // namespace sdnav::envs
