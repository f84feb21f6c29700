// How a scene's static obstacles are laid out, by the word of `env.layout`: "grid", the paper's
// (§IV-A: obstacles in the cells of a grid, tasks anywhere), and "walls" (envs/wall_layout.h:
// wall structures with the grid's obstacles between them, tasks at the structures' sites). A
// layout is one file that defines its field and a LayoutKind, and one registration: a line of
// builtin_layouts() (envs/layouts.cpp) for the library's own, or a LayoutRegistration object in
// its own file for one linked into a program (tests/tools/toy_layout.cpp is one).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/rng.h"
#include "envs/env_config.h"
#include "envs/free_space.h"
#include "envs/geometry.h"
#include "envs/wall_layout.h"

namespace sdnav::envs {

// One static obstacle field and what its tasks are drawn from: anywhere (no sites), or at its
// sites, where a path joins start and goal (free_space finds it).
struct Field {
  std::vector<Obstacle> obstacles;
  std::vector<TaskSite> sites;
  std::optional<FreeSpace> free_space;
};

struct LayoutKind {
  std::string name;  // the word of env.layout
  // The field of one scene, drawn from `rng`; throws when the settings leave no room for it.
  std::function<Field(const EnvConfig&, base::Rng&)> generate;
  // The most obstacles a field holds besides the grid's round(density * cells), which a dynamic
  // world's refreshes keep: EnvConfig::validate bounds an episode's obstacles with it.
  std::function<double(const EnvConfig&)> fixed_obstacle_bound;
  // The layout's own rules between settings, for EnvConfig::validate (empty: none).
  std::function<void(const EnvConfig&)> validate;
};

// The library's own: grid, walls.
std::vector<LayoutKind> builtin_layouts();

// Adds a layout after the built-in ones; throws naming it when the name is taken or empty.
void register_layout(LayoutKind layout);
// The entry of `name`, or nullptr.
const LayoutKind* find_layout(std::string_view name);
// The entry of `name`; throws listing the known ones when there is none.
const LayoutKind& layout_named(std::string_view name);
// "grid, walls": for messages that list what is known.
std::string layout_choices();

// Registers a layout when a program starts: one object at namespace scope in the file that defines it.
struct LayoutRegistration {
  explicit LayoutRegistration(LayoutKind layout) { register_layout(std::move(layout)); }
};

}  // namespace sdnav::envs
