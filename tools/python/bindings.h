// What the parts of the `sdnav._sdnav` extension share: how a world's settings cross from Python
// (as EnvConfig JSON text), how numpy arrays are checked, how a call takes its object's lock (and
// when it gives up the GIL), and the one registration function of each part (world.cpp,
// vector_world.cpp, policies.cpp). docs/python.md is the user's view.
#pragma once

#include <mutex>
#include <stdexcept>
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

// Every Python-visible object (World, VectorWorld, Policy) has one mutex, and every call that
// touches the object's C++ state runs `work` through this, under that mutex. A call of at least
// kGilFreeRows rows (world steps, observations) first releases the GIL, so other Python threads
// run while it works; a shorter one keeps the GIL when the mutex is free, since releasing and
// taking back the GIL costs more than a few rows' work and, with a second thread waiting, hands
// the interpreter over twice a call (docs/python.md, "Threads", has the measurements). So:
//  - no thread ever waits for an object's mutex while holding the GIL (a short call that finds
//    the mutex taken releases the GIL first), and the mutex is given back before the GIL is taken
//    back: two threads cannot deadlock;
//  - Python threads calling one object are serialised; long calls on different objects run at once.
// `work` must not touch Python objects (numpy buffers allocated before the call are fine).
// Between the measured sizes: a VectorEnv of 64 worlds stepped from two threads ran at 0.7x one
// thread when every call released the GIL, 512 worlds at 1.7-1.9x (a world step is ~0.5 us).
inline constexpr long kGilFreeRows = 256;

template <class Work>
auto locked(std::mutex& mutex, long rows, Work&& work) {
  if (rows < kGilFreeRows) {
    std::unique_lock<std::mutex> lock(mutex, std::try_to_lock);
    if (lock.owns_lock()) return work();
  }
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(mutex);
  return work();
}

// Runs `work`, turning the C++ settings and file-content refusals (std::runtime_error: a config
// key's rule, a malformed scene or model file) into ValueError with the same one-line message, as
// Python users expect of a bad argument value. Python exceptions pass through unchanged.
template <class Work>
auto as_value_error(Work&& work) {
  try {
    return work();
  } catch (const py::builtin_exception&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw py::value_error(e.what());
  }
}

// The world of a Python constructor: the preset under `recipe` (its reward settings; "" is the
// default recipe, as `sdnav eval --env` flies), or the world of a run config file (data/configs/*.json,
// as `sdnav config` prints it) when config_path is non-empty, then the EnvConfig fields of
// `overrides_json` (a JSON object). Validated; errors (ValueError) name the key, file or recipe.
envs::EnvConfig resolve_world(const std::string& preset, const std::string& recipe, const std::string& config_path,
                              const std::string& overrides_json);
envs::EnvConfig config_from_json_text(const std::string& text);

// `value` as float32 numbers: a numpy array or anything numpy turns into one (lists, scalars) of
// booleans, integers or real floats. A string, a dict, complex numbers (whose imaginary part a
// cast would drop) or other objects are a TypeError naming `what` and what it got.
FloatArray real_numbers(py::handle value, const char* what);

// Throws py::value_error unless `array` has exactly the given shape (rows < 0: one row without
// the batch dimension, shape (columns,)) and only finite values; `what` names the array.
void check_rows(const FloatArray& array, py::ssize_t rows, py::ssize_t columns, const char* what);
// "(2, 3, 20)": an array's shape as Python prints it, for messages.
std::string shape_text(const py::array& array);

// A new float32 numpy array of the given shape, to be filled in place by C++.
py::array_t<float> new_float_array(std::initializer_list<py::ssize_t> shape);

void bind_world(py::module_& m);         // sdnav._sdnav.World: one UavEnv
void bind_vector_world(py::module_& m);  // sdnav._sdnav.VectorWorld: n UavEnvs, autoreset
void bind_policies(py::module_& m);      // sdnav._sdnav.Policy: model files and baselines, batched

}  // namespace sdnav::python
