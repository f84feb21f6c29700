// The controllers (policies without a network) by name: what `--policy`, the Python module, the
// trainer's helper, figures and tables read. A controller is one file that defines its policy and
// a Controller entry, and one registration: a line of builtin_controllers() (nets/controllers/baselines.cpp)
// for the library's own, or a ControllerRegistration object in the file itself for one linked into
// a program (tests/tools/toy_controller.cpp is one).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "envs/env_config.h"

namespace sdnav::nets {

class Policy;

struct Controller {
  std::string name;          // the --policy word, series key and data/configs/baselines.json section
  std::string display_name;  // in figures and tables
  std::uint32_t colour = 0;  // 0xRRGGBB of its series in figures
  // The controller with its built-in settings, for the world `env` (its scales decode the
  // observation); throws naming a setting out of range.
  std::function<std::unique_ptr<Policy>(const envs::EnvConfig& env)> make;
};

// The library's own, in the order tables and figures list them (nets/controllers/baselines.cpp).
std::vector<Controller> builtin_controllers();

// Adds a controller after the built-in ones; throws naming it when the name is taken or empty.
void register_controller(Controller controller);
// The entry of `name`, or nullptr.
const Controller* find_controller(std::string_view name);
// Every registered name, built-in ones first.
std::vector<std::string> controller_names();
// "straight, apf, wallfollow": for messages that list what is known.
std::string controller_choices();

// Registers a controller when a program starts: one object at namespace scope in the file that
// defines it.
struct ControllerRegistration {
  explicit ControllerRegistration(Controller controller) { register_controller(std::move(controller)); }
};

// A registered controller by name (straight, apf, wallfollow and any a program registers) with
// its built-in settings, data/configs/baselines.json's tuned ones, for the world `env` (the
// controllers need its scales to read the normalised observation); an unknown name throws listing
// the known ones.
std::unique_ptr<Policy> make_baseline_policy(const std::string& name, const envs::EnvConfig& env);

// --model FILE or --policy NAME, exactly one of them, as every command that runs a policy takes.
// A model is loaded as load_model_policy(path, env) does: refused when trained with other scales.
std::unique_ptr<Policy> make_policy(const std::string& model_path, const std::string& policy_name,
                                    const envs::EnvConfig& env);

}  // namespace sdnav::nets
