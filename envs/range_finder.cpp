#include "envs/range_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sdnav::envs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void cast_fan_cylinder(double qx, double qy, double r, const RayFan& fan, Ranges& ranges) {
  const double c = qx * qx + qy * qy - r * r;
  if (c <= 0.0) {  // on or inside the surface
    ranges.fill(0.0);
    return;
  }
  for (int i = 0; i < kRangeFinderCount; ++i) {
    const double b = qx * fan.dx[i] + qy * fan.dy[i];
    if (b >= 0.0) continue;  // pointing away: both roots behind the origin
    const double disc = b * b - c;
    if (disc < 0.0) continue;
    const double t = -b - std::sqrt(disc);
    if (t < ranges[i]) ranges[i] = t;
  }
}

// Entry/exit parameters of one slab |q + t d| <= s; false if the ray misses it.
inline bool slab(double q, double d, double s, double& enter, double& leave) {
  if (d == 0.0) {
    enter = -kInf;
    leave = kInf;
    return q >= -s && q <= s;
  }
  const double inv = 1.0 / d;
  double t0 = (-s - q) * inv, t1 = (s - q) * inv;
  if (t0 > t1) std::swap(t0, t1);
  enter = t0;
  leave = t1;
  return true;
}

// A box or a wall: a rectangle of half sides half_x() x half_y() in its own frame.
void cast_fan_rectangle(const Obstacle& o, double qx, double qy, const RayFan& fan, Ranges& ranges) {
  double c = 1.0, s = 0.0;
  if (o.yaw != 0.0) {  // work in the rectangle's frame
    c = std::cos(o.yaw);
    s = std::sin(o.yaw);
    const double x = c * qx + s * qy, y = -s * qx + c * qy;
    qx = x;
    qy = y;
  }
  const double hx = o.half_x(), hy = o.half_y();
  if (std::abs(qx) <= hx && std::abs(qy) <= hy) {
    ranges.fill(0.0);
    return;
  }
  for (int i = 0; i < kRangeFinderCount; ++i) {
    const double dx = c * fan.dx[i] + s * fan.dy[i], dy = -s * fan.dx[i] + c * fan.dy[i];
    double ex, lx, ey, ly;
    if (!slab(qx, dx, hx, ex, lx) || !slab(qy, dy, hy, ey, ly)) continue;
    const double enter = std::max(ex, ey), leave = std::min(lx, ly);
    if (enter <= leave && enter >= 0.0 && enter < ranges[i]) ranges[i] = enter;
  }
}

}  // namespace

RayFan RayFan::rotated(const std::array<double, kRangeFinderCount>& angle_cos,
                       const std::array<double, kRangeFinderCount>& angle_sin, double hc, double hs) {
  RayFan fan;
  for (int i = 0; i < kRangeFinderCount; ++i) {
    fan.dx[i] = hc * angle_cos[i] - hs * angle_sin[i];
    fan.dy[i] = hs * angle_cos[i] + hc * angle_sin[i];
  }
  return fan;
}

void cast_fan(const Obstacle& o, Vec3 p, const RayFan& fan, Ranges& ranges) {
  if (p.z > o.height || p.z < 0.0) return;
  const double qx = p.x - o.x, qy = p.y - o.y;
  if (o.shape == Shape::cylinder)
    cast_fan_cylinder(qx, qy, o.size, fan, ranges);
  else
    cast_fan_rectangle(o, qx, qy, fan, ranges);
}

void cast_fan_to_walls(double size_x, double size_y, Vec3 p, const RayFan& fan, Ranges& ranges) {
  if (p.x < 0.0 || p.y < 0.0 || p.x > size_x || p.y > size_y) {  // outside: touching already
    ranges.fill(0.0);
    return;
  }
  for (int i = 0; i < kRangeFinderCount; ++i) {
    const double dx = fan.dx[i], dy = fan.dy[i];
    const double tx = dx > 0.0 ? (size_x - p.x) / dx : dx < 0.0 ? -p.x / dx : kInf;
    const double ty = dy > 0.0 ? (size_y - p.y) / dy : dy < 0.0 ? -p.y / dy : kInf;
    const double t = std::min(tx, ty);
    if (t < ranges[i]) ranges[i] = t;
  }
}

}  // namespace sdnav::envs
