// The walls layout's promises, checked on many scenes of every walls preset: walls out of reach
// from above, start and goal clear of every footprint, the direct line into a wall, a path around
// every obstacle (found by a flood fill of this test's own, finer than the generator's), the grid's
// obstacles a street away from the walls; and the pieces it is built of (rectangle overlap, the
// free-space check) against hand-made cases and brute-force sampling.
#include "envs/wall_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "envs/free_space.h"
#include "envs/scene_generator.h"
#include "envs/uav_env.h"

namespace sdnav::envs {
namespace {

constexpr double kPi = std::numbers::pi;

// Whether a path around every obstacle joins a and b: a flood fill over 5 m cells whose centres
// keep 4 m (more than half a cell's diagonal) from every footprint; written apart from FreeSpace.
bool flood_fill_joins(const std::vector<Obstacle>& obstacles, double side, Vec3 a, Vec3 b) {
  constexpr double kCell = 5.0, kKeep = 4.0;
  const int n = static_cast<int>(std::ceil(side / kCell));
  std::vector<char> state(static_cast<size_t>(n) * n, 0);  // 0 free, 1 blocked, 2 reached
  for (const Obstacle& o : obstacles) {  // the cells within the obstacle's enclosing circle, tested one by one
    const double r = o.footprint_radius() + kKeep;
    for (int cy = std::max(0, int((o.y - r) / kCell)); cy < std::min(n, int((o.y + r) / kCell) + 1); ++cy)
      for (int cx = std::max(0, int((o.x - r) / kCell)); cx < std::min(n, int((o.x + r) / kCell) + 1); ++cx)
        if (o.horizontal_clearance((cx + 0.5) * kCell, (cy + 0.5) * kCell) < kKeep) state[cy * n + cx] = 1;
  }
  const int ax = int(a.x / kCell), ay = int(a.y / kCell), bx = int(b.x / kCell), by = int(b.y / kCell);
  if (state[ay * n + ax] != 0) return false;
  std::vector<std::pair<int, int>> stack{{ax, ay}};
  state[ay * n + ax] = 2;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    if (x == bx && y == by) return true;
    for (const auto& [nx, ny] : {std::pair{x - 1, y}, std::pair{x + 1, y}, std::pair{x, y - 1}, std::pair{x, y + 1}}) {
      if (nx < 0 || ny < 0 || nx >= n || ny >= n || state[ny * n + nx] != 0) continue;
      state[ny * n + nx] = 2;
      stack.push_back({nx, ny});
    }
  }
  return false;
}

bool line_meets_a_wall(const std::vector<Obstacle>& obstacles, Vec3 a, Vec3 b) {
  for (double f = 0; f <= 1; f += 1e-4) {  // every 0.1 m or less of a task's line
    const Vec3 p = a + f * (b - a);
    for (const Obstacle& o : obstacles)
      if (o.shape == Shape::wall && o.horizontal_clearance(p.x, p.y) <= 0) return true;
  }
  return false;
}

TEST(WallLayout, EveryPresetsTasksMeetAWallAndCanBeFlown) {
  for (const std::string_view name : kWallEnvPresets) {
    const EnvConfig c = EnvConfig::preset(name);
    base::Rng rng(77);
    int walls = 0;
    for (int n = 0; n < 25; ++n) {
      const Scene s = generate_scene(c, rng);
      const auto& obstacles = s.obstacle_sets.at(0).obstacles;
      for (const Obstacle& o : obstacles) {
        EXPECT_GE(o.horizontal_clearance(s.start.x, s.start.y), c.task_clearance) << name;
        EXPECT_GE(o.horizontal_clearance(s.goal.x, s.goal.y), c.task_clearance) << name;
        if (o.shape != Shape::wall) continue;
        ++walls;
        EXPECT_GT(o.height, c.ceiling) << name;
        EXPECT_NEAR(o.half_width, c.walls.thickness / 2, 1e-9) << name;
      }
      EXPECT_GE(horizontal_distance(s.start, s.goal), c.min_start_goal_distance) << name;
      EXPECT_TRUE(line_meets_a_wall(obstacles, s.start, s.goal)) << name << " scene " << n;
      EXPECT_TRUE(flood_fill_joins(obstacles, s.size_x, s.start, s.goal)) << name << " scene " << n;
    }
    EXPECT_GT(walls, 25 * 8) << name << ": too few walls to be a walls world";
  }
}

// A pilot that knows the map, to show that the tasks are fair: the shortest path on a 10 m raster
// keeping kKeep from every footprint, cut into straight legs wherever they keep that clearance too,
// flown leg by leg with the world's own dynamics (braking into each corner, turning on the spot).
class MapPilot {
 public:
  static constexpr double kCell = 10.0, kKeep = 18.0;  // below task_clearance, so start and goal are free

  // A plan from `from` to the goal around `obstacles` in a world of side `side`.
  MapPilot(const std::vector<Obstacle>& obstacles, double side, Vec3 origin, Vec3 target) : obstacles_(obstacles), goal_(target) {
    const int n = static_cast<int>(std::ceil(side / kCell));
    std::vector<int> from(static_cast<size_t>(n) * n, -2);  // -2 blocked or unseen, -1 the start, else the cell before
    std::vector<char> free(from.size());
    for (int c = 0; c < n * n; ++c) free[c] = clear({(c % n + 0.5) * kCell, (c / n + 0.5) * kCell, 0});
    const auto cell = [&](Vec3 p) { return int(p.y / kCell) * n + int(p.x / kCell); };
    const int start = cell(origin), goal = cell(goal_);
    std::vector<int> queue{start};
    from[start] = -1;
    for (size_t q = 0; q < queue.size() && from[goal] == -2; ++q) {  // breadth first, 8 neighbours
      const int x = queue[q] % n, y = queue[q] / n;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy, c = ny * n + nx;
          if (nx < 0 || ny < 0 || nx >= n || ny >= n || from[c] != -2 || (!free[c] && c != goal)) continue;
          if (dx != 0 && dy != 0 && !(free[y * n + nx] && free[ny * n + x])) continue;  // no corner cutting
          from[c] = queue[q];
          queue.push_back(c);
        }
    }
    if (from[goal] == -2) return;
    std::vector<Vec3> cells{{goal_.x, goal_.y, 0}};
    for (int c = from[goal]; c != -1; c = from[c]) cells.push_back({(c % n + 0.5) * kCell, (c / n + 0.5) * kCell, 0});
    cells.back() = {origin.x, origin.y, 0};
    std::reverse(cells.begin(), cells.end());
    for (size_t i = 0; i + 1 < cells.size();) {  // the farthest cell still in sight from the last corner
      size_t j = i + 1;
      while (j + 1 < cells.size() && sees(cells[i], cells[j + 1])) ++j;
      legs_.push_back(cells[j]);
      i = j;
    }
  }
  bool has_path() const { return !legs_.empty(); }

  Action act(const StepInfo& info, const EnvConfig& c) {
    const Vec3 p = info.uav.position;
    while (next_ + 1 < legs_.size() && horizontal_distance(p, legs_[next_]) < 1.0) ++next_;
    const Vec3 to = legs_[next_];
    const double distance = horizontal_distance(p, to);
    const double error = std::remainder(std::atan2(to.y - p.y, to.x - p.x) - info.uav.heading, 2 * kPi);
    const double brake = std::sqrt(2 * 0.8 * c.max_speed_change * distance);
    const double speed = std::abs(error) > c.max_heading_change ? 0.0 : std::min({40.0, brake, distance});
    const double climb = std::clamp(goal_.z - p.z, -5.0, 5.0);
    return {float(std::clamp((speed - info.uav.speed) / c.max_speed_change, -1.0, 1.0)),
            float(std::clamp(error / c.max_heading_change, -1.0, 1.0)),
            float(std::clamp((climb - info.uav.climb) / c.max_climb_rate_change, -1.0, 1.0))};
  }

 private:
  bool clear(Vec3 p) const {
    for (const Obstacle& o : obstacles_)
      if (o.horizontal_clearance(p.x, p.y) < kKeep) return false;
    return true;
  }
  bool sees(Vec3 a, Vec3 b) const {
    const int samples = static_cast<int>(horizontal_distance(a, b) / 2.0) + 1;
    for (int k = 0; k <= samples; ++k)
      if (!clear(a + (double(k) / samples) * (b - a))) return false;
    return true;
  }

  std::vector<Obstacle> obstacles_;
  Vec3 goal_;
  std::vector<Vec3> legs_;  // corner points, the goal last
  size_t next_ = 0;
};

// Flies one task of `env`'s next scene with a MapPilot that plans again whenever the obstacles are
// re-drawn; the outcome.
Outcome fly_with_the_map(UavEnv& env) {
  const ResetResult start = env.reset();
  const Scene& s = env.scene();
  MapPilot pilot(env.obstacles(), s.size_x, s.start, s.goal);
  if (!pilot.has_path()) return Outcome::none;
  StepInfo info = start.info;
  for (;;) {
    const StepResult r = env.step(pilot.act(info, env.config()));
    info = r.info;
    if (r.terminated || r.truncated) return info.outcome;
    if (r.info.refreshed) pilot = MapPilot(env.obstacles(), s.size_x, info.uav.position, s.goal);
  }
}

// Every preset's tasks, the dynamic one's too: a refresh keeps refresh_clearance from the UAV, and
// the pilot plans again around the new obstacles. (300 tasks per preset arrived too, when measured.)
TEST(WallLayout, APilotThatKnowsTheMapFliesEveryTask) {
  for (const std::string_view name : kWallEnvPresets) {
    UavEnv env(EnvConfig::preset(name), 31);
    for (int task = 0; task < 30; ++task) EXPECT_EQ(fly_with_the_map(env), Outcome::success) << name << " task " << task;
  }
}

TEST(WallLayout, TheGridsObstaclesKeepAStreetFromEveryWall) {
  const EnvConfig c = EnvConfig::preset("WALLS-DENSE");
  base::Rng rng(5);
  int between = 0;
  for (int n = 0; n < 50; ++n) {
    const Field f = generate_field(c, rng);
    for (const Obstacle& o : f.obstacles) {
      if (o.shape == Shape::wall) continue;
      ++between;
      for (const Obstacle& w : f.obstacles) {
        if (w.shape == Shape::wall) {
          ASSERT_GE(w.horizontal_clearance(o.x, o.y), o.footprint_radius() + c.walls.street_width);
        }
      }
    }
  }
  EXPECT_GT(between, 50);  // the dense preset does mix cylinders and cubes in
}

TEST(WallLayout, SameSeedSameScene) {
  const EnvConfig c = EnvConfig::preset("WALLS-DENSE");
  base::Rng a(9), b(9);
  const Scene x = generate_scene(c, a), y = generate_scene(c, b);
  EXPECT_EQ(scene_to_json(x), scene_to_json(y));
}

TEST(WallLayout, ADynamicWallsWorldKeepsItsWallsAndMovesTheRest) {
  EnvConfig c = EnvConfig::preset("WALLS-DYNAMIC");
  c.refresh_interval = 5;
  UavEnv env(c, 2);
  env.reset();
  for (int i = 0; i < 6 && !env.episode_over(); ++i) env.step({-1, 0, 0});
  const Scene& s = env.scene();
  ASSERT_EQ(s.obstacle_sets.size(), 2u);
  const auto walls_of = [](const std::vector<Obstacle>& obstacles) {
    std::vector<Obstacle> w;
    for (const Obstacle& o : obstacles)
      if (o.shape == Shape::wall) w.push_back(o);
    return w;
  };
  const auto first = walls_of(s.obstacle_sets[0].obstacles), second = walls_of(s.obstacle_sets[1].obstacles);
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) EXPECT_TRUE(first[i].x == second[i].x && first[i].yaw == second[i].yaw);
  EXPECT_NE(scene_to_json(s)["obstacle_sets"][0], scene_to_json(s)["obstacle_sets"][1]);
}

TEST(RectsOverlap, HandMadeCases) {
  const Rect a{0, 0, 10, 2, 0};
  EXPECT_TRUE(rects_overlap(a, {0, 0, 2, 10, 0}));           // a plus: no corner inside the other
  EXPECT_TRUE(rects_overlap(a, {22, 0, 12, 2, 0}));          // touching ends
  EXPECT_FALSE(rects_overlap(a, {22.01, 0, 12, 2, 0}));
  EXPECT_FALSE(rects_overlap(a, {0, 5, 10, 2, kPi / 32}));   // 5 m above, turned a little: 3 cm apart
  EXPECT_TRUE(rects_overlap(a, {0, 5, 10, 2, kPi / 2 - 0.3}));
}

// Rectangles that share a sampled point overlap; rectangles said not to overlap share none.
TEST(RectsOverlap, AgreesWithSampledPoints) {
  base::Rng rng(13);
  int overlapping = 0;
  for (int n = 0; n < 3000; ++n) {
    const Rect a{rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(1, 60), rng.uniform(1, 60), rng.uniform(-kPi, kPi)};
    const Rect b{rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(1, 60), rng.uniform(1, 60), rng.uniform(-kPi, kPi)};
    const Obstacle in_b = wall_on(b, 1);
    bool shared = false;
    for (int k = 0; k < 400 && !shared; ++k) {
      double x, y;
      draw_point_in(a, rng, x, y);
      shared = in_b.horizontal_clearance(x, y) <= 0;
    }
    if (shared) {
      ASSERT_TRUE(rects_overlap(a, b)) << "case " << n;
    }
    if (!rects_overlap(a, b)) {
      ASSERT_FALSE(shared) << "case " << n;
    }
    overlapping += shared;
  }
  EXPECT_GT(overlapping, 500);
}

// A closed yard of 100 m walls 10 m thick around (500, 500), with a gate of `gate` m in its west wall.
std::vector<Obstacle> yard(double gate) {
  const Rect north{500, 555, 60, 5, 0}, south{500, 445, 60, 5, 0}, east{555, 500, 60, 5, kPi / 2};
  std::vector<Obstacle> walls{wall_on(north, 200), wall_on(south, 200), wall_on(east, 200)};
  if (gate == 0) {
    walls.push_back(wall_on({445, 500, 60, 5, kPi / 2}, 200));
  } else {
    const double piece = (120 - gate) / 2;  // the west wall spans y in [440, 560]
    walls.push_back(wall_on({445, 440 + piece / 2, piece / 2, 5, kPi / 2}, 200));
    walls.push_back(wall_on({445, 560 - piece / 2, piece / 2, 5, kPi / 2}, 200));
  }
  return walls;
}

TEST(FreeSpace, AClosedYardIsCutOffAndAGateOpensIt) {
  EXPECT_FALSE(FreeSpace(yard(0), 1000, 1000, 5).connected(500, 500, 100, 100));
  EXPECT_TRUE(FreeSpace(yard(40), 1000, 1000, 5).connected(500, 500, 100, 100));
  // A gate narrower than two cells of 5 m may pass unseen (the check is conservative), never the reverse.
  EXPECT_FALSE(FreeSpace(yard(6), 1000, 1000, 5).connected(500, 500, 100, 100));
  const FreeSpace open(yard(40), 1000, 1000, 5);
  EXPECT_EQ(open.region(500, 555), -1);  // inside a wall
  EXPECT_EQ(open.region(-1, 5), -1);     // outside the world
  EXPECT_TRUE(open.connected(10, 10, 990, 990));
  EXPECT_THROW(FreeSpace({}, 1e5, 1e5, 1), std::runtime_error);  // 10^10 cells
}

TEST(WallSettings, ImpossibleWallsWorldsAreRefusedNamingTheKey) {
  const auto error_of = [](const nlohmann::json& walls, const nlohmann::json& env = nlohmann::json::object()) {
    nlohmann::json j = env;
    j["layout"] = "walls";
    j["walls"] = walls;
    try {
      EnvConfig::from_json(j);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error_of(nlohmann::json::object()), "accepted");
  EXPECT_EQ(error_of({{"height", 150}}),
            "config key env.walls.height must be > ceiling (a wall the UAV could climb over is no wall), got 150");
  EXPECT_NE(error_of({{"size_min", 400}}).find("env.walls.size_max must be >= walls.size_min"), std::string::npos);
  EXPECT_NE(error_of({{"gate_width", 15}}).find("env.walls.gate_width must be > 2 * walls.path_cell"), std::string::npos);
  EXPECT_NE(error_of({{"path_cell", 1}}, {{"area_factor", 100}}).find("env.walls.path_cell must be coarse enough"),
            std::string::npos);
  EXPECT_NE(error_of({{"path_cell", 12}}, {{"task_clearance", 10}}).find("env.walls.path_cell must be <= task_clearance"),
            std::string::npos);
  EXPECT_NE(error_of({{"gap_reach", 800}}).find("env.walls.gap_reach must be in"), std::string::npos);
  EXPECT_NE(error_of({{"long_walls", -1}}).find("env.walls.long_walls must be"), std::string::npos);
  EXPECT_NE(error_of({{"structures_per_km2", 0}, {"long_walls", 0}}).find("env.walls.structures_per_km2 must be > 0 or"),
            std::string::npos);
  EXPECT_NE(error_of({{"gate_widht", 50}}).find("unknown config key env.walls.gate_widht"), std::string::npos);
  EXPECT_NE(error_of({{"structures_per_km2", 10}}, {{"area_factor", 100}})
                .find("env.walls.structures_per_km2 must be small enough for at most 1000 structures"),
            std::string::npos);
  // The paper's grid layout does not care about the walls' rules.
  EXPECT_NO_THROW(EnvConfig::from_json({{"walls", {{"height", 10}}}}));
}

}  // namespace
}  // namespace sdnav::envs
