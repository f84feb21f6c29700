// What settings and scenes may make the world allocate: a grid of at most kMaxGridCells cells and
// at most kMaxEpisodeObstacles obstacles in an episode, refused in one line naming the ceiling
// (a tiny grid_period once allocated without bound).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "envs/env_config.h"
#include "envs/scene_generator.h"
#include "envs/spatial_grid.h"
#include "envs/uav_env.h"

namespace sdnav::envs {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A legal world whose obstacle grid has `per_axis`^2 cells: the footprints shrink with the period.
EnvConfig fine_grid(double per_axis) {
  EnvConfig c;
  c.grid_period = c.world_side() / per_axis;
  c.min_spacing = c.grid_period;
  c.cylinder_radius = c.box_half_size = c.grid_period / 4;
  c.task_clearance = 0;
  return c;
}

TEST(AllocationLimits, GridCellsAreCountedAsTheGridBuildsThem) {
  EXPECT_EQ(grid_cells(1800, 1800, 180), 100.0);
  EXPECT_EQ(grid_cells(1800, 900, 200), 9.0 * 5.0);  // partial cells count
  EXPECT_EQ(grid_cells(10, 10, 180), 1.0);
  EXPECT_EQ(grid_cells(1e300, 1e300, 1e-300), std::numeric_limits<double>::infinity());
  EXPECT_EQ(grid_cells(1800, 1800, 0), std::numeric_limits<double>::infinity());
}

TEST(AllocationLimits, ATinyGridPeriodIsRefusedNamingTheCeiling) {
  EXPECT_NO_THROW(fine_grid(700).validate());  // 490,000 cells: allowed
  const EnvConfig c = fine_grid(1000);         // 1,000,000 cells
  EXPECT_THAT([&] { c.validate(); },
              ThrowsMessage<std::runtime_error>(HasSubstr("config key env.grid_period must be coarse enough for at most "
                                                          "500000 grid cells in a 1800 m world, got 1.8")));
  EnvConfig huge_world;  // the same through the area: an area_side of 10^6 km
  huge_world.area_side = 1e9;
  EXPECT_THAT([&] { huge_world.validate(); },
              ThrowsMessage<std::runtime_error>(HasSubstr("config key env.grid_period must be coarse enough")));
}

TEST(AllocationLimits, RefreshesThatWouldHoldTooManyObstaclesAreRefused) {
  EnvConfig c = EnvConfig::preset("ENV-I");
  c.area_factor = 100;  // 10,000 cells
  c.density = 1;
  c.refresh_interval = 45;  // 7 sets of 10,000 in 300 steps
  EXPECT_EQ(episode_obstacle_bound(c), 70000.0);
  EXPECT_NO_THROW(c.validate());
  c.refresh_interval = 1;  // 301 sets
  EXPECT_EQ(episode_obstacle_bound(c), 3010000.0);
  EXPECT_THAT([&] { c.validate(); },
              ThrowsMessage<std::runtime_error>(HasSubstr("config key env.refresh_interval must be 0 or rare enough for "
                                                          "at most 500000 obstacles in an episode of max_steps 300, got 1")));
  c = EnvConfig::preset("ENV-IV");
  c.refresh_interval = 1;
  c.max_steps = 1'000'000'000;  // 40 obstacles a set, but a billion sets
  EXPECT_THAT([&] { c.validate(); }, ThrowsMessage<std::runtime_error>(HasSubstr("config key env.refresh_interval")));
}

TEST(AllocationLimits, EveryPresetIsFarBelowBothCeilings) {
  for (std::string_view name : kEnvPresets) {
    const EnvConfig c = EnvConfig::preset(name);
    EXPECT_LE(grid_cells(c.world_side(), c.world_side(), c.grid_period), kMaxGridCells / 100) << name;
    EXPECT_LE(episode_obstacle_bound(c), kMaxEpisodeObstacles / 100) << name;
  }
}

// A scene file's own world size meets the config's grid_period only at the replay: the grid
// refuses it there, and the world is left with no episode to step.
TEST(AllocationLimits, AReplayedSceneTooLargeForTheGridIsRefusedAndEndsTheEpisode) {
  const EnvConfig c = fine_grid(500);  // 3.6 m cells: a 100 km scene would need 7.7e8 of them
  UavEnv env(c);
  env.reset(1);
  Scene scene = empty_scene(c);
  scene.size_x = scene.size_y = 100e3;
  scene.start = {500, 500, 50};
  scene.goal = {1500, 1500, 50};
  scene.obstacle_sets.push_back({0, {}});
  EXPECT_THAT([&] { env.reset(scene); },
              ThrowsMessage<std::runtime_error>(HasSubstr("more than the 500000 it may have")));
  EXPECT_THAT([&] { env.step({0, 0, 0}); }, ThrowsMessage<std::runtime_error>(HasSubstr("call reset first")));
  EXPECT_NO_THROW(env.reset(2));  // and a good reset flies again
  EXPECT_NO_THROW(env.step({0, 0, 0}));
}

TEST(AllocationLimits, TheGridRefusesTooManyCellsBeforeAllocating) {
  SpatialGrid grid;
  EXPECT_THAT([&] { grid.build({}, 1e6, 1e6, 1.0); },
              ThrowsMessage<std::runtime_error>(HasSubstr("would have 1e+12 cells, more than the 500000 it may have")));
  EXPECT_NO_THROW(grid.build({}, 7000, 7000, 10.0));  // 490,000 cells
}

}  // namespace
}  // namespace sdnav::envs
