#include "nets/controllers/controller_registry.h"

#include <stdexcept>

#include "core/base/registry.h"
#include "nets/policies/policy.h"

namespace sdnav::nets {
namespace {

base::Registry<Controller>& registry() { return base::program_registry(builtin_controllers, "controller"); }

}  // namespace

void register_controller(Controller controller) {
  if (!controller.make) throw std::invalid_argument("controller '" + controller.name + "' has no factory");
  registry().add(std::move(controller));
}

const Controller* find_controller(std::string_view name) { return registry().find(name); }

std::vector<std::string> controller_names() { return registry().names(); }

std::string controller_choices() { return registry().choices(); }

std::unique_ptr<Policy> make_baseline_policy(const std::string& name, const envs::EnvConfig& env) {
  const Controller* controller = find_controller(name);
  if (!controller) throw std::runtime_error("unknown policy '" + name + "' (known: " + controller_choices() + ")");
  return controller->make(env);
}

std::unique_ptr<Policy> make_policy(const std::string& model_path, const std::string& policy_name,
                                    const envs::EnvConfig& env) {
  if (model_path.empty() == policy_name.empty())
    throw std::runtime_error("give exactly one of --model FILE and --policy NAME");
  return model_path.empty() ? make_baseline_policy(policy_name, env) : load_model_policy(model_path, env);
}

}  // namespace sdnav::nets
