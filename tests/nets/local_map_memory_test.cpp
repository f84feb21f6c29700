// The local_map memory kind: hand-placed readings land in the cells they should, in the UAV's own
// frame, the path flown marks its cells, a reset forgets both, and the map moves with the UAV.
#include "nets/memory/local_map_memory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "envs/env_config.h"

namespace sdnav::nets {
namespace {

constexpr int kCells = kLocalMap.cells * kLocalMap.cells;

// The observation of a UAV `goal_distance` m from the goal, heading `heading`, the goal at
// `bearing` from its heading, with ray 0 (straight ahead) reading `ahead` m and the rest nothing.
envs::Observation seen(const envs::EnvConfig& world, double goal_distance, double heading, double bearing, double ahead) {
  envs::ObservationFields f;
  f.heading = heading;
  f.altitude = 100;
  f.goal_distance = goal_distance;
  f.goal_bearing = bearing;
  f.ranges.fill(world.range_finder_max_range);
  f.ranges[0] = ahead;
  return envs::encode(f, world.observation_scales());
}

// The row of a map of `shape` that holds a point `ahead` metres in front of the UAV (negative:
// behind); the same formula gives a column from the metres to the UAV's left.
int row_at(const LocalMapShape& shape, double ahead) {
  return static_cast<int>(std::floor(ahead / shape.cell + 0.5 * shape.cells));
}

// How many of the `count` cells of `map` from `first` on are marked.
int marked(const std::vector<float>& map, int first, int count) {
  int n = 0;
  for (int k = first; k < first + count; ++k) n += map[k] != 0.0f;
  return n;
}

std::vector<float> map_of(const FlightMemory& memory) {
  const envs::Observation nothing{};
  std::vector<float> row = memory.input_row(nothing);
  return {row.begin() + envs::kObservationSize, row.end()};
}

TEST(LocalMap, ARayHitAheadAndThePathLandInTheirCellsAndAResetForgetsThem) {
  const envs::EnvConfig world;
  ASSERT_EQ(world.range_finder_angles[0], 0.0) << "the test assumes ray 0 looks straight ahead";
  FlightMemory memory("local_map", world);
  EXPECT_EQ(memory.input_width(), envs::kObservationSize + 2 * kCells);
  EXPECT_EQ(map_of(memory), std::vector<float>(2 * kCells, 0.0f));  // a mission's first step
  // 500 m from the goal, heading +y, the goal ahead; a wall 70 m ahead.
  memory.remember(seen(world, 500, M_PI / 2, 0, 70), {});
  std::vector<float> map = map_of(memory);
  const int centre = kLocalMap.cells / 2;
  const int ahead_row = row_at(kLocalMap, 70);
  EXPECT_EQ(map[ahead_row * kLocalMap.cells + centre], 1.0f);
  EXPECT_EQ(map[kCells + centre * kLocalMap.cells + centre], 1.0f);  // where the UAV is: visited
  EXPECT_EQ(marked(map, 0, kCells), 1);
  // 120 m on toward the goal, the same wall now 10 m behind the UAV: it moved two cells back.
  memory.remember(seen(world, 380, M_PI / 2, 0, world.range_finder_max_range), {});
  map = map_of(memory);
  const int behind_row = row_at(kLocalMap, -50);
  EXPECT_EQ(map[behind_row * kLocalMap.cells + centre], 1.0f);
  EXPECT_EQ(map[ahead_row * kLocalMap.cells + centre], 0.0f);
  memory.reset();
  EXPECT_EQ(map_of(memory), std::vector<float>(2 * kCells, 0.0f));
}

// The map turns with the UAV: the same wall, the UAV turned to face the other way, is behind it.
TEST(LocalMap, TheMapIsInTheUavsFrame) {
  const envs::EnvConfig world;
  FlightMemory memory("local_map", world);
  memory.remember(seen(world, 500, 0.0, 0.0, 70), {});  // heading +x, goal ahead, wall ahead
  // Turned round on the spot: heading -x, the goal behind (bearing pi).
  memory.remember(seen(world, 500, M_PI, M_PI, world.range_finder_max_range), {});
  const std::vector<float> map = map_of(memory);
  const int centre = kLocalMap.cells / 2;
  const int behind_row = row_at(kLocalMap, -70);
  EXPECT_EQ(map[behind_row * kLocalMap.cells + centre], 1.0f);
}

// The goal's frame does not turn with the UAV: the same wall, the UAV turned to face away from the
// goal, still lies toward the goal, in the row where local_map had it before the turn.
TEST(LocalMap, TheGoalFramedMapKeepsItsRowsTowardTheGoal) {
  const envs::EnvConfig world;
  FlightMemory memory("local_map_goal", world);
  EXPECT_EQ(memory.input_width(), envs::kObservationSize + 2 * kCells);
  memory.remember(seen(world, 500, 0.0, 0.0, 70), {});  // heading +x, goal ahead, wall ahead
  memory.remember(seen(world, 500, M_PI, M_PI, world.range_finder_max_range), {});
  const std::vector<float> map = map_of(memory);
  const int centre = kLocalMap.cells / 2;
  const int toward_goal_row = row_at(kLocalMap, 70);
  EXPECT_EQ(map[toward_goal_row * kLocalMap.cells + centre], 1.0f);
  EXPECT_EQ(marked(map, 0, kCells), 1);
}

// The wide map keeps a wall the local one has lost: a hit seen 90 m ahead, then 300 m flown on
// past it, lies 210 m behind the UAV: outside the 300 m of local_map, inside the 900 m of
// local_map_wide, in the cell its size puts it.
TEST(LocalMap, TheWideMapKeepsAWallTheLocalOneHasLost) {
  const envs::EnvConfig world;
  FlightMemory local("local_map", world), wide("local_map_wide", world);
  const int wide_cells = kWideLocalMap.cells * kWideLocalMap.cells;
  EXPECT_EQ(wide.input_width(), envs::kObservationSize + 2 * wide_cells);
  for (FlightMemory* m : {&local, &wide}) {
    m->remember(seen(world, 1000, M_PI / 2, 0, 90), {});
    m->remember(seen(world, 700, M_PI / 2, 0, world.range_finder_max_range), {});
  }
  std::vector<float> map = map_of(local);
  for (int k = 0; k < kCells; ++k) EXPECT_EQ(map[k], 0.0f) << "cell " << k;
  map = map_of(wide);
  const int centre = kWideLocalMap.cells / 2;
  const int row = row_at(kWideLocalMap, -210);
  EXPECT_EQ(map[row * kWideLocalMap.cells + centre], 1.0f);
  EXPECT_EQ(marked(map, 0, wide_cells), 1);
}

// The coarse map keeps, in local_map's 50 columns, the path 200 m behind the UAV that local_map has
// lost: flown from 700 m to 500 m from the goal, the start lies outside local_map's 150 m half-side
// and inside the coarse map's 300, in the cell its 120 m cells put it.
TEST(LocalMap, TheCoarseMapKeepsThePathTheLocalOneHasLost) {
  const envs::EnvConfig world;
  FlightMemory local("local_map", world), coarse("local_map_coarse", world);
  EXPECT_EQ(coarse.input_width(), local.input_width());
  for (FlightMemory* m : {&local, &coarse}) {
    m->remember(seen(world, 700, M_PI / 2, 0, world.range_finder_max_range), {});
    m->remember(seen(world, 500, M_PI / 2, 0, world.range_finder_max_range), {});
  }
  const int centre = kCoarseLocalMap.cells / 2;
  EXPECT_EQ(marked(map_of(local), kCells, kCells), 1);  // visited: only where the UAV is now
  EXPECT_EQ(marked(map_of(coarse), kCells, kCells), 2);
  const int behind_row = row_at(kCoarseLocalMap, -200);
  EXPECT_EQ(map_of(coarse)[kCells + behind_row * kCoarseLocalMap.cells + centre], 1.0f);
}

}  // namespace
}  // namespace sdnav::nets
