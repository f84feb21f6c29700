// scene.json: the world, the range finders, the task and the obstacle sets of one episode, exactly
// as issue 3 specifies, plus "start_heading_rad" (optional when read; 0 if absent) so that a saved
// task replays exactly. Numbers are written with round-trip precision.
//   {"world": {"size_x", "size_y", "ceiling"},
//    "range_finder": {"count", "max_range", "angles_rad": [...]},
//    "start": [x, y, z], "goal": [x, y, z], "start_heading_rad": θ,
//    "obstacle_sets": [{"from_step": 0, "obstacles": [{"shape": "cylinder" | "box", "x", "y",
//                       "radius" | "half_size", "height", "yaw"?}]}, ...]}
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "envs/scene.h"

namespace sdnav::envs {

nlohmann::json scene_to_json(const Scene& scene);
// Throws naming the offending key and value (missing keys, wrong types, a box with "radius", ...).
Scene scene_from_json(const nlohmann::json& j);

void write_scene_json(const std::string& path, const Scene& scene);  // atomic
Scene read_scene_json(const std::string& path);

}  // namespace sdnav::envs
