// sdnav._sdnav: the extension's entry point. The constants the Python package builds its spaces
// from come from envs/observation.h and envs/env_config.h, so Python never repeats a size.
#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "envs/uav_env.h"
#include "nets/recipe.h"
#include "nets/run_config.h"
#include "tools/python/bindings.h"
#include "tools/python/render.h"

namespace sdnav::python {

envs::EnvConfig config_from_json_text(const std::string& text) {
  return as_value_error([&] {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      throw py::value_error(std::string("world settings are not valid JSON: ") + e.what());
    }
    return envs::EnvConfig::from_json(j);
  });
}

envs::EnvConfig resolve_world(const std::string& preset, const std::string& recipe, const std::string& config_path,
                              const std::string& overrides_json) {
  return as_value_error([&] {
    // A preset is the world `sdnav train --env`, `sdnav eval --env` and `sdnav config` give it: the
    // preset with its recipe's reward (the default recipe unless one is named).
    const nets::Recipe r = recipe.empty() ? nets::kDefaultRecipe : nets::recipe_from_string(recipe);
    const envs::EnvConfig base =
        config_path.empty() ? nets::recipe_world(r, preset) : nets::RunConfig::load(config_path).env;
    nlohmann::json overrides;
    try {
      overrides = nlohmann::json::parse(overrides_json);
    } catch (const nlohmann::json::parse_error& e) {
      throw py::value_error(std::string("world overrides are not valid JSON: ") + e.what());
    }
    return envs::EnvConfig::from_json(overrides, base);
  });
}

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

void check_rows(const FloatArray& array, py::ssize_t rows, py::ssize_t columns, const char* what) {
  const bool one_row = rows < 0;
  const bool shape_ok = one_row ? array.ndim() == 1 && array.shape(0) == columns
                                : array.ndim() == 2 && array.shape(0) == rows && array.shape(1) == columns;
  if (!shape_ok) {
    const std::string got = shape_text(array);
    const std::string expected = one_row ? "(" + std::to_string(columns) + ",)"
                                         : "(" + std::to_string(rows) + ", " + std::to_string(columns) + ")";
    throw py::value_error(std::string(what) + " must have shape " + expected + ", got " + got);
  }
  const float* data = array.data();
  for (py::ssize_t i = 0; i < array.size(); ++i) {
    if (!std::isfinite(data[i])) {
      const std::string where = one_row ? "[" + std::to_string(i) + "]"
                                        : "[" + std::to_string(i / columns) + ", " + std::to_string(i % columns) + "]";
      throw py::value_error(std::string(what) + where + " is " + std::to_string(data[i]) +
                            "; every value must be a finite number");
    }
  }
}

py::array_t<float> new_float_array(std::initializer_list<py::ssize_t> shape) {
  return py::array_t<float>(std::vector<py::ssize_t>(shape));
}

namespace {

// The observation's Box: envs::kObservationBounds, the bounds envs::encode clamps to.
py::tuple observation_bounds() {
  py::array_t<float> low = new_float_array({envs::kObservationSize});
  py::array_t<float> high = new_float_array({envs::kObservationSize});
  std::copy(envs::kObservationBounds.low.begin(), envs::kObservationBounds.low.end(), low.mutable_data());
  std::copy(envs::kObservationBounds.high.begin(), envs::kObservationBounds.high.end(), high.mutable_data());
  return py::make_tuple(low, high);
}

}  // namespace
}  // namespace sdnav::python

PYBIND11_MODULE(_sdnav, m) {
  using namespace sdnav;
  using namespace sdnav::python;
  m.doc() = "The sdnav UAV world, policies and model files (C++); use the `sdnav` package around it.";
  m.attr("OBSERVATION_SIZE") = envs::kObservationSize;
  m.attr("ACTION_SIZE") = envs::kActionSize;
  m.attr("RANGE_FINDER_COUNT") = envs::kRangeFinderCount;
  py::dict blocks;
  blocks["internal"] = py::make_tuple(envs::kInternal.begin, envs::kInternal.end);
  blocks["ranges"] = py::make_tuple(envs::kRanges.begin, envs::kRanges.end);
  blocks["target"] = py::make_tuple(envs::kTarget.begin, envs::kTarget.end);
  m.attr("OBSERVATION_BLOCKS") = blocks;
  py::list presets;
  for (std::string_view p : envs::kEnvPresets) presets.append(std::string(p));
  m.attr("PRESETS") = py::tuple(presets);
  py::list outcomes;
  for (envs::Outcome o : {envs::Outcome::none, envs::Outcome::success, envs::Outcome::collision, envs::Outcome::stray})
    outcomes.append(std::string(envs::to_string(o)));
  m.attr("OUTCOMES") = py::tuple(outcomes);  // VectorEnv's outcome codes index this tuple
  m.attr("RENDER_HEIGHT") = kRenderHeight;
  m.attr("RENDER_WIDTH") = kRenderWidth;

  m.def("observation_bounds", &observation_bounds, "(low, high) float32 arrays of the observation's Box");
  m.def(
      "resolve_world",
      [](const std::string& preset, const std::string& recipe, const std::string& config_path,
         const std::string& overrides_json) {
        return resolve_world(preset, recipe, config_path, overrides_json).to_json().dump();
      },
      py::arg("preset"), py::arg("recipe"), py::arg("config_path"), py::arg("overrides_json"),
      "The EnvConfig JSON of a preset under a recipe (\"\": the default) or of a run config file, with "
      "overrides applied; errors name the key");

  bind_world(m);
  bind_vector_world(m);
  bind_policies(m);
}
