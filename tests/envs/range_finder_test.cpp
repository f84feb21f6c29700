// The range finders' fast path must agree with the general ray intersections it replaces.
#include "envs/range_finder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/rng.h"

namespace sdnav::envs {
namespace {

std::array<double, kRangeFinderCount> even_angles(std::array<double, kRangeFinderCount>& c,
                                                   std::array<double, kRangeFinderCount>& s) {
  std::array<double, kRangeFinderCount> a{};
  for (int i = 0; i < kRangeFinderCount; ++i) {
    a[i] = 2 * std::numbers::pi * i / kRangeFinderCount;
    c[i] = std::cos(a[i]);
    s[i] = std::sin(a[i]);
  }
  return a;
}

TEST(RangeFinder, FanAgreesWithRayHitOnRandomObstacles) {
  std::array<double, kRangeFinderCount> c{}, s{};
  const auto angles = even_angles(c, s);
  base::Rng rng(31);
  int hits = 0;
  for (int n = 0; n < 20000; ++n) {
    const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const RayFan fan = RayFan::rotated(c, s, std::cos(heading), std::sin(heading));
    const Vec3 p{rng.uniform(0, 300), rng.uniform(0, 300), rng.uniform(1, 150)};
    const double kind = rng.uniform();
    const Shape shape = kind < 1.0 / 3 ? Shape::cylinder : kind < 2.0 / 3 ? Shape::box : Shape::wall;
    const Obstacle o{shape, rng.uniform(0, 300), rng.uniform(0, 300), rng.uniform(5, 60), rng.uniform(30, 240),
                     shape != Shape::cylinder && rng.uniform() < 0.5 ? rng.uniform(0, 3.2) : 0.0,
                     shape == Shape::wall ? rng.uniform(0.5, 20) : 0.0};
    Ranges fast;
    fast.fill(100.0);
    cast_fan(o, p, fan, fast);
    for (int i = 0; i < kRangeFinderCount; ++i) {
      const double a = heading + angles[i];
      const auto t = ray_hit(o, p, {std::cos(a), std::sin(a), 0.0}, 100.0);
      const double general = t ? *t : 100.0;
      ASSERT_NEAR(fast[i], general, 1e-7) << "case " << n << " ray " << i;
      hits += general < 100.0;
    }
  }
  EXPECT_GT(hits, 10000);  // the cases do exercise hits, not only misses
}

TEST(RangeFinder, WallsAgreeWithRectangleExit) {
  std::array<double, kRangeFinderCount> c{}, s{};
  const auto angles = even_angles(c, s);
  base::Rng rng(5);
  for (int n = 0; n < 5000; ++n) {
    const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const RayFan fan = RayFan::rotated(c, s, std::cos(heading), std::sin(heading));
    const Vec3 p{rng.uniform(0, 400), rng.uniform(0, 300), 50};
    Ranges fast;
    fast.fill(100.0);
    cast_fan_to_walls(400, 300, p, fan, fast);
    for (int i = 0; i < kRangeFinderCount; ++i) {
      const double a = heading + angles[i];
      const auto t = ray_exit_rectangle(400, 300, p, {std::cos(a), std::sin(a), 0.0}, 100.0);
      ASSERT_NEAR(fast[i], t ? *t : 100.0, 1e-7);
    }
  }
}

// The even fan of a UAV heading along +x.
RayFan fan_along_x() {
  std::array<double, kRangeFinderCount> c{}, s{};
  even_angles(c, s);
  return RayFan::rotated(c, s, 1, 0);
}

TEST(RangeFinder, InsideGivesZeroAndBelowTheTopOnly) {
  const RayFan fan = fan_along_x();
  Ranges r;
  r.fill(100);
  cast_fan({Shape::cylinder, 0, 0, 10, 50, 0}, {1, 1, 20}, fan, r);
  for (double v : r) EXPECT_EQ(v, 0.0);
  r.fill(100);
  cast_fan({Shape::box, 0, 0, 10, 50, 0}, {30, 0, 51}, fan, r);  // above the top: unseen
  for (double v : r) EXPECT_EQ(v, 100.0);
  r.fill(100);
  cast_fan({Shape::wall, 0, 0, 300, 50, 0, 2}, {250, 1, 20}, fan, r);  // inside a thin wall's far end
  for (double v : r) EXPECT_EQ(v, 0.0);
}

TEST(RangeFinder, AWallIsSeenAlongItsLengthNotOnlyNearItsCentre) {
  const RayFan fan = fan_along_x();
  Ranges r;
  r.fill(100);
  // A 1 km wall along x at y = 60 (40 m thick), 450 m from its centre along its length.
  cast_fan({Shape::wall, 0, 60, 500, 200, 0, 20}, {450, 0, 20}, fan, r);
  EXPECT_NEAR(r[3], 40.0, 1e-9);                    // straight up (90 degrees)
  EXPECT_NEAR(r[2], 40.0 / std::sin(std::numbers::pi / 3), 1e-9);  // 60 degrees
  EXPECT_DOUBLE_EQ(r[0], 100.0);                    // along it: nothing
}

}  // namespace
}  // namespace sdnav::envs
