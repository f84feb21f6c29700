// sdnav._sdnav: the extension's entry point. The constants the Python package builds its spaces
// from come from envs/observation.h and envs/env_config.h, so Python never repeats a size.
#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/base/json_file.h"
#include "envs/uav_env.h"
#include "nets/agent/recipe.h"
#include "nets/training/run_config.h"
#include "tools/python/bindings.h"
#include "tools/python/render.h"

namespace sdnav::python {

namespace {

// Text that the sdnav package built (json.dumps), read by the project's one strict reader.
nlohmann::json parsed(const std::string& text, const char* what) {
  try {
    return base::parse_json_strict(text);
  } catch (const base::JsonError& e) {
    throw py::value_error(std::string(what) + " are not valid JSON: " + e.what());
  }
}

}  // namespace

envs::EnvConfig config_from_json_text(const std::string& text) {
  const nlohmann::json j = parsed(text, "world settings");
  return as_value_error([&] { return envs::EnvConfig::from_json(j); });
}

envs::EnvConfig resolve_world(const std::string& preset, const std::string& recipe, const std::string& config_path,
                              const std::string& overrides_json) {
  return as_value_error([&] {
    // A preset is the world `sdnav train --env`, `sdnav eval --env` and `sdnav config` give it: the
    // preset with its recipe's reward (the default recipe unless one is named).
    const nets::Recipe r = recipe.empty() ? nets::kDefaultRecipe : nets::recipe_from_string(recipe);
    const envs::EnvConfig base =
        config_path.empty() ? nets::recipe_world(r, preset) : nets::RunConfig::load(config_path).env;
    return envs::EnvConfig::from_json(parsed(overrides_json, "world overrides"), base);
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

FloatArray real_numbers(py::handle value, const char* what) {
  // numpy's own conversion, without a cast: a list of strings stays strings, complex stays complex
  // (null, with the error cleared, for what numpy cannot convert).
  const py::array array = py::array::ensure(value);
  const char kind = array ? array.dtype().kind() : 'O';
  if (kind == 'b' || kind == 'i' || kind == 'u' || kind == 'f') return FloatArray::ensure(array);
  std::string shown = py::repr(value).cast<std::string>().substr(0, 40);
  std::replace(shown.begin(), shown.end(), '\n', ' ');  // one line
  const std::string got = kind == 'c' ? "complex numbers (the imaginary part would be dropped)"
                          : py::isinstance<py::array>(value)
                              ? "a numpy array of dtype " + py::str(array.dtype()).cast<std::string>()
                              : std::string(py::str(py::type::handle_of(value).attr("__name__"))) + " " + shown;
  throw py::type_error(std::string(what) + " must be real numbers (a float32 array, or a list of numbers), got " + got);
}

py::array_t<float> new_float_array(std::initializer_list<py::ssize_t> shape) {
  return py::array_t<float>(std::vector<py::ssize_t>(shape));
}

namespace {

// The observation's Box in a world: envs::observation_bounds, the bounds envs::encode clamps to.
py::tuple observation_bounds(const std::string& config_json) {
  const envs::ObservationBounds bounds = envs::observation_bounds(config_from_json_text(config_json).observation_scales());
  py::array_t<float> low = new_float_array({envs::kObservationSize});
  py::array_t<float> high = new_float_array({envs::kObservationSize});
  std::copy(bounds.low.begin(), bounds.low.end(), low.mutable_data());
  std::copy(bounds.high.begin(), bounds.high.end(), high.mutable_data());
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

  m.def("observation_bounds", &observation_bounds, py::arg("config_json"),
        "(low, high) float32 arrays of the observation's Box in the world of the EnvConfig JSON");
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
