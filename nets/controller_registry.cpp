#include "nets/controller_registry.h"

#include <stdexcept>

namespace sdnav::nets {
namespace {

// Made on first use, so a ControllerRegistration in another file's static initialisation finds
// the built-in ones already there, whatever the order the program initialises its files in.
std::vector<Controller>& registry() {
  static std::vector<Controller> controllers = builtin_controllers();
  return controllers;
}

}  // namespace

void register_controller(Controller controller) {
  if (controller.name.empty()) throw std::invalid_argument("a controller needs a name");
  if (!controller.make) throw std::invalid_argument("controller '" + controller.name + "' has no factory");
  if (find_controller(controller.name)) throw std::invalid_argument("controller '" + controller.name + "' is registered twice");
  registry().push_back(std::move(controller));
}

const Controller* find_controller(std::string_view name) {
  for (const Controller& c : registry())
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const Controller& c : registry()) names.push_back(c.name);
  return names;
}

std::string controller_choices() {
  std::string text;
  for (const Controller& c : registry()) text += (text.empty() ? "" : ", ") + c.name;
  return text;
}

}  // namespace sdnav::nets
