// sdnav._sdnav.World: one envs::UavEnv behind the Gymnasium-shaped calls of sdnav.UavEnv
// (tools/python/sdnav/env.py). Every call runs under the world's own lock (bindings.h, locked), so
// Python threads may share one world.
#include <mutex>
#include <optional>
#include <string>

#include "core/base/rng.h"
#include "envs/scene_io.h"
#include "envs/trajectory.h"
#include "envs/uav_env.h"
#include "tools/python/bindings.h"
#include "tools/python/render.h"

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
  explicit World(const std::string& config_json) : env_(config_from_json_text(config_json)) {}

  // A new scene and task (from `seed`, or the world's RNG stream), or the saved task of
  // `scene_path`; with both, the seed starts the stream that draws refreshes beyond the saved sets.
  // (sdnav.UavEnv passes a seed of fresh entropy to a world's first reset without one.)
  py::tuple reset(std::optional<uint64_t> seed, const std::string& scene_path) {
    const envs::ResetResult r = locked(mutex_, kGilFreeRows, [&] {  // a scene is drawn or read: many rows' work
      flight_.reset();  // a reset that throws leaves no episode to draw or save (nor to step: UavEnv)
      envs::ResetResult result;
      if (scene_path.empty()) {
        result = seed ? env_.reset(*seed) : env_.reset();
      } else {
        // A malformed scene file, or one this world cannot hold, is a bad argument: ValueError.
        result = as_value_error([&] {
          const envs::Scene scene = envs::read_scene_json(scene_path);
          if (seed) env_.set_rng_state(base::Rng(*seed).state());
          return env_.reset(scene);
        });
      }
      flight_.emplace().start(result);
      return result;
    });
    return py::make_tuple(to_array(r.observation), info_dict(r.info));
  }

  py::tuple step(py::handle action_values) {
    const FloatArray action = real_numbers(action_values, "action");
    check_rows(action, -1, envs::kActionSize, "action");
    envs::Action a;
    std::copy(action.data(), action.data() + envs::kActionSize, a.begin());
    const envs::StepResult r = locked(mutex_, 1, [&] {
      envs::StepResult result = env_.step(a);  // throws on a finished episode: RuntimeError
      flight_->record(result);                 // UavEnv refused to step without an episode
      return result;
    });
    return py::make_tuple(to_array(r.observation), r.reward, r.terminated, r.truncated, info_dict(r.info));
  }

  void save_scene(const std::string& path) {
    locked(mutex_, kGilFreeRows, [&] {
      require_episode("save_scene");
      envs::write_scene_json(path, env_.scene());
      return 0;
    });
  }

  // The top view of the current flight, RGB.
  py::array_t<uint8_t> render() {
    py::array_t<uint8_t> image(std::vector<py::ssize_t>{kRenderHeight, kRenderWidth, 3});
    uint8_t* pixels = image.mutable_data();
    locked(mutex_, kGilFreeRows, [&] {
      require_episode("render");
      draw_flight_rgb(env_.scene(), flight_->rows(), pixels);
      return 0;
    });
    return image;
  }

  std::string config_json() {
    return locked(mutex_, 1, [&] { return env_.config().to_json().dump(); });
  }

  // The RNG's state, for pickling: a copy's next reset() without a seed draws what this one's would.
  std::string random_state() {
    return locked(mutex_, 1, [&] { return env_.rng_state(); });
  }
  void set_random_state(const std::string& state) {
    as_value_error([&] { return locked(mutex_, 1, [&] { env_.set_rng_state(state); return 0; }); });
  }

 private:
  void require_episode(const char* call) const {
    if (!flight_)
      throw std::runtime_error(std::string(call) + " before any reset: there is no episode yet (call reset first)");
  }

  std::mutex mutex_;  // guards everything below
  envs::UavEnv env_;
  // The rows of the current episode since its reset, for render(); empty before the first
  // successful reset.
  std::optional<envs::EpisodeRecorder> flight_;
};

}  // namespace

void bind_world(py::module_& m) {
  py::class_<World>(m, "World", "One UAV world (envs::UavEnv); sdnav.UavEnv wraps it")
      .def(py::init<const std::string&>(), py::arg("config_json"))
      .def("reset", &World::reset, py::arg("seed"), py::arg("scene_path"))
      .def("step", &World::step, py::arg("action"))
      .def("save_scene", &World::save_scene, py::arg("path"))
      .def("render", &World::render, "The top view of the current flight: (RENDER_HEIGHT, RENDER_WIDTH, 3) uint8, RGB")
      .def("config_json", &World::config_json, "The settings of the current episode (a replayed scene's world)")
      .def("random_state", &World::random_state)
      .def("set_random_state", &World::set_random_state, py::arg("state"));
}

}  // namespace sdnav::python
