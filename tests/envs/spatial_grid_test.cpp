// The grid index must return every obstacle that can come within the query radius (a superset is
// allowed, a miss is not) and each one once, at any world size, long walls included.
#include "envs/spatial_grid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/base/rng.h"

namespace sdnav::envs {
namespace {

TEST(SpatialGrid, QueryFindsEveryObstacleWithinReachOfBruteForce) {
  base::Rng rng(17);
  for (double side : {1800.0, 5091.0}) {
    std::vector<Obstacle> obstacles;
    for (int i = 0; i < 400; ++i)
      obstacles.push_back({rng.uniform() < 0.5 ? Shape::box : Shape::cylinder, rng.uniform(0, side), rng.uniform(0, side),
                           rng.uniform(5, 60), 100, 0});
    // Walls up to a world long, at any yaw: wider than a cell, they are kept apart from the cells.
    for (int i = 0; i < 40; ++i)
      obstacles.push_back({Shape::wall, rng.uniform(0, side), rng.uniform(0, side), rng.uniform(5, side / 2), 200,
                           rng.uniform(-3.2, 3.2), rng.uniform(1, 20)});
    SpatialGrid grid;
    grid.build(obstacles, side, side, 180);
    std::vector<int> found;
    for (int q = 0; q < 2000; ++q) {
      const double x = rng.uniform(-50, side + 50), y = rng.uniform(-50, side + 50), r = rng.uniform(0, 300);
      grid.query(x, y, r, found);
      std::sort(found.begin(), found.end());
      EXPECT_EQ(std::adjacent_find(found.begin(), found.end()), found.end()) << "duplicates";
      for (int i = 0; i < int(obstacles.size()); ++i) {
        if (obstacles[i].horizontal_clearance(x, y) <= r) {
          ASSERT_TRUE(std::binary_search(found.begin(), found.end(), i)) << "missed obstacle " << i;
        }
      }
    }
  }
}

TEST(SpatialGrid, EmptyGridAnswersNothing) {
  SpatialGrid grid;
  grid.build({}, 1800, 1800, 180);
  std::vector<int> found{1, 2};
  grid.query(900, 900, 500, found);
  EXPECT_TRUE(found.empty());
}

}  // namespace
}  // namespace sdnav::envs
