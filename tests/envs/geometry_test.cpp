// Analytic ray cases: every expected distance is worked out by hand from the geometry; the walls
// are also checked against brute-force sampling of points along rays and over their footprints.
#include "envs/geometry.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "core/base/rng.h"

namespace sdnav::envs {
namespace {

Obstacle cylinder(double x, double y, double r, double h) { return {Shape::cylinder, x, y, r, h, 0.0}; }
Obstacle box(double x, double y, double half, double h, double yaw = 0.0) { return {Shape::box, x, y, half, h, yaw}; }
Obstacle wall(double x, double y, double half_length, double half_width, double h, double yaw = 0.0) {
  return {Shape::wall, x, y, half_length, h, yaw, half_width};
}
Vec3 unit(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

TEST(RayCylinder, HitFromOutsideIsDistanceToTheSurface) {
  const auto t = ray_hit(cylinder(100, 0, 10, 50), {0, 0, 20}, {1, 0, 0}, 1000);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 90.0);
}

TEST(RayCylinder, OffCentreChordIsTheNearRoot) {
  // Ray along y = 6 hits the circle x^2 + 6^2 = 10^2 (about x = 100) at x = 92.
  const auto t = ray_hit(cylinder(100, 0, 10, 50), {0, 6, 20}, {1, 0, 0}, 1000);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 92.0, 1e-12);
}

TEST(RayCylinder, OriginInsideGivesZero) {
  const auto t = ray_hit(cylinder(0, 0, 10, 50), {3, 4, 10}, {1, 0, 0}, 100);
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 0.0);
}

TEST(RayCylinder, PassingAboveTheTopMisses) {
  EXPECT_FALSE(ray_hit(cylinder(100, 0, 10, 50), {0, 0, 50.5}, {1, 0, 0}, 1000));
}

TEST(RayCylinder, DescendingRayEntersThroughTheTop) {
  // From (100, 0, 60) straight down: the top disc at z = 50 is 10 away.
  const auto t = ray_hit(cylinder(100, 0, 10, 50), {100, 0, 60}, {0, 0, -1}, 1000);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 10.0);
  // Slanted: from (70, 0, 80) along (1, 0, -1)/sqrt2 reaches z = 50 at x = 100 (inside the top),
  // before it could reach the side at x = 90 (where z = 60, above the top).
  const auto s = ray_hit(cylinder(100, 0, 10, 50), {70, 0, 80}, unit(1, 0, -1), 1000);
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, 30.0 * std::sqrt(2.0), 1e-9);
}

TEST(RayCylinder, TangentRayTouches) {
  const auto t = ray_hit(cylinder(100, 10, 10, 50), {0, 0, 20}, {1, 0, 0}, 1000);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 100.0, 1e-9);
  EXPECT_FALSE(ray_hit(cylinder(100, 10.001, 10, 50), {0, 0, 20}, {1, 0, 0}, 1000));
}

TEST(RayCylinder, PointingAwayOrBeyondRangeMisses) {
  EXPECT_FALSE(ray_hit(cylinder(100, 0, 10, 50), {0, 0, 20}, {-1, 0, 0}, 1000));
  EXPECT_FALSE(ray_hit(cylinder(100, 0, 10, 50), {0, 0, 20}, {1, 0, 0}, 89.9));
  EXPECT_TRUE(ray_hit(cylinder(100, 0, 10, 50), {0, 0, 20}, {1, 0, 0}, 90.0));
}

TEST(RayCylinder, UnderTheGroundMisses) {
  EXPECT_FALSE(ray_hit(cylinder(100, 0, 10, 50), {0, 0, -1}, {1, 0, 0}, 1000));
}

TEST(RayBox, FaceHit) {
  const auto t = ray_hit(box(100, 0, 10, 50), {0, 3, 20}, {1, 0, 0}, 1000);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 90.0);
  const auto u = ray_hit(box(0, 100, 10, 50), {2, 0, 20}, {0, 1, 0}, 1000);
  ASSERT_TRUE(u);
  EXPECT_DOUBLE_EQ(*u, 90.0);
}

TEST(RayBox, CornerHitAlongTheDiagonal) {
  // The corner (90, 90) of the box centred at (100, 100) is 90 sqrt2 away along the diagonal.
  const auto t = ray_hit(box(100, 100, 10, 50), {0, 0, 20}, unit(1, 1, 0), 1000);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 90.0 * std::sqrt(2.0), 1e-9);
}

TEST(RayBox, GrazingAnEdgeTouchesAndJustOutsideMisses) {
  EXPECT_TRUE(ray_hit(box(100, 0, 10, 50), {0, 10, 20}, {1, 0, 0}, 1000));
  EXPECT_FALSE(ray_hit(box(100, 0, 10, 50), {0, 10.001, 20}, {1, 0, 0}, 1000));
}

TEST(RayBox, YawedBoxPresentsItsCorner) {
  // A box of half side 10 yawed by 45 degrees has a corner 10 sqrt2 from its centre on the x axis.
  const auto t = ray_hit(box(100, 0, 10, 50, std::numbers::pi / 4), {0, 0, 20}, {1, 0, 0}, 1000);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 100.0 - 10.0 * std::sqrt(2.0), 1e-9);
  // The same ray 12 m to the side misses the axis-aligned box but hits the yawed one
  // (its footprint reaches |y| <= 10 sqrt2 - |x - 100| there).
  EXPECT_FALSE(ray_hit(box(100, 0, 10, 50), {0, 12, 20}, {1, 0, 0}, 1000));
  const auto y = ray_hit(box(100, 0, 10, 50, std::numbers::pi / 4), {0, 12, 20}, {1, 0, 0}, 1000);
  ASSERT_TRUE(y);
  EXPECT_NEAR(*y, 100.0 - (10.0 * std::sqrt(2.0) - 12.0), 1e-9);
}

TEST(RayBox, OriginInsideAndAboveTheTop) {
  const auto t = ray_hit(box(0, 0, 10, 50), {1, 1, 1}, {1, 0, 0}, 100);
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 0.0);
  EXPECT_FALSE(ray_hit(box(100, 0, 10, 50), {0, 0, 51}, {1, 0, 0}, 1000));
}

TEST(Clearance, CylinderAndBoxDistances) {
  EXPECT_DOUBLE_EQ(cylinder(0, 0, 10, 50).horizontal_clearance(30, 40), 40.0);
  EXPECT_DOUBLE_EQ(box(0, 0, 10, 50).horizontal_clearance(25, 0), 15.0);
  EXPECT_NEAR(box(0, 0, 10, 50).horizontal_clearance(13, 14), 5.0, 1e-12);  // to the corner (10, 10)
  EXPECT_DOUBLE_EQ(box(0, 0, 10, 50).horizontal_clearance(2, 0), -8.0);
  EXPECT_TRUE(box(0, 0, 10, 50).contains({2, 0, 49}));
  EXPECT_FALSE(box(0, 0, 10, 50).contains({2, 0, 51}));
}

TEST(RayWall, FaceEndAndYawedHits) {
  // A wall 200 m long (x in [400, 600]) and 10 m thick (y in [-5, 5]).
  const Obstacle w = wall(500, 0, 100, 5, 200);
  EXPECT_DOUBLE_EQ(*ray_hit(w, {500, -100, 50}, {0, 1, 0}, 1000), 95.0);  // onto its long face
  EXPECT_DOUBLE_EQ(*ray_hit(w, {0, 3, 50}, {1, 0, 0}, 1000), 400.0);      // onto its end
  EXPECT_FALSE(ray_hit(w, {0, 6, 50}, {1, 0, 0}, 1000));                  // past its side
  EXPECT_FALSE(ray_hit(w, {500, -100, 201}, {0, 1, 0}, 1000));            // over its top
  // Turned by 90 degrees it stands along y: x in [495, 505], y in [-100, 100].
  const Obstacle turned = wall(500, 0, 100, 5, 200, std::numbers::pi / 2);
  EXPECT_NEAR(*ray_hit(turned, {0, 90, 50}, {1, 0, 0}, 1000), 495.0, 1e-9);
  EXPECT_FALSE(ray_hit(turned, {0, 101, 50}, {1, 0, 0}, 1000));
  const auto inside = ray_hit(w, {550, 4, 10}, {0, 1, 0}, 1000);
  ASSERT_TRUE(inside);
  EXPECT_EQ(*inside, 0.0);
}

TEST(ClearanceWall, DistancesToItsFacesAndEnds) {
  const Obstacle w = wall(0, 0, 100, 5, 200, std::numbers::pi / 2);  // along y
  EXPECT_DOUBLE_EQ(w.horizontal_clearance(25, 30), 20.0);
  EXPECT_NEAR(w.horizontal_clearance(0, 130), 30.0, 1e-9);
  EXPECT_NEAR(w.horizontal_clearance(8, 104), 5.0, 1e-9);  // to the corner (5, 100)
  EXPECT_NEAR(w.horizontal_clearance(1, 0), -4.0, 1e-9);
  EXPECT_NEAR(w.footprint_radius(), std::hypot(100.0, 5.0), 1e-12);
  EXPECT_TRUE(w.contains({-4, 99, 199}));
  EXPECT_FALSE(w.contains({-4, 101, 199}));
}

Obstacle random_wall(base::Rng& rng) {
  return wall(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(5, 500), rng.uniform(0.5, 30),
              rng.uniform(20, 250), rng.uniform(-4, 4));
}

// Inside the rectangle, worked out in the wall's own frame without the code under test.
bool inside_footprint(const Obstacle& w, double px, double py) {
  const double dx = px - w.x, dy = py - w.y;
  const double u = dx * std::cos(w.yaw) + dy * std::sin(w.yaw), v = -dx * std::sin(w.yaw) + dy * std::cos(w.yaw);
  return std::abs(u) <= w.size && std::abs(v) <= w.half_width;
}

TEST(ClearanceWall, AgreesWithSampledFootprints) {
  base::Rng rng(41);
  for (int n = 0; n < 300; ++n) {
    const Obstacle w = random_wall(rng);
    // The footprint's outline, sampled every 0.05 m along its four sides.
    std::vector<std::array<double, 2>> outline;
    const double c = std::cos(w.yaw), s = std::sin(w.yaw);
    for (const auto& [u0, v0, u1, v1] : {std::array{-1.0, -1.0, 1.0, -1.0}, std::array{1.0, -1.0, 1.0, 1.0},
                                         std::array{1.0, 1.0, -1.0, 1.0}, std::array{-1.0, 1.0, -1.0, -1.0}}) {
      const double length = std::hypot((u1 - u0) * w.size, (v1 - v0) * w.half_width);
      const int samples = static_cast<int>(length / 0.05) + 1;
      for (int k = 0; k <= samples; ++k) {
        const double f = double(k) / samples;
        const double u = (u0 + f * (u1 - u0)) * w.size, v = (v0 + f * (v1 - v0)) * w.half_width;
        outline.push_back({w.x + c * u - s * v, w.y + s * u + c * v});
      }
    }
    for (int q = 0; q < 20; ++q) {
      const double px = w.x + rng.uniform(-600, 600), py = w.y + rng.uniform(-600, 600);
      double nearest = 1e300;
      for (const auto& p : outline) nearest = std::min(nearest, std::hypot(p[0] - px, p[1] - py));
      const bool inside = inside_footprint(w, px, py);
      const double clearance = w.horizontal_clearance(px, py);
      ASSERT_EQ(clearance <= 0, inside) << "wall " << n << " point " << q;
      ASSERT_NEAR(std::abs(clearance), nearest, 0.05) << "wall " << n << " point " << q;
      ASSERT_EQ(w.contains({px, py, w.height / 2}), inside);
    }
  }
}

// The first point of the ray inside the wall, found by stepping along it every `step` metres.
std::optional<double> marched_hit(const Obstacle& w, Vec3 origin, Vec3 dir, double max_t, double step) {
  for (double t = 0; t <= max_t; t += step)
    if (w.contains(origin + t * dir)) return t;
  return std::nullopt;
}

TEST(RayWall, AgreesWithMarchingAlongTheRay) {
  base::Rng rng(43);
  int hits = 0;
  for (int n = 0; n < 2000; ++n) {
    const Obstacle w = random_wall(rng);
    const Vec3 origin{rng.uniform(-400, 400), rng.uniform(-400, 400), rng.uniform(0, 260)};
    // Aimed near the wall's centre, so that about half the rays hit it.
    const double azimuth = std::atan2(w.y - origin.y, w.x - origin.x) + rng.uniform(-0.3, 0.3);
    const double climb = rng.uniform(-0.4, 0.4);
    const Vec3 dir{std::cos(climb) * std::cos(azimuth), std::cos(climb) * std::sin(azimuth), std::sin(climb)};
    constexpr double kStep = 0.02;
    const auto exact = ray_hit(w, origin, dir, 800);
    const auto marched = marched_hit(w, origin, dir, 800, kStep);
    if (marched) {
      ASSERT_TRUE(exact) << "case " << n << ": marching found the wall at " << *marched;
      ASSERT_LE(*exact, *marched + 1e-9) << "case " << n;
      ASSERT_GT(*exact, *marched - kStep - 1e-9) << "case " << n;
      ++hits;
    } else if (exact) {
      // A hit the steps jumped over (a chord shorter than a step, past a corner or an edge): the
      // point it names lies on the wall.
      const Vec3 p = origin + *exact * dir;
      ASSERT_LT(w.horizontal_clearance(p.x, p.y), 1e-6) << "case " << n;
      ASSERT_TRUE(p.z > -1e-6 && p.z < w.height + 1e-6) << "case " << n;
    }
  }
  EXPECT_GT(hits, 500);  // the cases do exercise hits, not only misses
}

TEST(Rectangle, ExitDistanceFromInside) {
  const auto t = ray_exit_rectangle(100, 200, {10, 50, 5}, {-1, 0, 0}, 1000);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 10.0);
  EXPECT_FALSE(ray_exit_rectangle(100, 200, {10, 50, 5}, {-1, 0, 0}, 9.0));
  const auto corner = ray_exit_rectangle(100, 100, {50, 50, 5}, unit(1, 1, 0), 1000);
  ASSERT_TRUE(corner);
  EXPECT_NEAR(*corner, 50.0 * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(*ray_exit_rectangle(100, 100, {150, 50, 5}, {1, 0, 0}, 1000), 0.0);  // already outside
}

TEST(Sphere, SegmentEntryFraction) {
  const auto u = segment_enters_sphere({0, 0, 0}, {100, 0, 0}, {50, 0, 0}, 10);
  ASSERT_TRUE(u);
  EXPECT_DOUBLE_EQ(*u, 0.4);
  EXPECT_FALSE(segment_enters_sphere({0, 0, 0}, {30, 0, 0}, {50, 0, 0}, 10));
  EXPECT_FALSE(segment_enters_sphere({0, 20, 0}, {100, 20, 0}, {50, 0, 0}, 10));
  EXPECT_EQ(*segment_enters_sphere({45, 0, 0}, {100, 0, 0}, {50, 0, 0}, 10), 0.0);
}

}  // namespace
}  // namespace sdnav::envs
