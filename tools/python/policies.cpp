// sdnav._sdnav.Policy: a model file's actor or a baseline controller, called on a batch of
// observations (one row per UAV). A model is one batched forward pass; a controller keeps state
// between steps, so the policy holds one controller per row, and reset(rows) restarts them.
// The GIL is released while acting.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nets/policy.h"
#include "tools/python/bindings.h"

namespace sdnav::python {
namespace {

constexpr int kObs = envs::kObservationSize;
constexpr int kAct = envs::kActionSize;

class BatchPolicy {
 public:
  BatchPolicy() = default;
  BatchPolicy(BatchPolicy&&) = default;
  BatchPolicy(const BatchPolicy&) = delete;  // the controllers are unique
  // A model file, checked against `world_json`'s scales unless it is empty (as `sdnav eval` checks).
  static BatchPolicy from_model(const std::string& path, const std::string& world_json) {
    BatchPolicy p;
    std::optional<envs::EnvConfig> world;
    if (!world_json.empty()) world = config_from_json_text(world_json);
    p.model_ = nets::load_actor_model(path, world ? &*world : nullptr);
    const auto policy = nets::make_model_policy(path, *p.model_);  // what `sdnav eval` records of it
    p.describe_ = policy->describe();
    p.series_ = policy->series();
    return p;
  }

  static BatchPolicy baseline(const std::string& name, const std::string& world_json) {
    BatchPolicy p;
    p.world_ = config_from_json_text(world_json);
    p.baseline_ = name;
    auto probe = nets::make_baseline_policy(name, p.world_);  // throws naming an unknown name
    p.describe_ = probe->describe();
    p.series_ = probe->series();
    return p;
  }

  // observations (n, kObs) -> actions (n, kAct); (kObs,) -> (kAct,).
  py::array_t<float> call(const FloatArray& observations) {
    const bool one_row = observations.ndim() == 1;
    const py::ssize_t rows = one_row ? 1 : (observations.ndim() == 2 ? observations.shape(0) : 0);
    check_rows(observations, one_row ? -1 : rows, kObs, "observations");
    if (rows == 0) throw py::value_error("observations must hold at least one row");
    py::array_t<float> actions = one_row ? new_float_array({kAct}) : new_float_array({rows, kAct});
    const float* in = observations.data();
    float* out = actions.mutable_data();
    if (!model_) resize_controllers(static_cast<size_t>(rows));
    py::gil_scoped_release release;
    if (model_) {
      nets::act_rows(*model_, in, static_cast<int>(rows), out);
    } else {
      for (py::ssize_t r = 0; r < rows; ++r) {
        envs::Observation o;
        std::copy(in + r * kObs, in + (r + 1) * kObs, o.begin());
        const envs::Action a = controllers_[r]->act(o);
        std::copy(a.begin(), a.end(), out + r * kAct);
      }
    }
    return actions;
  }

  // Restarts the controllers of the given rows (all when empty), as at the start of a mission.
  void reset(const std::vector<py::ssize_t>& rows) {
    if (rows.empty()) {
      for (auto& c : controllers_) c->reset();
      return;
    }
    for (py::ssize_t r : rows) {
      if (r < 0 || r >= static_cast<py::ssize_t>(controllers_.size()))
        throw py::index_error("policy reset: row " + std::to_string(r) + " is not one of the " +
                              std::to_string(controllers_.size()) + " rows of the last call");
      controllers_[r]->reset();
    }
  }

  bool stateful() const { return !model_; }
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

  std::optional<nets::LoadedModel> model_;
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
      .def_static("baseline", &BatchPolicy::baseline, py::arg("name"), py::arg("world_json"))
      .def("__call__", &BatchPolicy::call, py::arg("observations"))
      .def("reset", &BatchPolicy::reset, py::arg("rows"))
      .def_property_readonly("stateful", &BatchPolicy::stateful)
      .def_property_readonly("series", &BatchPolicy::series)
      .def("description_json", &BatchPolicy::description);
}

}  // namespace sdnav::python
