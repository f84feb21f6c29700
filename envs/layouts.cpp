#include "envs/layouts.h"

#include <stdexcept>

#include "core/base/number_text.h"
#include "core/base/registry.h"
#include "envs/scene_generator.h"

namespace sdnav::envs {
namespace {

Field grid_field(const EnvConfig& config, base::Rng& rng) {
  Field field;
  field.obstacles = generate_obstacles(config, rng);
  return field;
}

// The structures first, then the grid's obstacles between them, keeping walls.street_width.
Field walls_field(const EnvConfig& config, base::Rng& rng) {
  WallStructures structures = generate_wall_structures(config, rng);
  if (structures.sites.empty())
    throw std::runtime_error("no wall structure fits in a " + base::short_text(config.world_side()) +
                             " m world with these env.walls settings (size, street_width)");
  Field field;
  field.obstacles = std::move(structures.walls);
  const std::vector<Obstacle> between = generate_obstacles(config, rng, {}, field.obstacles);
  field.obstacles.insert(field.obstacles.end(), between.begin(), between.end());
  field.sites = std::move(structures.sites);
  field.free_space.emplace(field.obstacles, config.world_side(), config.world_side(), config.walls.path_cell);
  return field;
}

base::Registry<LayoutKind>& registry() { return base::program_registry(builtin_layouts, "layout"); }

}  // namespace

std::vector<LayoutKind> builtin_layouts() {
  return {
      {"grid", grid_field, [](const EnvConfig&) { return 0.0; }, {}},
      {"walls", walls_field, wall_count_bound, validate_wall_settings},
  };
}

void register_layout(LayoutKind layout) {
  if (!layout.generate || !layout.fixed_obstacle_bound)
    throw std::invalid_argument("layout '" + layout.name + "' needs a field and an obstacle bound");
  registry().add(std::move(layout));
}

const LayoutKind* find_layout(std::string_view name) { return registry().find(name); }

const LayoutKind& layout_named(std::string_view name) {
  if (const LayoutKind* l = registry().find(name)) return *l;
  throw std::runtime_error("unknown layout '" + std::string(name) + "' (known: " + layout_choices() + ")");
}

std::string layout_choices() { return registry().choices(); }

}  // namespace sdnav::envs
