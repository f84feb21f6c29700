// Closed-form intersections of rays and segments with the world's obstacles: vertical finite
// cylinders, (optionally yawed) square boxes and walls (yawed boxes with a length and a thickness
// of their own), all standing on the ground (z from 0 to height). Distances are along a unit
// direction, so they are metres.
#pragma once

#include <cmath>
#include <optional>

namespace sdnav::envs {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
inline double horizontal_distance(Vec3 a, Vec3 b) { return std::hypot(a.x - b.x, a.y - b.y); }

enum class Shape { cylinder, box, wall };

struct Obstacle {
  Shape shape = Shape::cylinder;
  double x = 0, y = 0;      // centre of the footprint
  double size = 60;         // cylinder: radius; box: half side; wall: half its length (along the yaw)
  double height = 100;      // top; the bottom is the ground z = 0
  double yaw = 0;           // box and wall: rotation of the footprint about z, rad
  double half_width = 0;    // wall only: half its thickness (across the yaw)

  // Half the footprint's extent along its own x (the yaw's direction) and y; a box is square.
  double half_x() const { return size; }
  double half_y() const { return shape == Shape::wall ? half_width : size; }
  // Radius of the smallest vertical cylinder around the obstacle (for the spatial index).
  double footprint_radius() const {
    if (shape == Shape::cylinder) return size;
    return shape == Shape::box ? size * 1.4142135623730951 : std::hypot(size, half_width);
  }
  // Horizontal distance from (px, py) to the footprint's surface; negative inside.
  double horizontal_clearance(double px, double py) const;
  bool contains(Vec3 p) const;
};

// The axis-aligned box [x_min, x_max] x [y_min, y_max] around an obstacle's footprint, padded by a
// hair so that rounding never shaves a grazing contact off.
struct Bounds {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};
Bounds footprint_bounds(const Obstacle& obstacle);

// Distance t in [0, max_t] along the ray origin + t * dir (dir of unit length) to the first point
// of the obstacle, or nothing. An origin inside the obstacle gives 0.
std::optional<double> ray_hit(const Obstacle& obstacle, Vec3 origin, Vec3 dir, double max_t);

// The same against the inside of an axis-aligned rectangle [0, size_x] x [0, size_y] (the world's
// boundary walls, infinitely tall): distance to where the ray leaves it, if within max_t.
std::optional<double> ray_exit_rectangle(double size_x, double size_y, Vec3 origin, Vec3 dir,
                                         double max_t);

// Fraction s in [0, 1] of the segment a -> b at which it first comes within `radius` of `centre`.
std::optional<double> segment_enters_sphere(Vec3 a, Vec3 b, Vec3 centre, double radius);

}  // namespace sdnav::envs
