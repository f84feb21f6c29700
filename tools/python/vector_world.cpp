// sdnav._sdnav.VectorWorld: n independent envs::UavEnv stepped by one call, arrays in and out,
// with Gymnasium's same-step autoreset (docs/python.md, "VectorEnv"). Each world owns its RNG, so
// a world's episodes do not depend on the other worlds. Every call runs under the object's own
// lock with the GIL released (bindings.h, locked_without_gil), so Python threads may share one
// VectorWorld, and several VectorWorlds step in parallel from several Python threads (the one
// way to use more cores: a thread option stepping one call's worlds on several threads was
// slower, docs/python.md "Speed").
#include <algorithm>
#include <array>
#include <mutex>
#include <string>
#include <vector>

#include "core/base/number_text.h"
#include "envs/scene_generator.h"
#include "envs/uav_env.h"
#include "tools/python/bindings.h"

namespace sdnav::python {
namespace {

constexpr int kObs = envs::kObservationSize;
constexpr int kAct = envs::kActionSize;
constexpr size_t kTerms = envs::kRewardTerms.size();

// Each world keeps its own scene, so n multiplies what the settings may make one world allocate
// (envs::episode_obstacle_bound, itself within envs::kMaxEpisodeObstacles). At most 65,536 worlds
// (5 KB each in ENV-I) and 8,000,000 obstacles over all their episodes (about 400 MB).
constexpr int kMaxWorlds = 1 << 16;
constexpr double kMaxObstaclesOfAllWorlds = 16 * envs::kMaxEpisodeObstacles;

// Where one call's results go: numpy buffers, written in place by the worlds.
struct StepOutputs {
  float* observations = nullptr;        // n x kObs: the next observation (after an autoreset)
  float* final_observations = nullptr;  // n x kObs: the step's observation, before any autoreset
  double* rewards = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  bool* done = nullptr;                 // terminated or truncated: the world was reset in this step
  int8_t* outcomes = nullptr;           // index into OUTCOMES
  std::array<double*, kTerms> reward_terms{};  // in envs::kRewardTerms' order
  double* distances = nullptr;
  int32_t* steps = nullptr;             // the episode's steps at this step (before an autoreset)
  double* episode_returns = nullptr;    // the episode's return including this step
};

// The info dicts' keys, made once: a step builds two dicts of them, 64 world steps' work or less.
struct InfoKeys {
  py::str outcome{"outcome"}, reward_terms{"reward_terms"}, distance{"distance_to_goal"}, step{"step"},
      episode_return{"episode_return"}, final_obs{"final_obs"}, final_obs_mask{"_final_obs"},
      final_info{"final_info"}, final_info_mask{"_final_info"};
  std::array<py::str, 5> masks{py::str("_outcome"), py::str("_reward_terms"), py::str("_distance_to_goal"),
                               py::str("_step"), py::str("_episode_return")};
  std::array<py::str, kTerms> terms = [] {
    std::array<py::str, kTerms> names;
    for (size_t k = 0; k < kTerms; ++k) names[k] = py::str(std::string(envs::kRewardTerms[k].first));
    return names;
  }();
};

class VectorWorld {
 public:
  VectorWorld(int n, const std::string& config_json) {
    if (n < 1 || n > kMaxWorlds)
      throw py::value_error("VectorEnv: n (the number of worlds) must be in [1, " + std::to_string(kMaxWorlds) +
                            "], got " + std::to_string(n));
    const envs::EnvConfig config = config_from_json_text(config_json);
    const double obstacles = n * envs::episode_obstacle_bound(config);
    if (obstacles > kMaxObstaclesOfAllWorlds)
      throw py::value_error("VectorEnv: " + std::to_string(n) + " worlds of up to " +
                            base::short_text(envs::episode_obstacle_bound(config)) + " obstacles an episode would hold " +
                            base::short_text(obstacles) + ", more than the " + base::short_text(kMaxObstaclesOfAllWorlds) +
                            " a VectorEnv may (use fewer worlds, or a smaller or sparser world)");
    worlds_.reserve(n);
    // World i starts the RNG stream of seed i, so a first reset() without a seed is reset(seed=i).
    for (int i = 0; i < n; ++i) worlds_.emplace_back(config, static_cast<uint64_t>(i));
    returns_.assign(n, 0.0);
    config_json_ = config.to_json().dump();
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
    locked_without_gil(mutex_, [&] {
      for (int i = 0; i < n; ++i) {
        const envs::ResetResult r = seeds.empty() ? worlds_[i].reset() : worlds_[i].reset(seeds[i]);
        std::copy(r.observation.begin(), r.observation.end(), o + i * kObs);
        d[i] = r.info.distance_to_goal;
        returns_[i] = 0.0;
      }
      return 0;
    });
    py::dict info;
    info[keys_.distance] = distances;
    return py::make_tuple(obs, info);
  }

  py::tuple step(const FloatArray& actions) {
    const int n = size();
    check_rows(actions, n, kAct, "actions");
    py::array_t<float> obs = new_float_array({n, kObs}), final_obs = new_float_array({n, kObs});
    py::array_t<double> rewards(n), distances(n), returns(n);
    py::array_t<bool> terminated(n), truncated(n), done(n);
    py::array_t<int8_t> outcomes(n);
    py::array_t<int32_t> steps(n);
    std::vector<py::array_t<double>> terms;  // not a std::array: a default py::array_t is an allocated empty array
    terms.reserve(kTerms);
    StepOutputs out{obs.mutable_data(), final_obs.mutable_data(), rewards.mutable_data(),
                    terminated.mutable_data(), truncated.mutable_data(), done.mutable_data(),
                    outcomes.mutable_data(), {}, distances.mutable_data(), steps.mutable_data(),
                    returns.mutable_data()};
    for (size_t k = 0; k < kTerms; ++k) {
      terms.emplace_back(n);
      out.reward_terms[k] = terms.back().mutable_data();
    }
    const float* a = actions.data();
    locked_without_gil(mutex_, [&] {
      for (int i = 0; i < n; ++i) step_world(i, a + i * kAct, out);
      return 0;
    });
    py::dict reward_terms;
    for (size_t k = 0; k < kTerms; ++k) reward_terms[keys_.terms[k]] = terms[k];
    // Every row describes this step, before any autoreset. Gymnasium 1.x's same-step keys say the
    // same for the rows that ended: final_obs (every row filled: the s' of a replay buffer) and
    // final_info (the same arrays), each with its mask "_<key>" = done.
    py::dict info, final_info;
    const std::array<std::pair<const py::str&, py::handle>, 5> entries{
        {{keys_.outcome, outcomes}, {keys_.reward_terms, reward_terms}, {keys_.distance, distances},
         {keys_.step, steps}, {keys_.episode_return, returns}}};
    for (size_t k = 0; k < entries.size(); ++k) {
      info[entries[k].first] = entries[k].second;
      final_info[entries[k].first] = entries[k].second;
      final_info[keys_.masks[k]] = done;
    }
    info[keys_.final_obs] = final_obs;
    info[keys_.final_obs_mask] = done;
    info[keys_.final_info] = final_info;
    info[keys_.final_info_mask] = done;
    return py::make_tuple(obs, rewards, terminated, truncated, info);
  }

  std::string config_json() const { return config_json_; }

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
    out.done[i] = r.terminated || r.truncated;
    out.outcomes[i] = static_cast<int8_t>(r.info.outcome);
    for (size_t k = 0; k < kTerms; ++k) out.reward_terms[k][i] = r.info.reward.*envs::kRewardTerms[k].second;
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

  std::mutex mutex_;  // guards the worlds and their returns
  std::vector<envs::UavEnv> worlds_;
  std::vector<double> returns_;
  std::string config_json_;  // the worlds' settings, which never change
  InfoKeys keys_;            // Python objects: made and freed with the GIL held (construction, deallocation)
};

}  // namespace

void bind_vector_world(py::module_& m) {
  m.attr("VECTOR_ENV_MAX_WORLDS") = kMaxWorlds;
  py::class_<VectorWorld>(m, "VectorWorld", "n UAV worlds stepped together; sdnav.VectorEnv wraps it")
      .def(py::init<int, const std::string&>(), py::arg("n"), py::arg("config_json"))
      .def("__len__", &VectorWorld::size)
      .def("reset", &VectorWorld::reset, py::arg("seeds"))
      .def("step", &VectorWorld::step, py::arg("actions"))
      .def("config_json", &VectorWorld::config_json);
}

}  // namespace sdnav::python
