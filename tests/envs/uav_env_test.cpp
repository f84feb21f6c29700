// The world's dynamics on hand-made scenes: eq. (1), swept collisions, arrival, termination,
// sensing, determinism and dynamic refreshes.
#include "envs/uav_env.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "core/base/rng.h"
#include "envs/scene_generator.h"

namespace sdnav::envs {
namespace {

constexpr double kPi = std::numbers::pi;
const Action kHover{-1, 0, 0};   // from speed 0 stays at 0
const Action kCoast{0, 0, 0};

Scene hand_made(const EnvConfig& c, std::vector<Obstacle> obstacles, Vec3 start = {500, 500, 50},
                Vec3 goal = {1500, 1500, 50}, double heading = 0.0) {
  Scene s = empty_scene(c);
  s.start = start;
  s.goal = goal;
  s.start_heading = heading;
  s.obstacle_sets.push_back({0, std::move(obstacles)});
  return s;
}

EnvConfig cruising(double speed) {
  EnvConfig c;
  c.initial_speed = speed;
  return c;
}

TEST(UavEnv, KinematicsFollowEquationOne) {
  UavEnv env(EnvConfig{});
  env.reset(hand_made(env.config(), {}));
  StepResult r = env.step({1, 0, 0});  // v = 5
  EXPECT_DOUBLE_EQ(r.info.uav.speed, 5.0);
  EXPECT_DOUBLE_EQ(r.info.uav.position.x, 505.0);
  r = env.step({0, 1, 1});  // θ = π/4 (used for this move), ω = 2
  EXPECT_DOUBLE_EQ(r.info.uav.heading, kPi / 4);
  EXPECT_DOUBLE_EQ(r.info.uav.climb, 2.0);
  EXPECT_NEAR(r.info.uav.position.x, 505.0 + 5.0 * std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(r.info.uav.position.y, 500.0 + 5.0 * std::sin(kPi / 4), 1e-12);
  EXPECT_DOUBLE_EQ(r.info.uav.position.z, 52.0);
  r = env.step({7, -3, -0.5f});  // clamped to (1, -1, -0.5)
  EXPECT_DOUBLE_EQ(r.info.uav.speed, 10.0);
  EXPECT_NEAR(r.info.uav.heading, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.info.uav.climb, 1.0);
  EXPECT_EQ(r.info.step, 3);
}

TEST(UavEnv, SpeedClimbAndHeadingStayBounded) {
  UavEnv env(EnvConfig{});
  env.reset(hand_made(env.config(), {}, {900, 900, 60}, {100, 100, 60}));
  StepResult r;
  for (int i = 0; i < 30; ++i) r = env.step({1, 1, 0});  // full throttle, turning in a circle
  EXPECT_DOUBLE_EQ(r.info.uav.speed, 50.0);
  EXPECT_GT(r.info.uav.heading, -kPi);
  EXPECT_LE(r.info.uav.heading, kPi);
  env.reset(hand_made(env.config(), {}, {900, 900, 60}, {100, 100, 60}));
  for (int i = 0; i < 4; ++i) r = env.step({-1, 0, 1});  // ω: 2, 4, 6, 8
  r = env.step({-1, 0, 1});
  r = env.step({-1, 0, 1});
  EXPECT_DOUBLE_EQ(r.info.uav.climb, 10.0);
  EXPECT_DOUBLE_EQ(r.info.uav.speed, 0.0);
}

TEST(UavEnv, FastUavCrossingAThinObstacleBetweenStepsCollides) {
  // At 50 m/step the end points (x = 500, 550) are both clear of a 1 m pole at x = 525.
  UavEnv env(cruising(50));
  env.reset(hand_made(env.config(), {{Shape::cylinder, 525, 500, 1, 200, 0}}, {500, 500, 50}));
  const StepResult r = env.step(kCoast);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.info.outcome, Outcome::collision);
  EXPECT_NEAR(r.info.uav.position.x, 524.0, 1e-9);  // stopped at the contact point
  EXPECT_DOUBLE_EQ(r.info.reward.terminal, env.config().collision_reward);
  EXPECT_DOUBLE_EQ(r.info.reward.obstacle, -env.config().obstacle_penalty_scale);
  EXPECT_THROW(env.step(kCoast), std::runtime_error);
}

TEST(UavEnv, ThinBoxCornerIsNotTunnelledEither) {
  UavEnv env(cruising(50));
  env.reset(hand_made(env.config(), {{Shape::box, 525, 500.5, 1, 200, kPi / 4}}, {500, 500, 50}));
  EXPECT_EQ(env.step(kCoast).info.outcome, Outcome::collision);
}

TEST(UavEnv, AThinLongWallIsNotTunnelled) {
  // A 1 m thick wall across 2 km (wider than a grid cell: the grid keeps it apart), crossed between
  // two steps 600 m from its centre.
  UavEnv env(cruising(50));
  env.reset(hand_made(env.config(), {{Shape::wall, 525, 1000, 1000, 200, kPi / 2, 0.5}}, {500, 400, 50}));
  const StepResult r = env.step(kCoast);
  EXPECT_EQ(r.info.outcome, Outcome::collision);
  EXPECT_EQ(r.info.contact, Contact::obstacle);
  EXPECT_NEAR(r.info.uav.position.x, 524.5, 1e-9);
}

// Moves of 50 m at random headings and climbs toward a random wall: the world's swept contact is
// where stepping along the move every centimetre first finds a point inside the wall.
TEST(UavEnv, SweptMovesAgainstWallsAgreeWithMarching) {
  base::Rng rng(61);
  int collisions = 0;
  for (int n = 0; n < 1500; ++n) {
    EnvConfig c = cruising(50);
    c.max_climb_rate_change = 10;
    const Obstacle w{Shape::wall, rng.uniform(700, 1100), rng.uniform(700, 1100), rng.uniform(5, 400), rng.uniform(60, 200),
                     rng.uniform(-3.2, 3.2), rng.uniform(0.5, 15)};
    // Toward a point of the wall's footprint from 5 to 80 m away, so that about half the moves reach it.
    const double along = rng.uniform(-w.size, w.size), across = rng.uniform(-w.half_width, w.half_width);
    const double heading = rng.uniform(-kPi, kPi), away = rng.uniform(5, 80);
    const Vec3 start{w.x + along * std::cos(w.yaw) - across * std::sin(w.yaw) - away * std::cos(heading),
                     w.y + along * std::sin(w.yaw) + across * std::cos(w.yaw) - away * std::sin(heading), rng.uniform(40, 139)};
    if (w.contains(start)) continue;
    UavEnv env(c);
    env.reset(hand_made(c, {w}, start, {1700, 1700, 50}, heading));
    const float climb = static_cast<float>(rng.uniform(-1, 1));
    const StepResult r = env.step({0, 0, climb});
    const Vec3 move{50 * std::cos(heading), 50 * std::sin(heading), 10.0 * climb};
    std::optional<double> marched;
    for (double f = 0; f <= 1 && !marched; f += 0.0002)  // 1 cm of the 50 m move
      if (w.contains(start + f * move)) marched = f;
    if (marched) {
      ASSERT_EQ(r.info.outcome, Outcome::collision) << "case " << n;
      const double flown = norm(r.info.uav.position - start) / norm(move);
      ASSERT_LE(flown, *marched + 1e-9) << "case " << n;
      ASSERT_GT(flown, *marched - 0.0002 - 1e-9) << "case " << n;
      ++collisions;
    } else if (r.info.outcome == Outcome::collision) {  // a sliver between two samples: the contact lies on the wall
      const Vec3 p = r.info.uav.position;
      ASSERT_LT(w.horizontal_clearance(p.x, p.y), 1e-6) << "case " << n;
    }
  }
  EXPECT_GT(collisions, 400);
}

TEST(UavEnv, ObstacleBelowTheFlightLevelIsNeitherSeenNorHit) {
  UavEnv env(cruising(50));
  env.reset(hand_made(env.config(), {{Shape::cylinder, 560, 500, 20, 40, 0}}, {500, 500, 50}));
  const StepResult r = env.step(kCoast);
  EXPECT_EQ(r.info.outcome, Outcome::none);
  for (double d : r.info.ranges) EXPECT_DOUBLE_EQ(d, 100.0);
}

TEST(UavEnv, ABeamDepthSeesObstacleTopsBelowAtTheSlantDistance) {
  // A 40 m cylinder top 10 m below the UAV, its edge 40 m ahead.
  EnvConfig c = cruising(0);
  const std::vector<Obstacle> low{{Shape::cylinder, 560, 500, 20, 40, 0}};
  c.range_finder_beam_depth = 30;
  UavEnv env(c);
  const ResetResult r = env.reset(hand_made(c, low, {500, 500, 50}));
  EXPECT_NEAR(r.info.ranges[0], std::hypot(40.0, 10.0), 1e-9);
  EXPECT_DOUBLE_EQ(r.info.ranges[6], 100.0);  // behind: nothing
  c.range_finder_beam_depth = 5;                // the top is deeper than the beam reaches
  UavEnv shallow(c);
  EXPECT_DOUBLE_EQ(shallow.reset(hand_made(c, low, {500, 500, 50})).info.ranges[0], 100.0);
  // Directly above the top, every ray reads the drop to it.
  c.range_finder_beam_depth = 30;
  UavEnv above(c);
  for (double d : above.reset(hand_made(c, low, {560, 500, 50})).info.ranges) EXPECT_NEAR(d, 10.0, 1e-9);
}

TEST(UavEnv, WallsCanStayOutOfTheObstacleReward) {
  EnvConfig c = cruising(0);
  UavEnv with_walls(c);
  with_walls.reset(hand_made(c, {}, {1770, 500, 50}));
  const StepResult seen = with_walls.step(kHover);
  EXPECT_DOUBLE_EQ(seen.info.reward.obstacle, 50.0 * (30.0 / 100.0 - 1.0));
  c.walls_in_obstacle_reward = false;
  UavEnv without(c);
  without.reset(hand_made(c, {}, {1770, 500, 50}));
  const StepResult r = without.step(kHover);
  EXPECT_DOUBLE_EQ(r.info.reward.obstacle, 0.0);
  EXPECT_NEAR(r.info.ranges[0], 30.0, 1e-9);  // the wall is still observed
}

TEST(UavEnv, HorizontalApproachDistancePaysNothingForAClimb) {
  EnvConfig c;
  c.approach_distance = ApproachDistance::horizontal;
  UavEnv env(c);
  env.reset(hand_made(c, {}, {500, 500, 50}, {1500, 500, 100}));
  EXPECT_DOUBLE_EQ(env.step({-1, 0, 1}).info.reward.target, 0.0);  // climbing in place
  UavEnv three_d(EnvConfig{});
  three_d.reset(hand_made(EnvConfig{}, {}, {500, 500, 50}, {1500, 500, 100}));
  EXPECT_GT(three_d.step({-1, 0, 1}).info.reward.target, 0.0);
}

TEST(UavEnv, DescendingOntoAnObstacleTopCollides) {
  EnvConfig c = cruising(10);
  UavEnv env(c);
  // Over a 48 m tall cylinder at 50 m, descending 4 m in the first step: the move ends inside it.
  env.reset(hand_made(c, {{Shape::cylinder, 530, 500, 40, 48, 0}}, {500, 500, 50}));
  StepResult r = env.step({0, 0, -1});  // ω = -2: z 48 at x 510, touching the top
  EXPECT_EQ(r.info.outcome, Outcome::collision);
}

TEST(UavEnv, GroundCollisionStopsAtZeroAltitude) {
  EnvConfig c;
  UavEnv env(c);
  env.reset(hand_made(c, {}, {500, 500, 5}));
  StepResult r = env.step({0, 0, -1});  // z 5 -> 3
  ASSERT_EQ(r.info.outcome, Outcome::none);
  r = env.step({0, 0, -1});  // ω -4: z 3 -> -1, contact at 0
  EXPECT_EQ(r.info.outcome, Outcome::collision);
  EXPECT_NEAR(r.info.uav.position.z, 0.0, 1e-12);
}

TEST(UavEnv, LeavingTheWorldCollidesAtTheBoundary) {
  UavEnv env(cruising(50));
  env.reset(hand_made(env.config(), {}, {1780, 500, 50}, {100, 100, 50}));
  const StepResult r = env.step(kCoast);
  EXPECT_EQ(r.info.outcome, Outcome::collision);
  EXPECT_NEAR(r.info.uav.position.x, 1800.0, 1e-9);
}

TEST(UavEnv, CeilingHoldsTheAltitude) {
  EnvConfig c;
  UavEnv env(c);
  env.reset(hand_made(c, {}, {500, 500, c.ceiling - 1}));
  const StepResult r = env.step({0, 0, 1});
  EXPECT_EQ(r.info.outcome, Outcome::none);
  EXPECT_DOUBLE_EQ(r.info.uav.position.z, c.ceiling);
  EXPECT_DOUBLE_EQ(r.info.uav.climb, 0.0);
}

// With an altitude floor the same dive as in the ground test is held, not a collision.
TEST(UavEnv, AltitudeFloorHoldsLikeTheCeiling) {
  EnvConfig c;
  c.altitude_floor = 10;
  UavEnv env(c);
  env.reset(hand_made(c, {}, {500, 500, 11}));
  StepResult r = env.step({0, 0, -1});  // ω -2: z 11 -> 9, held at 10
  EXPECT_EQ(r.info.outcome, Outcome::none);
  EXPECT_DOUBLE_EQ(r.info.uav.position.z, 10.0);
  EXPECT_DOUBLE_EQ(r.info.uav.climb, 0.0);
  for (int i = 0; i < 5; ++i) r = env.step({0, 0, -1});
  EXPECT_EQ(r.info.outcome, Outcome::none);
  EXPECT_DOUBLE_EQ(r.info.uav.position.z, 10.0);
  c.altitude_floor = c.start_goal_altitude_min + 1;  // above the lowest start: impossible
  EXPECT_THROW(c.validate(), std::runtime_error);
}

TEST(UavEnv, ArrivalIsDetectedAlongTheMove) {
  UavEnv env(cruising(50));
  // The goal is 30 m ahead: the 50 m move passes through the 10 m sphere, entering 20 m out.
  env.reset(hand_made(env.config(), {}, {500, 500, 50}, {530, 500, 50}));
  const StepResult r = env.step(kCoast);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.info.outcome, Outcome::success);
  EXPECT_NEAR(r.info.uav.position.x, 520.0, 1e-9);
  EXPECT_NEAR(r.info.distance_to_goal, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.info.reward.terminal, env.config().arrival_reward);
  EXPECT_DOUBLE_EQ(r.info.reward.target, std::exp(0.05 * 20.0));
}

TEST(UavEnv, ArrivalBeforeAnObstacleBehindTheGoalCounts) {
  UavEnv env(cruising(50));
  env.reset(hand_made(env.config(), {{Shape::cylinder, 600, 500, 60, 200, 0}}, {500, 500, 50}, {528, 500, 50}));
  EXPECT_EQ(env.step(kCoast).info.outcome, Outcome::success);
}

TEST(UavEnv, StepLimitTruncatesAsStray) {
  EnvConfig c;
  c.max_steps = 5;
  UavEnv env(c);
  env.reset(hand_made(c, {}));
  StepResult r;
  for (int i = 0; i < 4; ++i) {
    r = env.step(kHover);
    ASSERT_FALSE(r.terminated || r.truncated);
  }
  r = env.step(kHover);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.info.outcome, Outcome::stray);
  EXPECT_TRUE(env.episode_over());
}

TEST(UavEnv, FartherThanD0IsATerminalStray) {
  EnvConfig c = cruising(50);
  c.stray_distance = 1020;
  UavEnv env(c);
  env.reset(hand_made(c, {}, {500, 500, 50}, {1500, 500, 50}, kPi));  // facing away, 1000 m out
  const StepResult r = env.step(kCoast);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.info.outcome, Outcome::stray);
  EXPECT_DOUBLE_EQ(r.info.reward.target, c.stray_penalty);
}

TEST(UavEnv, RangeFindersMeasureAnalyticDistances) {
  EnvConfig c;
  UavEnv env(c);
  // A cylinder 100 m ahead (surface 40 m away), a box 70 m to the left (surface 50 m away).
  const ResetResult r = env.reset(hand_made(
      c, {{Shape::cylinder, 600, 500, 60, 200, 0}, {Shape::box, 500, 570, 20, 200, 0}}, {500, 500, 50}));
  EXPECT_NEAR(r.info.ranges[0], 40.0, 1e-9);  // ahead
  EXPECT_NEAR(r.info.ranges[3], 50.0, 1e-9);  // 90 degrees to the left
  EXPECT_DOUBLE_EQ(r.info.ranges[6], 100.0);  // behind: nothing within range
  EXPECT_FLOAT_EQ(r.observation[kFirstRange + 0], 0.4f);
  EXPECT_FLOAT_EQ(r.observation[kFirstRange + 3], 0.5f);
  // Readings turn with the heading: facing +y, the box is ahead.
  const ResetResult turned = env.reset(hand_made(
      c, {{Shape::cylinder, 600, 500, 60, 200, 0}, {Shape::box, 500, 570, 20, 200, 0}}, {500, 500, 50}, {1500, 1500, 50},
      kPi / 2));
  EXPECT_NEAR(turned.info.ranges[0], 50.0, 1e-9);
  EXPECT_NEAR(turned.info.ranges[9], 40.0, 1e-9);  // 270 degrees = to the right
}

TEST(UavEnv, BoundaryIsSeenAsAWall) {
  EnvConfig c;
  UavEnv env(c);
  EXPECT_NEAR(env.reset(hand_made(c, {}, {1770, 500, 50})).info.ranges[0], 30.0, 1e-9);
  c.sense_boundary = false;
  UavEnv blind(c);
  EXPECT_DOUBLE_EQ(blind.reset(hand_made(c, {}, {1770, 500, 50})).info.ranges[0], 100.0);
}

TEST(UavEnv, TargetObservationIsNormalisedAsDocumented) {
  EnvConfig c;
  UavEnv env(c);
  // Goal 300 m east, 400 m north, 30 m higher; heading north.
  const ResetResult r = env.reset(hand_made(c, {}, {500, 500, 50}, {800, 900, 80}, kPi / 2));
  const Observation& o = r.observation;
  EXPECT_FLOAT_EQ(o[kSpeed], 0.0f);
  EXPECT_FLOAT_EQ(o[kHeading], 0.5f);
  EXPECT_FLOAT_EQ(o[kAltitude], float(50.0 / c.ceiling));
  EXPECT_FLOAT_EQ(o[kGoalDistance], float(500.0 / 1800.0));
  EXPECT_FLOAT_EQ(o[kGoalDz], float(30.0 / c.ceiling));
  EXPECT_FLOAT_EQ(o[kGoalBearing], float((std::atan2(400.0, 300.0) - kPi / 2) / kPi));  // to the right
  EXPECT_FLOAT_EQ(o[kGoalElevation], float(std::atan2(30.0, 500.0) / (kPi / 2)));
  EXPECT_NEAR(r.info.distance_to_goal, std::sqrt(500.0 * 500.0 + 900.0), 1e-9);
}

// The goal distance's bound is one no flight reaches: flying straight away from the goal at full
// speed until the episode strays, every observation shows its true distance, the last one too.
TEST(UavEnv, NoFlightReachesTheGoalDistanceBound) {
  EnvConfig c = cruising(EnvConfig{}.max_speed);
  c.stray_distance = 620;
  UavEnv env(c);
  env.reset(hand_made(env.config(), {}, {1000, 1000, 50}, {1500, 1000, 50}, kPi));  // heading away
  const float bound = observation_bounds(c.observation_scales()).high[kGoalDistance];
  StepResult r;
  double horizontal = 0;
  do {
    r = env.step(kCoast);
    horizontal = std::hypot(env.scene().goal.x - env.uav().position.x, env.scene().goal.y - env.uav().position.y);
    EXPECT_EQ(r.observation[kGoalDistance], static_cast<float>(horizontal / c.target_distance_scale));
    EXPECT_LE(r.observation[kGoalDistance], bound);
  } while (!r.terminated && !r.truncated);
  EXPECT_EQ(r.info.outcome, Outcome::stray);
  EXPECT_GT(horizontal, c.stray_distance);  // the stray step itself was observed unclamped
}

// Random flights: every observation component stays in its documented range, the last one of
// each episode (a collision's, say) included.
TEST(UavEnv, ObservationsStayInTheirRangesOnRandomFlights) {
  UavEnv env(EnvConfig::preset("ENV-II"), 5);
  const ObservationBounds bounds = observation_bounds(env.config().observation_scales());
  base::Rng actions(9);
  int ground_collisions = 0;
  for (int episode = 0; episode < 300; ++episode) {
    std::vector<Observation> seen{env.reset().observation};
    StepResult r;
    do {
      // Climb changes biased downwards, so that many flights end on the ground.
      r = env.step({float(actions.uniform(-1, 1)), float(actions.uniform(-1, 1)), float(actions.uniform(-1, 0.5))});
      seen.push_back(r.observation);
    } while (!r.terminated && !r.truncated);
    ground_collisions += r.info.contact == Contact::ground;
    for (const Observation& o : seen)
      for (int i = 0; i < kObservationSize; ++i) {
        ASSERT_GE(o[i], bounds.low[i]) << "entry " << i << ", episode " << episode;
        ASSERT_LE(o[i], bounds.high[i]) << "entry " << i << ", episode " << episode;
      }
  }
  EXPECT_GT(ground_collisions, 10);  // the case that once left the altitude at -1e-17
}

std::vector<Observation> fly(UavEnv& env, uint64_t seed, int episodes) {
  std::vector<Observation> seen;
  base::Rng actions(seed + 100);
  seen.push_back(env.reset(seed).observation);
  for (int e = 0; e < episodes; ++e) {
    if (e > 0) seen.push_back(env.reset().observation);
    StepResult r;
    do {
      r = env.step({float(actions.uniform(-1, 1)), float(actions.uniform(-1, 1)), float(actions.uniform(-1, 1))});
      seen.push_back(r.observation);
    } while (!r.terminated && !r.truncated);
  }
  return seen;
}

TEST(UavEnv, SameSeedSameEpisodesDifferentSeedDifferent) {
  UavEnv a(EnvConfig::preset("ENV-IV")), b(EnvConfig::preset("ENV-IV"));
  EXPECT_EQ(fly(a, 42, 20), fly(b, 42, 20));
  EXPECT_NE(fly(a, 42, 3), fly(b, 43, 3));
}

TEST(UavEnv, RngStateResumesTheSceneStreamExactly) {
  UavEnv a(EnvConfig::preset("ENV-I"), 11);
  for (int i = 0; i < 3; ++i) a.reset();
  const std::string saved = a.rng_state();
  const Scene next = (a.reset(), a.scene());
  UavEnv b(EnvConfig::preset("ENV-I"), 999);
  b.set_rng_state(saved);
  b.reset();
  EXPECT_EQ(b.scene().start.x, next.start.x);
  EXPECT_EQ(b.scene().goal.y, next.goal.y);
  ASSERT_EQ(b.obstacles().size(), next.obstacle_sets[0].obstacles.size());
  EXPECT_EQ(b.obstacles()[5].x, next.obstacle_sets[0].obstacles[5].x);
  EXPECT_THROW(b.set_rng_state("mt19937 1 2 3"), std::runtime_error);
}

std::vector<std::pair<double, double>> footprints(const ObstacleSet& set) {
  std::vector<std::pair<double, double>> xy;
  for (const Obstacle& o : set.obstacles) xy.emplace_back(o.x, o.y);
  return xy;
}

TEST(UavEnv, DynamicSceneRefreshesEveryXfStepsAwayFromUavAndGoal) {
  EnvConfig c = EnvConfig::preset("ENV-IV");
  c.density = 0.8;  // crowded, so a careless refresh would land on the UAV
  for (uint64_t seed = 0; seed < 20; ++seed) {
    UavEnv env(c, seed);
    env.reset();
    StepResult r;
    do {
      r = env.step(kHover);  // hovering at the start: never collides, so every refresh happens
      ASSERT_EQ(r.info.refreshed, r.info.step % 45 == 0 && r.info.step < c.max_steps) << r.info.step;
      if (r.info.refreshed)
        for (const Obstacle& o : env.obstacles()) {
          ASSERT_GE(o.horizontal_clearance(env.uav().position.x, env.uav().position.y), c.refresh_clearance);
          ASSERT_GE(o.horizontal_clearance(env.scene().goal.x, env.scene().goal.y), c.refresh_clearance);
        }
    } while (!r.terminated && !r.truncated);
    EXPECT_EQ(r.info.outcome, Outcome::stray);
    ASSERT_EQ(env.scene().obstacle_sets.size(), 7u);  // the first, then at 45, 90, ..., 270
    EXPECT_EQ(env.scene().obstacle_sets[3].from_step, 135);
    EXPECT_NE(footprints(env.scene().obstacle_sets[1]), footprints(env.scene().obstacle_sets[0]));
  }
}

TEST(UavEnv, StaticSceneNeverRefreshes) {
  UavEnv env(EnvConfig::preset("ENV-I"), 3);
  env.reset();
  StepResult r;
  do r = env.step(kHover);
  while (!r.terminated && !r.truncated);
  EXPECT_EQ(env.scene().obstacle_sets.size(), 1u);
}

TEST(UavEnv, BadConfigIsRejectedAtConstruction) {
  EnvConfig c;
  c.max_speed = -1;
  EXPECT_THROW(UavEnv{c}, std::runtime_error);
}

}  // namespace
}  // namespace sdnav::envs
