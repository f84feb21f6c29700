// sdnav._sdnav.World: one envs::UavEnv behind the Gymnasium-shaped calls of sdnav.UavEnv
// (tools/python/sdnav/env.py). The GIL is released while the world steps.
#include <optional>
#include <string>

#include "core/base/rng.h"
#include "envs/scene_io.h"
#include "envs/uav_env.h"
#include "tools/python/bindings.h"

namespace sdnav::python {
namespace {

template <size_t N>
py::array_t<double> to_array(const std::array<double, N>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(N));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<float> to_array(const envs::Observation& observation) {
  py::array_t<float> out = new_float_array({envs::kObservationSize});
  std::copy(observation.begin(), observation.end(), out.mutable_data());
  return out;
}

py::dict info_dict(const envs::StepInfo& info) {
  py::dict terms;
  for (const auto& [name, term] : envs::kRewardTerms) terms[py::str(std::string(name))] = info.reward.*term;
  py::dict d;
  d["outcome"] = std::string(envs::to_string(info.outcome));
  d["contact"] = std::string(envs::to_string(info.contact));
  d["reward_terms"] = terms;
  d["distance_to_goal"] = info.distance_to_goal;
  d["step"] = info.step;
  d["position"] = to_array(std::array<double, 3>{info.uav.position.x, info.uav.position.y, info.uav.position.z});
  d["heading"] = info.uav.heading;
  d["speed"] = info.uav.speed;
  d["climb"] = info.uav.climb;
  d["ranges"] = to_array(info.ranges);
  d["refreshed"] = info.refreshed;
  return d;
}

class World {
 public:
  explicit World(const std::string& config_json) : env_(config_from_json_text(config_json), 0) {}

  // A new scene and task (from `seed`, or the world's RNG stream), or the saved task of
  // `scene_path`; with both, the seed starts the stream that draws refreshes beyond the saved sets.
  py::tuple reset(std::optional<uint64_t> seed, const std::string& scene_path) {
    envs::ResetResult r;
    if (scene_path.empty()) {
      py::gil_scoped_release release;
      r = seed ? env_.reset(*seed) : env_.reset();
    } else {
      const envs::Scene scene = envs::read_scene_json(scene_path);
      if (seed) env_.set_rng_state(base::Rng(*seed).state());
      py::gil_scoped_release release;
      r = env_.reset(scene);
    }
    return py::make_tuple(to_array(r.observation), info_dict(r.info));
  }

  py::tuple step(const FloatArray& action) {
    check_rows(action, -1, envs::kActionSize, "action");
    envs::Action a;
    std::copy(action.data(), action.data() + envs::kActionSize, a.begin());
    envs::StepResult r;
    {
      py::gil_scoped_release release;
      r = env_.step(a);
    }
    return py::make_tuple(to_array(r.observation), r.reward, r.terminated, r.truncated, info_dict(r.info));
  }

  void save_scene(const std::string& path) const { envs::write_scene_json(path, env_.scene()); }
  std::string config_json() const { return env_.config().to_json().dump(); }

 private:
  envs::UavEnv env_;
};

}  // namespace

void bind_world(py::module_& m) {
  py::class_<World>(m, "World", "One UAV world (envs::UavEnv); sdnav.UavEnv wraps it")
      .def(py::init<const std::string&>(), py::arg("config_json"))
      .def("reset", &World::reset, py::arg("seed"), py::arg("scene_path"))
      .def("step", &World::step, py::arg("action"))
      .def("save_scene", &World::save_scene, py::arg("path"))
      .def("config_json", &World::config_json, "The settings of the current episode (a replayed scene's world)");
}

}  // namespace sdnav::python
