#include "envs/scene_io.h"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "core/base/files.h"
#include "core/base/json_file.h"
#include "core/base/names.h"

namespace sdnav::envs {
namespace {

using nlohmann::json;

constexpr std::string_view kMessagePrefix = "scene.json: ";  // read_scene_json puts the path in it

[[noreturn]] void bad(const std::string& where, const std::string& rule, const json& value) {
  std::string shown = value.dump();
  if (shown.size() > 200) shown = shown.substr(0, 200) + "...";  // one line, even for a huge list
  throw std::runtime_error(std::string(kMessagePrefix) + where + " " + rule + ", got " + shown);
}

const json& member(const json& j, const std::string& where, const char* key) {
  if (!j.is_object()) bad(where, "must be an object", j);
  auto it = j.find(key);
  if (it == j.end()) bad(where, std::string("lacks \"") + key + "\"", j);
  return *it;
}

// A finite number within [lo, hi]: the bounds keep a hand-edited file from asking for a world whose
// grids or loops would take gigabytes or hours.
double number(const json& j, const std::string& where, const char* key, double lo = -kSceneCoordinateLimit,
              double hi = kSceneCoordinateLimit) {
  const json& v = member(j, where, key);
  if (!v.is_number()) bad(where + "." + key, "must be a number", v);
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi)
    bad(where + "." + key, "must be in [" + json(lo).dump() + ", " + json(hi).dump() + "]", v);
  return x;
}

Vec3 point(const json& j, const char* key) {
  const json& v = member(j, "scene", key);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    bad(key, "must be [x, y, z]", v);
  const Vec3 p{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) bad(key, "must hold finite numbers", v);
  return p;
}

// The words of a scene file's "shape".
constexpr base::NameTable<Shape, 3> kShapeNames{
    {{"cylinder", Shape::cylinder}, {"box", Shape::box}, {"wall", Shape::wall}}};

json obstacle_to_json(const Obstacle& o) {
  json j;
  j["shape"] = base::name_of(kShapeNames, o.shape);
  j["x"] = o.x;
  j["y"] = o.y;
  if (o.shape == Shape::wall) {
    j["half_length"] = o.size;
    j["half_width"] = o.half_width;
  } else {
    j[o.shape == Shape::cylinder ? "radius" : "half_size"] = o.size;
  }
  j["height"] = o.height;
  if (o.shape != Shape::cylinder && o.yaw != 0.0) j["yaw"] = o.yaw;
  return j;
}

// A size of the footprint: positive, and within the coordinate limit like every length.
double footprint_size(const json& j, const std::string& where, const char* key) {
  const double size = number(j, where, key);
  if (!(size > 0)) bad(where + "." + key, "must be > 0", j[key]);
  return size;
}

Obstacle obstacle_from_json(const json& j, const std::string& where) {
  Obstacle o;
  const json& shape = member(j, where, "shape");
  const auto named = shape.is_string() ? base::mode_named(kShapeNames, shape.get<std::string>()) : std::nullopt;
  if (!named) bad(where + ".shape", "must be " + base::joined_names(kShapeNames, ", ", " or ", "\""), shape);
  o.shape = *named;
  if (o.shape == Shape::cylinder) {
    o.size = footprint_size(j, where, "radius");
  } else {
    if (o.shape == Shape::box) {
      o.size = footprint_size(j, where, "half_size");
    } else {
      o.size = footprint_size(j, where, "half_length");
      o.half_width = footprint_size(j, where, "half_width");
    }
    if (j.contains("yaw")) o.yaw = number(j, where, "yaw");
  }
  o.x = number(j, where, "x");
  o.y = number(j, where, "y");
  o.height = number(j, where, "height");
  if (!(o.height > 0)) bad(where + ".height", "must be > 0", j["height"]);
  return o;
}

// Start and goal lie in the world's box, [0, size_x] x [0, size_y] x [0, ceiling].
void require_inside(const Scene& s, const Vec3& p, const char* key) {
  if (!(p.x >= 0 && p.x <= s.size_x && p.y >= 0 && p.y <= s.size_y && p.z >= 0 && p.z <= s.ceiling))
    bad(key, "must lie inside the world [0, " + json(s.size_x).dump() + "] x [0, " + json(s.size_y).dump() +
                 "] x [0, " + json(s.ceiling).dump() + "]",
        json{p.x, p.y, p.z});
}

// A task whose start is inside an obstacle ends at step 0, and one whose goal is inside one can
// never succeed: neither is a task, so neither is flown.
void require_clear(const Obstacle& o, const Scene& s, bool first_set, const std::string& where) {
  if (first_set && o.contains(s.start)) bad(where, "must not contain the start", obstacle_to_json(o));
  if (o.contains(s.goal)) bad(where, "must not contain the goal", obstacle_to_json(o));
}

// Set k of `s` (whose world, task and earlier sets are read); `obstacle_count` counts the
// obstacles of every set so far.
ObstacleSet obstacle_set_from_json(const json& j, size_t k, const Scene& s, size_t& obstacle_count) {
  const std::string where = "obstacle_sets[" + std::to_string(k) + "]";
  ObstacleSet set;
  const json& from = member(j, where, "from_step");
  if (!from.is_number_integer() || from.get<std::int64_t>() < 0 || from.get<std::int64_t>() > kSceneStepLimit)
    bad(where + ".from_step", "must be a whole number in [0, " + std::to_string(kSceneStepLimit) + "]", from);
  set.from_step = static_cast<int>(from.get<std::int64_t>());
  const int previous = k == 0 ? -1 : s.obstacle_sets.back().from_step;
  if ((k == 0 && set.from_step != 0) || (k > 0 && set.from_step <= previous))
    bad(where + ".from_step", "must be 0 for the first set and increase", from);
  const json& obstacles = member(j, where, "obstacles");
  if (!obstacles.is_array()) bad(where + ".obstacles", "must be a list", obstacles);
  obstacle_count += obstacles.size();
  if (obstacle_count > kSceneObstacleLimit)
    bad("obstacle_sets", "must hold at most " + std::to_string(kSceneObstacleLimit) + " obstacles in all",
        json(obstacle_count));
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const std::string at = where + ".obstacles[" + std::to_string(i) + "]";
    set.obstacles.push_back(obstacle_from_json(obstacles[i], at));
    require_clear(set.obstacles.back(), s, k == 0, at);
  }
  return set;
}

}  // namespace

json scene_to_json(const Scene& s) {
  json j;
  j["world"] = {{"size_x", s.size_x}, {"size_y", s.size_y}, {"ceiling", s.ceiling}};
  j["range_finder"] = {{"count", s.angles_rad.size()}, {"max_range", s.max_range}, {"angles_rad", s.angles_rad}};
  j["start"] = {s.start.x, s.start.y, s.start.z};
  j["goal"] = {s.goal.x, s.goal.y, s.goal.z};
  j["start_heading_rad"] = s.start_heading;
  json sets = json::array();
  for (const ObstacleSet& set : s.obstacle_sets) {
    json obstacles = json::array();
    for (const Obstacle& o : set.obstacles) obstacles.push_back(obstacle_to_json(o));
    sets.push_back({{"from_step", set.from_step}, {"obstacles", std::move(obstacles)}});
  }
  j["obstacle_sets"] = std::move(sets);
  return j;
}

Scene scene_from_json(const json& j) {
  Scene s;
  const json& world = member(j, "scene", "world");
  s.size_x = number(world, "world", "size_x", 0, kSceneSideLimit);
  s.size_y = number(world, "world", "size_y", 0, kSceneSideLimit);
  s.ceiling = number(world, "world", "ceiling", 0, kSceneHeightLimit);
  if (!(s.size_x > 0 && s.size_y > 0 && s.ceiling > 0)) bad("world", "must have positive sizes and ceiling", world);
  const json& rf = member(j, "scene", "range_finder");
  const json& count = member(rf, "range_finder", "count");
  if (count != static_cast<int>(s.angles_rad.size())) bad("range_finder.count", "must be 12", count);
  s.max_range = number(rf, "range_finder", "max_range", 0, kSceneSideLimit);
  if (!(s.max_range > 0)) bad("range_finder.max_range", "must be > 0", rf["max_range"]);
  const json& angles = member(rf, "range_finder", "angles_rad");
  if (!angles.is_array() || angles.size() != s.angles_rad.size()) bad("range_finder.angles_rad", "must list 12 angles", angles);
  for (size_t i = 0; i < s.angles_rad.size(); ++i) {
    if (!angles[i].is_number() || !std::isfinite(angles[i].get<double>()))
      bad("range_finder.angles_rad", "must list 12 finite numbers", angles);
    s.angles_rad[i] = angles[i].get<double>();
  }
  s.start = point(j, "start");
  s.goal = point(j, "goal");
  require_inside(s, s.start, "start");
  require_inside(s, s.goal, "goal");
  if (j.contains("start_heading_rad")) s.start_heading = number(j, "scene", "start_heading_rad");
  const json& sets = member(j, "scene", "obstacle_sets");
  if (!sets.is_array() || sets.empty()) bad("obstacle_sets", "must be a non-empty list", sets);
  size_t obstacle_count = 0;
  for (size_t k = 0; k < sets.size(); ++k) s.obstacle_sets.push_back(obstacle_set_from_json(sets[k], k, s, obstacle_count));
  return s;
}

void write_scene_json(const std::string& path, const Scene& scene) {
  base::write_file_atomic(path, scene_to_json(scene).dump(1) + "\n");
}

Scene read_scene_json(const std::string& path) {
  json j;
  try {
    // ~8 values per obstacle: a file with too many is refused before its document is built.
    j = base::read_json_file(path, {.max_values = 8 * kSceneObstacleLimit + 1000});
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("scene.json ") + e.what());
  }
  try {
    return scene_from_json(j);
  } catch (const std::exception& e) {
    std::string_view detail = e.what();
    if (detail.starts_with(kMessagePrefix)) detail.remove_prefix(kMessagePrefix.size());
    throw std::runtime_error("scene.json '" + path + "': " + std::string(detail));
  }
}

}  // namespace sdnav::envs
