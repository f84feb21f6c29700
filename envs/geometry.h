// Closed-form intersections of rays and segments with the world's obstacles: vertical finite
// cylinders and (optionally yawed) boxes standing on the ground (z from 0 to height).
// Distances are along a unit direction, so they are metres.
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

enum class Shape { cylinder, box };

struct Obstacle {
  Shape shape = Shape::cylinder;
  double x = 0, y = 0;      // centre of the footprint
  double size = 60;         // cylinder: radius; box: half side
  double height = 100;      // top; the bottom is the ground z = 0
  double yaw = 0;           // box only: rotation of its footprint about z, rad

  // Radius of the smallest vertical cylinder around the obstacle (for the spatial index).
  double footprint_radius() const { return shape == Shape::cylinder ? size : size * 1.4142135623730951; }
  // Horizontal distance from (px, py) to the footprint's surface; negative inside.
  double horizontal_clearance(double px, double py) const;
  bool contains(Vec3 p) const;
};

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
