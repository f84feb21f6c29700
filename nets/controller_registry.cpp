#include "nets/controller_registry.h"

#include <stdexcept>

#include "core/base/registry.h"

namespace sdnav::nets {
namespace {

// Made on first use, so a ControllerRegistration in another file's static initialisation finds
// the built-in ones already there, whatever the order the program initialises its files in.
base::Registry<Controller>& registry() {
  static base::Registry<Controller> controllers(builtin_controllers(), "controller");
  return controllers;
}

}  // namespace

void register_controller(Controller controller) {
  if (!controller.make) throw std::invalid_argument("controller '" + controller.name + "' has no factory");
  registry().add(std::move(controller));
}

const Controller* find_controller(std::string_view name) { return registry().find(name); }

std::vector<std::string> controller_names() { return registry().names(); }

std::string controller_choices() { return registry().choices(); }

}  // namespace sdnav::nets
