// What the parts of the `sdnav._sdnav` extension share: how a world's settings cross from Python
// (as EnvConfig JSON text), how numpy arrays are checked, and the one registration function of
// each part (world.cpp, vector_world.cpp, policies.cpp). docs/python.md is the user's view.
#pragma once

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "envs/env_config.h"
#include "envs/observation.h"

namespace sdnav::python {

namespace py = pybind11;

// float32, C order: a float32 C-contiguous numpy array is read in place (no copy); anything else
// array-like (lists, float64) is converted once.
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// The settings of a Python constructor's world: the preset, or the world of a run config file
// (data/configs/*.json, as `sdnav config` prints it) when config_path is non-empty, then the
// EnvConfig fields of `overrides_json` (a JSON object). Validated; errors name the key or file.
envs::EnvConfig resolve_world(const std::string& preset, const std::string& config_path,
                              const std::string& overrides_json);
envs::EnvConfig config_from_json_text(const std::string& text);

// Throws py::value_error unless `array` has exactly the given shape (rows < 0: one row without
// the batch dimension, shape (columns,)) and only finite values; `what` names the array.
void check_rows(const FloatArray& array, py::ssize_t rows, py::ssize_t columns, const char* what);

// A new float32 numpy array of the given shape, to be filled in place by C++.
py::array_t<float> new_float_array(std::initializer_list<py::ssize_t> shape);

void bind_world(py::module_& m);         // sdnav._sdnav.World: one UavEnv
void bind_vector_world(py::module_& m);  // sdnav._sdnav.VectorWorld: n UavEnvs, autoreset
void bind_policies(py::module_& m);      // sdnav._sdnav.Policy: model files and baselines, batched

}  // namespace sdnav::python
