#include "nets/memory/local_map_memory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

namespace sdnav::nets {
namespace {

struct Point {
  double x = 0, y = 0;  // m, relative to the goal, the world's axes
};

class LocalMap final : public Memory {
 public:
  LocalMap(LocalMapShape shape, const envs::EnvConfig& world)
      : shape_(shape),
        scales_(world.observation_scales()),
        angles_(world.range_finder_angles),
        grid_(2 * shape.cells * shape.cells, 0.0f) {}

  void reset() override {
    hits_.clear();
    visited_.clear();
    std::fill(grid_.begin(), grid_.end(), 0.0f);
  }

  void append_to(std::vector<float>& row) const override { row.insert(row.end(), grid_.begin(), grid_.end()); }

  void remember(const envs::Observation& observation, const envs::Action&) override {
    const envs::ObservationFields f = envs::decode(observation, scales_);
    const double toward_goal = f.heading + f.goal_bearing;
    const Point uav{-f.goal_distance * std::cos(toward_goal), -f.goal_distance * std::sin(toward_goal)};
    for (size_t i = 0; i < f.ranges.size(); ++i) {
      if (f.ranges[i] >= 0.999 * scales_.max_range) continue;  // nothing within range
      const double a = f.heading + angles_[i];
      keep(hits_, {uav.x + f.ranges[i] * std::cos(a), uav.y + f.ranges[i] * std::sin(a)}, shape_.hits);
    }
    keep(visited_, uav, shape_.steps);
    draw(uav, shape_.frame == MapFrame::uav ? f.heading : toward_goal);
  }

  std::unique_ptr<Memory> clone() const override { return std::make_unique<LocalMap>(*this); }

 private:
  static void keep(std::deque<Point>& points, Point p, int limit) {
    points.push_back(p);
    if (static_cast<int>(points.size()) > limit) points.pop_front();
  }

  // The cell of `p` in the map's frame (ahead of and left of `uav` facing the frame's way), or -1
  // outside the grid.
  int cell_of(Point p, Point uav, double cos_h, double sin_h) const {
    const double dx = p.x - uav.x, dy = p.y - uav.y;
    const double ahead = cos_h * dx + sin_h * dy, left = -sin_h * dx + cos_h * dy;
    const int n = shape_.cells;
    const int r = static_cast<int>(std::floor(ahead / shape_.cell + 0.5 * n));
    const int c = static_cast<int>(std::floor(left / shape_.cell + 0.5 * n));
    return r >= 0 && r < n && c >= 0 && c < n ? r * n + c : -1;
  }

  void draw(Point uav, double facing) {
    std::fill(grid_.begin(), grid_.end(), 0.0f);
    const double cos_h = std::cos(facing), sin_h = std::sin(facing);
    for (const Point& p : hits_)
      if (const int k = cell_of(p, uav, cos_h, sin_h); k >= 0) grid_[k] = 1.0f;
    for (const Point& p : visited_)
      if (const int k = cell_of(p, uav, cos_h, sin_h); k >= 0) grid_[shape_.cells * shape_.cells + k] = 1.0f;
  }

  LocalMapShape shape_;
  envs::ObservationScales scales_;
  std::array<double, envs::kRangeFinderCount> angles_;
  std::deque<Point> hits_, visited_;
  std::vector<float> grid_;
};

MemoryKind map_kind(std::string name, LocalMapShape shape) {
  return {std::move(name), 2 * shape.cells * shape.cells,
          [shape](const envs::EnvConfig& world) { return std::make_unique<LocalMap>(shape, world); }};
}

}  // namespace

MemoryKind local_map_kind() { return map_kind("local_map", kLocalMap); }

MemoryKind wide_local_map_kind() { return map_kind("local_map_wide", kWideLocalMap); }

MemoryKind coarse_local_map_kind() { return map_kind("local_map_coarse", kCoarseLocalMap); }

MemoryKind goal_local_map_kind() { return map_kind("local_map_goal", kGoalLocalMap); }

}  // namespace sdnav::nets
