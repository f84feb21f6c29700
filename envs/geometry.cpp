// Each intersection is the overlap of parameter intervals: the ray's t inside the footprint
// (a quadratic for a circle, two slabs for a box or a wall) and inside the height slab [0, height], cut to
// [0, max_t]. Boundaries count as inside, so a tangent ray or a ray grazing a top face hits.
#include "envs/geometry.h"

#include <algorithm>
#include <limits>

namespace sdnav::envs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double enter = -kInf, leave = kInf;
  bool empty() const { return enter > leave; }
};

// t where origin + t * dir lies in [low, high] along one axis.
Interval slab(double origin, double dir, double low, double high) {
  if (dir == 0.0) {
    if (origin < low || origin > high) return {kInf, -kInf};
    return {};
  }
  double t0 = (low - origin) / dir, t1 = (high - origin) / dir;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

// t where the horizontal projection of the ray is inside the circle of radius r about the origin;
// (ox, oy) is the ray origin relative to the circle's centre.
Interval disc(double ox, double oy, double dx, double dy, double r) {
  const double a = dx * dx + dy * dy;
  const double c = ox * ox + oy * oy - r * r;
  if (a == 0.0) return c <= 0.0 ? Interval{} : Interval{kInf, -kInf};
  const double b = ox * dx + oy * dy;
  const double d = b * b - a * c;
  if (d < 0.0) return {kInf, -kInf};
  const double root = std::sqrt(d);
  return {(-b - root) / a, (-b + root) / a};
}

Interval intersect(Interval a, Interval b) { return {std::max(a.enter, b.enter), std::min(a.leave, b.leave)}; }

std::optional<double> first_hit(Interval inside, double max_t) {
  inside = intersect(inside, {0.0, max_t});
  if (inside.empty()) return std::nullopt;
  return inside.enter;
}

// The ray's origin and direction in a box's or a wall's own frame (centre at 0, axes along its sides).
void to_box_frame(const Obstacle& box, Vec3& origin, Vec3& dir) {
  const double ox = origin.x - box.x, oy = origin.y - box.y;
  if (box.yaw == 0.0) {
    origin.x = ox;
    origin.y = oy;
    return;
  }
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  origin.x = c * ox + s * oy;
  origin.y = -s * ox + c * oy;
  const double dx = dir.x, dy = dir.y;
  dir.x = c * dx + s * dy;
  dir.y = -s * dx + c * dy;
}

}  // namespace


double Obstacle::horizontal_clearance(double px, double py) const {
  if (shape == Shape::cylinder) return std::hypot(px - x, py - y) - size;
  Vec3 p{px, py, 0}, unused{};
  to_box_frame(*this, p, unused);
  const double qx = std::abs(p.x) - half_x(), qy = std::abs(p.y) - half_y();
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside + std::min(std::max(qx, qy), 0.0);
}

bool Obstacle::contains(Vec3 p) const {
  return p.z >= 0.0 && p.z <= height && horizontal_clearance(p.x, p.y) <= 0.0;
}

Bounds footprint_bounds(const Obstacle& o) {
  double ex = o.size, ey = o.size;
  if (o.shape != Shape::cylinder) {  // a rectangle's corners: |c| hx + |s| hy along x, |s| hx + |c| hy along y
    const double c = std::abs(std::cos(o.yaw)), s = std::abs(std::sin(o.yaw));
    ex = c * o.half_x() + s * o.half_y();
    ey = s * o.half_x() + c * o.half_y();
  }
  const double pad = 1e-9 * (1 + ex + ey);
  return {o.x - ex - pad, o.x + ex + pad, o.y - ey - pad, o.y + ey + pad};
}

std::optional<double> ray_hit(const Obstacle& obstacle, Vec3 origin, Vec3 dir, double max_t) {
  const Interval vertical = slab(origin.z, dir.z, 0.0, obstacle.height);
  if (vertical.empty()) return std::nullopt;
  Interval footprint;
  if (obstacle.shape == Shape::cylinder) {
    footprint = disc(origin.x - obstacle.x, origin.y - obstacle.y, dir.x, dir.y, obstacle.size);
  } else {
    to_box_frame(obstacle, origin, dir);
    footprint = intersect(slab(origin.x, dir.x, -obstacle.half_x(), obstacle.half_x()),
                          slab(origin.y, dir.y, -obstacle.half_y(), obstacle.half_y()));
  }
  return first_hit(intersect(footprint, vertical), max_t);
}

std::optional<double> ray_exit_rectangle(double size_x, double size_y, Vec3 origin, Vec3 dir, double max_t) {
  const Interval inside = intersect(slab(origin.x, dir.x, 0.0, size_x), slab(origin.y, dir.y, 0.0, size_y));
  if (inside.empty() || inside.leave < 0.0 || inside.enter > 0.0) return 0.0;  // already outside
  if (inside.leave > max_t) return std::nullopt;
  return inside.leave;
}

std::optional<double> segment_enters_sphere(Vec3 a, Vec3 b, Vec3 centre, double radius) {
  const Vec3 s = b - a, rel = a - centre;
  const double c = dot(rel, rel) - radius * radius;
  if (c <= 0.0) return 0.0;
  const double len2 = dot(s, s);
  if (len2 == 0.0) return std::nullopt;
  const double half_b = dot(rel, s);
  const double d = half_b * half_b - len2 * c;
  if (d < 0.0) return std::nullopt;
  const double u = (-half_b - std::sqrt(d)) / len2;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  return u;
}

}  // namespace sdnav::envs
