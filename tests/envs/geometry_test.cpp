// Analytic ray cases: every expected distance is worked out by hand from the geometry.
#include "envs/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sdnav::envs {
namespace {

Obstacle cylinder(double x, double y, double r, double h) { return {Shape::cylinder, x, y, r, h, 0.0}; }
Obstacle box(double x, double y, double half, double h, double yaw = 0.0) { return {Shape::box, x, y, half, h, yaw}; }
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
