// sdnav._sdnav.VectorWorld: n independent envs::UavEnv stepped by one call, arrays in and out,
// with same-step autoreset (docs/python.md, "VectorEnv"). Each world owns its RNG, so a world's
// episodes do not depend on which thread steps it or on the other worlds: threads > 1 gives the
// same numbers as threads = 1. The GIL is released while the worlds step.
#include <algorithm>
#include <array>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "envs/uav_env.h"
#include "tools/python/bindings.h"

namespace sdnav::python {
namespace {

constexpr int kObs = envs::kObservationSize;
constexpr int kAct = envs::kActionSize;

// Where one call's results go: numpy buffers, written in place by the worlds.
struct StepOutputs {
  float* observations = nullptr;        // n x kObs: the next observation (after an autoreset)
  float* final_observations = nullptr;  // n x kObs: the step's observation, before any autoreset
  double* rewards = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  int8_t* outcomes = nullptr;           // index into OUTCOMES
  std::array<double*, envs::kRewardTerms.size()> reward_terms{};  // in envs::kRewardTerms' order
  double* distances = nullptr;
  int32_t* steps = nullptr;             // the episode's steps at this step (before an autoreset)
  double* episode_returns = nullptr;    // the episode's return including this step
};

class VectorWorld {
 public:
  VectorWorld(int n, const std::string& config_json, int threads) : threads_(threads) {
    if (n < 1) throw py::value_error("VectorEnv needs n >= 1 worlds, got " + std::to_string(n));
    if (threads < 1) throw py::value_error("VectorEnv needs threads >= 1, got " + std::to_string(threads));
    const envs::EnvConfig config = config_from_json_text(config_json);
    worlds_.reserve(n);
    // World i starts the RNG stream of seed i, so a first reset() without a seed is reset(seed=i).
    for (int i = 0; i < n; ++i) worlds_.emplace_back(config, static_cast<uint64_t>(i));
    returns_.assign(n, 0.0);
  }

  int size() const { return static_cast<int>(worlds_.size()); }

  // seeds: empty (each world's own stream) or one per world.
  py::tuple reset(const std::vector<uint64_t>& seeds) {
    const int n = size();
    if (!seeds.empty() && static_cast<int>(seeds.size()) != n)
      throw py::value_error("VectorEnv.reset needs one seed per world (" + std::to_string(n) + "), got " +
                            std::to_string(seeds.size()));
    py::array_t<float> obs = new_float_array({n, kObs});
    py::array_t<double> distances(n);
    float* o = obs.mutable_data();
    double* d = distances.mutable_data();
    {
      py::gil_scoped_release release;
      run_parallel([&](int i) {
        const envs::ResetResult r = seeds.empty() ? worlds_[i].reset() : worlds_[i].reset(seeds[i]);
        std::copy(r.observation.begin(), r.observation.end(), o + i * kObs);
        d[i] = r.info.distance_to_goal;
        returns_[i] = 0.0;
      });
    }
    py::dict info;
    info["distance_to_goal"] = distances;
    return py::make_tuple(obs, info);
  }

  py::tuple step(const FloatArray& actions) {
    const int n = size();
    check_rows(actions, n, kAct, "actions");
    py::array_t<float> obs = new_float_array({n, kObs}), final_obs = new_float_array({n, kObs});
    py::array_t<double> rewards(n), distances(n), returns(n);
    py::array_t<bool> terminated(n), truncated(n);
    py::array_t<int8_t> outcomes(n);
    py::array_t<int32_t> steps(n);
    std::vector<py::array_t<double>> terms;
    StepOutputs out{obs.mutable_data(), final_obs.mutable_data(), rewards.mutable_data(),
                    terminated.mutable_data(), truncated.mutable_data(), outcomes.mutable_data(),
                    {}, distances.mutable_data(), steps.mutable_data(), returns.mutable_data()};
    for (size_t k = 0; k < envs::kRewardTerms.size(); ++k) {
      terms.emplace_back(n);
      out.reward_terms[k] = terms.back().mutable_data();
    }
    const float* a = actions.data();
    {
      py::gil_scoped_release release;
      run_parallel([&](int i) { step_world(i, a + i * kAct, out); });
    }
    py::dict reward_terms;
    for (size_t k = 0; k < envs::kRewardTerms.size(); ++k)
      reward_terms[py::str(std::string(envs::kRewardTerms[k].first))] = terms[k];
    py::dict info;
    info["outcome"] = outcomes;
    info["reward_terms"] = reward_terms;
    info["distance_to_goal"] = distances;
    info["step"] = steps;
    info["episode_return"] = returns;
    info["final_observation"] = final_obs;
    return py::make_tuple(obs, rewards, terminated, truncated, info);
  }

  std::string config_json() const { return worlds_.front().config().to_json().dump(); }

 private:
  void step_world(int i, const float* action, const StepOutputs& out) {
    envs::UavEnv& world = worlds_[i];
    const envs::StepResult r = world.step({action[0], action[1], action[2]});
    static_assert(kAct == 3, "step_world builds the action from three components");
    returns_[i] += r.reward;
    std::copy(r.observation.begin(), r.observation.end(), out.final_observations + i * kObs);
    out.rewards[i] = r.reward;
    out.terminated[i] = r.terminated;
    out.truncated[i] = r.truncated;
    out.outcomes[i] = static_cast<int8_t>(r.info.outcome);
    for (size_t k = 0; k < envs::kRewardTerms.size(); ++k) out.reward_terms[k][i] = r.info.reward.*envs::kRewardTerms[k].second;
    out.distances[i] = r.info.distance_to_goal;
    out.steps[i] = r.info.step;
    out.episode_returns[i] = returns_[i];
    if (r.terminated || r.truncated) {
      const envs::ResetResult next = world.reset();  // the world's own stream: as a single env's reset()
      returns_[i] = 0.0;
      std::copy(next.observation.begin(), next.observation.end(), out.observations + i * kObs);
    } else {
      std::copy(r.observation.begin(), r.observation.end(), out.observations + i * kObs);
    }
  }

  // Calls f(i) for every world, in contiguous chunks on up to threads_ threads (the caller's
  // thread takes the first chunk). The first exception by world index is rethrown after all ran.
  template <class F>
  void run_parallel(F&& f) {
    const int n = size();
    const int chunks = std::min(threads_, n);
    std::vector<std::exception_ptr> errors(chunks);
    auto run_chunk = [&](int c) {
      const int begin = n * c / chunks, end = n * (c + 1) / chunks;
      try {
        for (int i = begin; i < end; ++i) f(i);
      } catch (...) {
        errors[c] = std::current_exception();
      }
    };
    std::vector<std::thread> helpers;
    for (int c = 1; c < chunks; ++c) helpers.emplace_back(run_chunk, c);
    run_chunk(0);
    for (std::thread& t : helpers) t.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
  }

  std::vector<envs::UavEnv> worlds_;
  std::vector<double> returns_;
  int threads_;
};

}  // namespace

void bind_vector_world(py::module_& m) {
  py::class_<VectorWorld>(m, "VectorWorld", "n UAV worlds stepped together; sdnav.VectorEnv wraps it")
      .def(py::init<int, const std::string&, int>(), py::arg("n"), py::arg("config_json"), py::arg("threads"))
      .def("__len__", &VectorWorld::size)
      .def("reset", &VectorWorld::reset, py::arg("seeds"))
      .def("step", &VectorWorld::step, py::arg("actions"))
      .def("config_json", &VectorWorld::config_json);
}

}  // namespace sdnav::python
