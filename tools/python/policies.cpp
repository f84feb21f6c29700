// sdnav._sdnav.Policy: a model file's actor or a baseline controller, called on a batch of
// observations (one row per UAV). A model is one batched forward pass; a controller, and a model
// with a memory (nets/memory/actor_memory.h), keep state between steps, so the policy holds one
// controller or memory per row, and reset(rows) restarts them.
// Every call runs under the policy's own lock (bindings.h, locked): the controllers a call resizes
// are the ones it then uses, whatever other threads call the same policy. A model keeps its
// file's bytes, from which a pickled policy is made again.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/base/files.h"
#include "nets/controllers/controller_registry.h"
#include "nets/policies/policy.h"
#include "tools/python/bindings.h"

namespace sdnav::python {
namespace {

constexpr int kObs = envs::kObservationSize;
constexpr int kAct = envs::kActionSize;

class BatchPolicy {
 public:
  // Made on the heap (pybind's std::unique_ptr holder): the mutex neither moves nor copies.
  // A model file, checked against `world_json`'s scales unless it is empty (as `sdnav eval` checks);
  // a damaged file, a critic or other scales are a bad argument: ValueError.
  static std::unique_ptr<BatchPolicy> from_model(const std::string& path, const std::string& world_json) {
    std::string bytes = as_value_error([&] {
      py::gil_scoped_release release;  // reading a file touches no Python object
      return base::read_file_bytes(path);
    });
    return from_model_bytes(std::move(bytes), path, world_json);
  }

  // `bytes` of the model file at `path` (which names it in messages and the description).
  static std::unique_ptr<BatchPolicy> from_model_bytes(std::string bytes, const std::string& path,
                                                       const std::string& world_json) {
    auto p = std::make_unique<BatchPolicy>();
    std::optional<envs::EnvConfig> world;
    if (!world_json.empty()) world = config_from_json_text(world_json);
    as_value_error([&] {
      py::gil_scoped_release release;  // checking a file touches no Python object
      p->model_ = nets::load_actor_model_bytes(bytes, path, world ? &*world : nullptr);
      return 0;
    });
    p->model_bytes_ = std::move(bytes);
    const auto policy = nets::make_model_policy(path, *p->model_);  // what `sdnav eval` records of it
    p->describe_ = policy->describe();
    p->series_ = policy->series();
    return p;
  }

  static std::unique_ptr<BatchPolicy> baseline(const std::string& name, const std::string& world_json) {
    auto p = std::make_unique<BatchPolicy>();
    p->world_ = config_from_json_text(world_json);
    p->baseline_ = name;
    auto probe = as_value_error([&] { return nets::make_baseline_policy(name, p->world_); });  // names an unknown name
    p->describe_ = probe->describe();
    p->series_ = probe->series();
    return p;
  }

  // observations (n, kObs) -> actions (n, kAct); (kObs,) -> (kAct,).
  py::array_t<float> call(py::handle observation_values) {
    const FloatArray observations = real_numbers(observation_values, "observations");
    const py::ssize_t ndim = observations.ndim();
    if (ndim != 1 && ndim != 2)
      throw py::value_error("observations must be one observation of shape (" + std::to_string(kObs) +
                            ",) or a batch of shape (n, " + std::to_string(kObs) + "), got shape " +
                            shape_text(observations));
    const bool one_row = ndim == 1;
    const py::ssize_t rows = one_row ? 1 : observations.shape(0);
    check_rows(observations, one_row ? -1 : rows, kObs, "observations");
    if (rows == 0) throw py::value_error("observations must hold at least one row");
    py::array_t<float> actions = one_row ? new_float_array({kAct}) : new_float_array({rows, kAct});
    const float* in = observations.data();
    float* out = actions.mutable_data();
    locked(mutex_, static_cast<long>(rows), [&] {
      if (model_ && !stateful()) {
        nets::act_rows(*model_, in, static_cast<int>(rows), out);
        return 0;
      }
      if (model_) {
        resize_memories(static_cast<size_t>(rows));
        nets::act_remembering(*model_, in, memories_, out);
        return 0;
      }
      resize_controllers(static_cast<size_t>(rows));
      for (py::ssize_t r = 0; r < rows; ++r) nets::act_on_row(*controllers_[r], in + r * kObs, out + r * kAct);
      return 0;
    });
    return actions;
  }

  // Restarts the controllers or memories of the given rows (all when empty), as at the start of a mission.
  void reset(const std::vector<py::ssize_t>& rows) {
    locked(mutex_, 1, [&] {
      const size_t known = model_ ? memories_.size() : controllers_.size();
      for (py::ssize_t r : rows)
        if (r < 0 || r >= static_cast<py::ssize_t>(known))
          throw py::index_error("policy reset: row " + std::to_string(r) + " is not one of the " +
                                std::to_string(known) + " rows of the last call");
      if (rows.empty()) {
        for (auto& c : controllers_) c->reset();
        for (auto& m : memories_) m.reset();
      }
      for (py::ssize_t r : rows) {
        if (model_) memories_[r].reset();
        else controllers_[r]->reset();
      }
      return 0;
    });
  }

  bool stateful() const {
    return !model_ || model_->info.actor_memory != "none" || model_->network->spec().state_width() > 0;
  }
  py::bytes model_bytes() const { return py::bytes(model_bytes_); }  // empty for a baseline
  const std::string& series() const { return series_; }
  std::string description() const { return describe_.dump(); }

 private:
  // A batch of another size means other UAVs: every row gets a fresh controller.
  void resize_controllers(size_t rows) {
    if (controllers_.size() == rows) return;
    controllers_.clear();
    for (size_t r = 0; r < rows; ++r) {
      controllers_.push_back(nets::make_baseline_policy(baseline_, world_));
      controllers_.back()->reset();
    }
  }

  // A batch of another size means other UAVs: every row starts with an empty memory.
  void resize_memories(size_t rows) {
    if (memories_.size() != rows) memories_.assign(rows, model_->flight_memory());
  }

  std::mutex mutex_;  // guards the controllers and memories (a model's forward pass is serialised too)
  std::optional<nets::LoadedModel> model_;
  std::vector<nets::FlightMemory> memories_;  // one per row of the last call, for a model with a memory
  std::string model_bytes_;
  std::string baseline_;
  envs::EnvConfig world_;
  std::vector<std::unique_ptr<nets::Policy>> controllers_;
  nlohmann::json describe_;
  std::string series_;
};

}  // namespace

void bind_policies(py::module_& m) {
  py::class_<BatchPolicy>(m, "Policy", "A policy on batches of observations; sdnav.load_policy / baseline_policy make one")
      .def_static("from_model", &BatchPolicy::from_model, py::arg("path"), py::arg("world_json"))
      .def_static("from_model_bytes", &BatchPolicy::from_model_bytes, py::arg("bytes"), py::arg("path"),
                  py::arg("world_json"))
      .def_static("baseline", &BatchPolicy::baseline, py::arg("name"), py::arg("world_json"))
      .def("__call__", &BatchPolicy::call, py::arg("observations"))
      .def("reset", &BatchPolicy::reset, py::arg("rows"))
      .def_property_readonly("stateful", &BatchPolicy::stateful)
      .def_property_readonly("series", &BatchPolicy::series)
      .def("description_json", &BatchPolicy::description)
      .def("model_bytes", &BatchPolicy::model_bytes);
}

}  // namespace sdnav::python
