// sdnav._sdnav.VectorWorld: n independent envs::UavEnv stepped by one call, arrays in and out,
// with one of Gymnasium 1.x's three autoreset modes (docs/python.md, "VectorEnv"). Each world
// owns its RNG, so a world's episodes do not depend on the other worlds. Every call runs under
// the object's own lock (bindings.h, locked), so Python threads may share one VectorWorld.
#include <algorithm>
#include <array>
#include <mutex>
#include <optional>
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

// When a world whose episode ended starts the next one (gymnasium.vector.AutoresetMode):
//   next_step  in the following step() call, which ignores that world's action and returns the
//              new episode's first observation with reward 0 (Gymnasium's default);
//   same_step  within the step that ended it: the returned row is the new episode's first, the
//              ended one's last is final_obs;
//   disabled   never: the caller resets it (reset with a mask) before stepping it again.
enum class Autoreset { next_step, same_step, disabled };

Autoreset autoreset_named(const std::string& value) {
  if (value == "NextStep") return Autoreset::next_step;
  if (value == "SameStep") return Autoreset::same_step;
  if (value == "Disabled") return Autoreset::disabled;
  throw py::value_error("VectorEnv: unknown autoreset mode '" + value + "'");
}

// Where one call's results go: numpy buffers, written in place by the worlds.
struct StepOutputs {
  float* observations = nullptr;        // n x kObs: the returned observation (after a same-step reset)
  float* final_observations = nullptr;  // n x kObs, same-step mode only: the step's own observation
  double* rewards = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  bool* done = nullptr;                 // terminated or truncated
  int8_t* outcomes = nullptr;           // index into OUTCOMES
  std::array<double*, kTerms> reward_terms{};  // in envs::kRewardTerms' order
  double* distances = nullptr;
  int32_t* steps = nullptr;             // the episode's steps at this step (0: a next-step reset)
  double* episode_returns = nullptr;    // the episode's return including this step
};

// The info dicts' keys, made once: a step builds one or two dicts of them.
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
  VectorWorld(int n, const std::string& config_json, const std::string& autoreset)
      : autoreset_(autoreset_named(autoreset)) {
    if (n < 1 || n > kMaxWorlds)
      throw py::value_error("VectorEnv: num_envs (the number of worlds) must be in [1, " + std::to_string(kMaxWorlds) +
                            "], got " + std::to_string(n));
    const envs::EnvConfig config = config_from_json_text(config_json);
    const double obstacles = n * envs::episode_obstacle_bound(config);
    if (obstacles > kMaxObstaclesOfAllWorlds)
      throw py::value_error("VectorEnv: " + std::to_string(n) + " worlds of up to " +
                            base::short_text(envs::episode_obstacle_bound(config)) + " obstacles an episode would hold " +
                            base::short_text(obstacles) + ", more than the " + base::short_text(kMaxObstaclesOfAllWorlds) +
                            " a VectorEnv may (use fewer worlds, or a smaller or sparser world)");
    worlds_.reserve(n);
    for (int i = 0; i < n; ++i) worlds_.emplace_back(config);  // seeded by the first reset
    returns_.assign(n, 0.0);
    pending_reset_.assign(n, false);
    last_observations_.assign(static_cast<size_t>(n) * kObs, 0.0f);
    last_distances_.assign(n, 0.0);
  }

  int size() const { return static_cast<int>(worlds_.size()); }

  // Resets the worlds of `mask` (every world when empty), world i with seeds[i] or, when that is
  // None, from its own stream; the rows of the others are their latest observations.
  py::tuple reset(const std::vector<std::optional<uint64_t>>& seeds, const std::vector<bool>& mask) {
    const int n = size();
    if (static_cast<int>(seeds.size()) != n || (!mask.empty() && static_cast<int>(mask.size()) != n))
      throw py::value_error("VectorEnv.reset needs one seed and mask entry per world (" + std::to_string(n) + ")");
    py::array_t<float> obs = new_float_array({n, kObs});
    py::array_t<double> distances(n);
    float* o = obs.mutable_data();
    double* d = distances.mutable_data();
    locked(mutex_, kGilFreeRows, [&] {  // a scene is drawn per world: many rows' work
      for (int i = 0; i < n; ++i) {
        if (!mask.empty() && !mask[i]) continue;
        const envs::ResetResult r = seeds[i] ? worlds_[i].reset(*seeds[i]) : worlds_[i].reset();
        std::copy(r.observation.begin(), r.observation.end(), last_observations_.begin() + i * kObs);
        last_distances_[i] = r.info.distance_to_goal;
        returns_[i] = 0.0;
        pending_reset_[i] = false;
      }
      std::copy(last_observations_.begin(), last_observations_.end(), o);
      std::copy(last_distances_.begin(), last_distances_.end(), d);
      return 0;
    });
    py::dict info;
    info[keys_.distance] = distances;
    return py::make_tuple(obs, info);
  }

  py::tuple step(py::handle action_values) {
    const int n = size();
    const FloatArray actions = real_numbers(action_values, "actions");
    check_rows(actions, n, kAct, "actions");
    const bool same_step = autoreset_ == Autoreset::same_step;
    py::array_t<float> obs = new_float_array({n, kObs});
    py::array_t<float> final_obs = same_step ? new_float_array({n, kObs}) : py::array_t<float>();
    py::array_t<double> rewards(n), distances(n), returns(n);
    py::array_t<bool> terminated(n), truncated(n), done(n);
    py::array_t<int8_t> outcomes(n);
    py::array_t<int32_t> steps(n);
    std::vector<py::array_t<double>> terms;  // not a std::array: a default py::array_t is an allocated empty array
    terms.reserve(kTerms);
    StepOutputs out{obs.mutable_data(), same_step ? final_obs.mutable_data() : nullptr, rewards.mutable_data(),
                    terminated.mutable_data(), truncated.mutable_data(), done.mutable_data(),
                    outcomes.mutable_data(), {}, distances.mutable_data(), steps.mutable_data(),
                    returns.mutable_data()};
    for (size_t k = 0; k < kTerms; ++k) {
      terms.emplace_back(n);
      out.reward_terms[k] = terms.back().mutable_data();
    }
    const float* a = actions.data();
    locked(mutex_, n, [&] {
      require_episodes();  // before any world moves: a refused call changes nothing
      for (int i = 0; i < n; ++i) step_world(i, a + i * kAct, out);
      return 0;
    });
    py::dict reward_terms;
    for (size_t k = 0; k < kTerms; ++k) reward_terms[keys_.terms[k]] = terms[k];
    // Every row describes this step (in same-step mode, before the reset). Gymnasium 1.x's
    // same-step keys say the same for the rows that ended: final_obs (every row filled: the s'
    // of a replay buffer) and final_info (the same arrays), each with its mask "_<key>" = done.
    py::dict info;
    const std::array<std::pair<const py::str&, py::handle>, 5> entries{
        {{keys_.outcome, outcomes}, {keys_.reward_terms, reward_terms}, {keys_.distance, distances},
         {keys_.step, steps}, {keys_.episode_return, returns}}};
    for (const auto& [key, value] : entries) info[key] = value;
    if (same_step) {
      py::dict final_info;
      for (size_t k = 0; k < entries.size(); ++k) {
        final_info[entries[k].first] = entries[k].second;
        final_info[keys_.masks[k]] = done;
      }
      info[keys_.final_obs] = final_obs;
      info[keys_.final_obs_mask] = done;
      info[keys_.final_info] = final_info;
      info[keys_.final_info_mask] = done;
    }
    return py::make_tuple(obs, rewards, terminated, truncated, info);
  }

  // Each world's RNG state, for pickling: a copy continues every world's stream.
  std::vector<std::string> random_state() {
    return locked(mutex_, size(), [&] {
      std::vector<std::string> states;
      for (const envs::UavEnv& w : worlds_) states.push_back(w.rng_state());
      return states;
    });
  }
  void set_random_state(const std::vector<std::string>& states) {
    if (static_cast<int>(states.size()) != size())
      throw py::value_error("VectorEnv: one RNG state per world (" + std::to_string(size()) + ") is needed");
    as_value_error([&] {
      return locked(mutex_, size(), [&] {
        for (size_t i = 0; i < states.size(); ++i) worlds_[i].set_rng_state(states[i]);
        return 0;
      });
    });
  }

 private:
  void require_episodes() const {
    for (int i = 0; i < size(); ++i)
      if (worlds_[i].episode_over() && !(autoreset_ == Autoreset::next_step && pending_reset_[i]))
        throw std::runtime_error(
            "VectorEnv.step: world " + std::to_string(i) +
            " has no episode in flight: call reset first (reset(), or reset(options={\"reset_mask\": mask}) for "
            "the worlds whose episodes ended, as autoreset_mode DISABLED asks)");
  }

  void step_world(int i, const float* action, const StepOutputs& out) {
    envs::UavEnv& world = worlds_[i];
    float* row = out.observations + i * kObs;
    if (pending_reset_[i]) {  // next-step mode: the episode that ended in the last call starts anew
      pending_reset_[i] = false;
      const envs::ResetResult r = world.reset();  // the world's own stream: as a single env's reset()
      returns_[i] = 0.0;
      record(i, r.observation, 0.0, false, false, envs::Outcome::none, {}, r.info.distance_to_goal, 0, out);
      return;
    }
    const envs::StepResult r = world.step({action[0], action[1], action[2]});
    static_assert(kAct == 3, "step_world builds the action from three components");
    returns_[i] += r.reward;
    record(i, r.observation, r.reward, r.terminated, r.truncated, r.info.outcome, r.info.reward,
           r.info.distance_to_goal, r.info.step, out);
    if (!(r.terminated || r.truncated)) return;
    if (autoreset_ == Autoreset::next_step) pending_reset_[i] = true;
    if (autoreset_ != Autoreset::same_step) return;
    const envs::ResetResult next = world.reset();
    returns_[i] = 0.0;
    std::copy(next.observation.begin(), next.observation.end(), row);
    std::copy(next.observation.begin(), next.observation.end(), last_observations_.begin() + i * kObs);
    last_distances_[i] = next.info.distance_to_goal;
  }

  // Row i of every output (and of the latest observations) from one world step or reset.
  void record(int i, const envs::Observation& observation, double reward, bool terminated, bool truncated,
              envs::Outcome outcome, const envs::RewardTerms& terms, double distance, int step,
              const StepOutputs& out) {
    std::copy(observation.begin(), observation.end(), out.observations + i * kObs);
    if (out.final_observations) std::copy(observation.begin(), observation.end(), out.final_observations + i * kObs);
    std::copy(observation.begin(), observation.end(), last_observations_.begin() + i * kObs);
    last_distances_[i] = distance;
    out.rewards[i] = reward;
    out.terminated[i] = terminated;
    out.truncated[i] = truncated;
    out.done[i] = terminated || truncated;
    out.outcomes[i] = static_cast<int8_t>(outcome);
    for (size_t k = 0; k < kTerms; ++k) out.reward_terms[k][i] = terms.*envs::kRewardTerms[k].second;
    out.distances[i] = distance;
    out.steps[i] = step;
    out.episode_returns[i] = returns_[i];
  }

  const Autoreset autoreset_;
  std::mutex mutex_;  // guards everything below
  std::vector<envs::UavEnv> worlds_;
  std::vector<double> returns_;
  std::vector<bool> pending_reset_;       // next-step mode: the world resets in the next step call
  std::vector<float> last_observations_;  // n x kObs: each world's latest observation, for masked resets
  std::vector<double> last_distances_;
  InfoKeys keys_;  // Python objects: made and freed with the GIL held (construction, deallocation)
};

}  // namespace

void bind_vector_world(py::module_& m) {
  m.attr("VECTOR_ENV_MAX_WORLDS") = kMaxWorlds;
  py::class_<VectorWorld>(m, "VectorWorld", "n UAV worlds stepped together; sdnav.VectorEnv wraps it")
      .def(py::init<int, const std::string&, const std::string&>(), py::arg("n"), py::arg("config_json"),
           py::arg("autoreset_mode"))
      .def("__len__", &VectorWorld::size)
      .def("reset", &VectorWorld::reset, py::arg("seeds"), py::arg("mask"))
      .def("step", &VectorWorld::step, py::arg("actions"))
      .def("random_state", &VectorWorld::random_state)
      .def("set_random_state", &VectorWorld::set_random_state, py::arg("states"));
}

}  // namespace sdnav::python
