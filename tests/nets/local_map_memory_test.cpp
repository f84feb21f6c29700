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
  const int ahead_row = static_cast<int>(std::floor(70 / kLocalMap.cell + 0.5 * kLocalMap.cells));
  EXPECT_EQ(map[ahead_row * kLocalMap.cells + centre], 1.0f);
  EXPECT_EQ(map[kCells + centre * kLocalMap.cells + centre], 1.0f);  // where the UAV is: visited
  int occupied = 0;
  for (int k = 0; k < kCells; ++k) occupied += map[k] != 0.0f;
  EXPECT_EQ(occupied, 1);
  // 120 m on toward the goal, the same wall now 10 m behind the UAV: it moved two cells back.
  memory.remember(seen(world, 380, M_PI / 2, 0, world.range_finder_max_range), {});
  map = map_of(memory);
  const int behind_row = static_cast<int>(std::floor(-50 / kLocalMap.cell + 0.5 * kLocalMap.cells));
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
  const int behind_row = static_cast<int>(std::floor(-70 / kLocalMap.cell + 0.5 * kLocalMap.cells));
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
  const int toward_goal_row = static_cast<int>(std::floor(70 / kLocalMap.cell + 0.5 * kLocalMap.cells));
  EXPECT_EQ(map[toward_goal_row * kLocalMap.cells + centre], 1.0f);
  int occupied = 0;
  for (int k = 0; k < kCells; ++k) occupied += map[k] != 0.0f;
  EXPECT_EQ(occupied, 1);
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
  const int row = static_cast<int>(std::floor(-210 / kWideLocalMap.cell + 0.5 * kWideLocalMap.cells));
  EXPECT_EQ(map[row * kWideLocalMap.cells + centre], 1.0f);
  int occupied = 0;
  for (int k = 0; k < wide_cells; ++k) occupied += map[k] != 0.0f;
  EXPECT_EQ(occupied, 1);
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
  auto visited = [&](const FlightMemory& m) {
    int count = 0;
    const std::vector<float> map = map_of(m);
    for (int k = 0; k < kCells; ++k) count += map[kCells + k] != 0.0f;
    return count;
  };
  EXPECT_EQ(visited(local), 1);  // only where the UAV is now
  EXPECT_EQ(visited(coarse), 2);
  const int behind_row = static_cast<int>(std::floor(-200 / kCoarseLocalMap.cell + 0.5 * kCoarseLocalMap.cells));
  EXPECT_EQ(map_of(coarse)[kCells + behind_row * kCoarseLocalMap.cells + centre], 1.0f);
}

}  // namespace
}  // namespace sdnav::nets
