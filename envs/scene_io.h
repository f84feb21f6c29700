// scene.json: the world, the range finders, the task and the obstacle sets of one episode, exactly
// as docs/evaluation.md lists it, plus "start_heading_rad" (optional when read; 0 if absent) so that a saved
// task replays exactly. Numbers are written with round-trip precision.
//   {"world": {"size_x", "size_y", "ceiling"},
//    "range_finder": {"count", "max_range", "angles_rad": [...]},
//    "start": [x, y, z], "goal": [x, y, z], "start_heading_rad": θ,
//    "obstacle_sets": [{"from_step": 0, "obstacles": [{"shape": "cylinder" | "box" | "wall", "x", "y",
//                       "radius" | "half_size" | "half_length" + "half_width", "height", "yaw"?}]}, ...]}
// A box's or a wall's "yaw" is written when it is not 0 and read as 0 when absent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "envs/scene.h"

namespace sdnav::envs {

// What a scene file may ask for. Generous beside any world the presets' generator makes (the
// largest, x_a = 100 at density 1, is 18 km wide with 10,000 obstacles per set), but small enough
// that a hand-edited or damaged file cannot make the reader or the world's grids allocate gigabytes.
inline constexpr double kSceneSideLimit = 100e3;         // m, world size_x / size_y and range finders
inline constexpr double kSceneHeightLimit = 10e3;        // m, ceiling
inline constexpr double kSceneCoordinateLimit = 1e6;     // m, any other coordinate or size
inline constexpr std::size_t kSceneObstacleLimit = 500000;  // over all obstacle sets
inline constexpr std::int64_t kSceneStepLimit = 100000000;  // a set's from_step

nlohmann::json scene_to_json(const Scene& scene);
// Throws naming the offending key and value (missing keys, wrong types, a box with "radius", a size
// that is not > 0, a number beyond the limits above, a start or goal outside the world or inside an obstacle, from_steps that
// do not start at 0 and increase, ...).
Scene scene_from_json(const nlohmann::json& j);

void write_scene_json(const std::string& path, const Scene& scene);  // atomic
Scene read_scene_json(const std::string& path);

}  // namespace sdnav::envs
