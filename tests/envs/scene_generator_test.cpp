// The generator's promises checked on 10,000 scenes: spacing, clearances, start-goal distance,
// altitude band, and the measured density (occupied fraction of the grid) against x_d.
#include "envs/scene_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace sdnav::envs {
namespace {

// Checks one scene against the config; returns the number of distinct occupied grid cells,
// computed from the obstacle positions alone.
int check_scene(const EnvConfig& c, const Scene& s) {
  const auto& obstacles = s.obstacle_sets.at(0).obstacles;
  const ObstacleGrid g = obstacle_grid(c);
  std::set<std::pair<int, int>> cells;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    EXPECT_GE(o.x, 0.0);
    EXPECT_LE(o.x, s.size_x);
    EXPECT_GE(o.height, c.height_base + c.height_step);
    EXPECT_LE(o.height, c.height_base + c.height_step * c.height_levels);
    EXPECT_DOUBLE_EQ(o.size, o.shape == Shape::box ? c.box_half_size : c.cylinder_radius);
    for (size_t j = i + 1; j < obstacles.size(); ++j)
      EXPECT_GE(std::hypot(o.x - obstacles[j].x, o.y - obstacles[j].y), c.min_spacing - 1e-9);
    cells.insert({int(std::floor(o.x / g.cell_x)), int(std::floor(o.y / g.cell_y))});
    EXPECT_GE(o.horizontal_clearance(s.start.x, s.start.y), c.task_clearance);
    EXPECT_GE(o.horizontal_clearance(s.goal.x, s.goal.y), c.task_clearance);
  }
  EXPECT_GE(horizontal_distance(s.start, s.goal), c.min_start_goal_distance);
  for (const Vec3& p : {s.start, s.goal}) {
    EXPECT_GE(p.z, c.start_goal_altitude_min);
    EXPECT_LE(p.z, c.start_goal_altitude_max);
    EXPECT_GE(p.x, c.task_clearance);
    EXPECT_LE(p.x, s.size_x - c.task_clearance);
    EXPECT_GE(p.y, c.task_clearance);
    EXPECT_LE(p.y, s.size_y - c.task_clearance);
  }
  EXPECT_EQ(cells.size(), obstacles.size()) << "two obstacles in one grid cell";
  return static_cast<int>(cells.size());
}

struct Case {
  EnvConfig config;
  int scenes;
};

TEST(SceneGenerator, TenThousandScenesKeepEveryConstraint) {
  EnvConfig jittered = EnvConfig::preset("ENV-II");
  jittered.grid_period = 240.0;  // room for a 30 m jitter with 180 m spacing
  jittered.position_jitter = 30.0;
  jittered.box_random_yaw = true;
  const Case cases[] = {{EnvConfig::preset("ENV-I"), 6000}, {EnvConfig::preset("ENV-II"), 2500},
                        {jittered, 1400}, {EnvConfig::preset("ENV-III"), 100}};
  base::Rng rng(2024);
  int total = 0;
  for (const Case& k : cases) {
    const int cells = obstacle_grid(k.config).cell_count();
    double occupied = 0;
    double start_goal = 0;
    for (int n = 0; n < k.scenes; ++n) {
      const Scene s = generate_scene(k.config, rng);
      occupied += check_scene(k.config, s);
      start_goal += horizontal_distance(s.start, s.goal);
      if (::testing::Test::HasFailure()) return;
    }
    total += k.scenes;
    const double measured = occupied / (double(cells) * k.scenes);
    EXPECT_NEAR(measured, k.config.density, 0.5 / cells) << "measured density";
    // The world's side grows as sqrt(x_a): the mean start-goal distance scales with it.
    const double mean = start_goal / k.scenes;
    EXPECT_GT(mean, 0.45 * k.config.world_side());
    EXPECT_LT(mean, 0.65 * k.config.world_side());
  }
  EXPECT_EQ(total, 10000);
}

TEST(SceneGenerator, GridMatchesTheDensityDefinition) {
  const ObstacleGrid one = obstacle_grid(EnvConfig::preset("ENV-I"));
  EXPECT_EQ(one.cells_x, 10);
  EXPECT_DOUBLE_EQ(one.cell_x, 180.0);
  const EnvConfig env3 = EnvConfig::preset("ENV-III");
  EXPECT_NEAR(env3.world_side(), 1800.0 * std::sqrt(8.0), 1e-9);
  const ObstacleGrid three = obstacle_grid(env3);
  EXPECT_EQ(three.cells_x, 28);  // floor(5091.2 / 180)
  EXPECT_GE(three.cell_x, 180.0);
  base::Rng rng(1);
  EXPECT_EQ(generate_obstacles(env3, rng).size(), size_t(std::lround(0.6 * 28 * 28)));
}

TEST(SceneGenerator, KeepOutsAreRespected) {
  const EnvConfig c = EnvConfig::preset("ENV-II");
  base::Rng rng(7);
  for (int n = 0; n < 500; ++n) {
    const KeepOut a{rng.uniform(0, 1800), rng.uniform(0, 1800), 100}, b{rng.uniform(0, 1800), rng.uniform(0, 1800), 100};
    for (const Obstacle& o : generate_obstacles(c, rng, {a, b})) {
      ASSERT_GE(o.horizontal_clearance(a.x, a.y), 100.0);
      ASSERT_GE(o.horizontal_clearance(b.x, b.y), 100.0);
    }
  }
}

TEST(SceneGenerator, ZeroDensityIsEmptyAndFullDensityFillsEveryCell) {
  EnvConfig c;
  c.density = 0;
  base::Rng rng(3);
  EXPECT_TRUE(generate_obstacles(c, rng).empty());
  c.density = 1;
  EXPECT_EQ(generate_obstacles(c, rng).size(), 100u);
}

TEST(SceneGenerator, ImpossibleTaskThrowsNamingTheSetting) {
  EnvConfig c;
  c.density = 1.0;
  c.task_clearance = 70.0;  // in a full grid no point is farther than 90 sqrt2 - 60 = 67 m from every obstacle
  base::Rng rng(3);
  try {
    generate_scene(c, rng);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("task_clearance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sdnav::envs
