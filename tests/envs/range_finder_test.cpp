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
    const bool box = rng.uniform() < 0.5;
    const Obstacle o{box ? Shape::box : Shape::cylinder, rng.uniform(0, 300), rng.uniform(0, 300), rng.uniform(5, 60),
                     rng.uniform(30, 240), box && rng.uniform() < 0.5 ? rng.uniform(0, 1.5) : 0.0};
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

TEST(RangeFinder, InsideGivesZeroAndBelowTheTopOnly) {
  std::array<double, kRangeFinderCount> c{}, s{};
  even_angles(c, s);
  const RayFan fan = RayFan::rotated(c, s, 1, 0);
  Ranges r;
  r.fill(100);
  cast_fan({Shape::cylinder, 0, 0, 10, 50, 0}, {1, 1, 20}, fan, r);
  for (double v : r) EXPECT_EQ(v, 0.0);
  r.fill(100);
  cast_fan({Shape::box, 0, 0, 10, 50, 0}, {30, 0, 51}, fan, r);  // above the top: unseen
  for (double v : r) EXPECT_EQ(v, 100.0);
}

}  // namespace
}  // namespace sdnav::envs
