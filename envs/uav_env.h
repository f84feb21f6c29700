// The UAV navigation world with a Gymnasium-shaped API: reset(seed) -> (observation, info),
// step(action) -> (observation, reward, terminated, truncated, info).
//
// Each reset draws a new scene and task from the env's own RNG; reset(scene) replays a saved task.
// A step applies eq. (1), moves along the swept segment p_t -> p_{t+1} (stopping at the first contact
// with an obstacle, the ground or the world's boundary, or at entry into the arrival sphere),
// refreshes a dynamic scene every refresh_interval steps, reads the range finders and computes the
// reward of eq. (11-13) plus the terminal terms.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "envs/env_config.h"
#include "envs/observation.h"
#include "envs/outcome.h"
#include "envs/reward.h"
#include "envs/scene.h"
#include "envs/spatial_grid.h"

namespace sdnav::envs {

// The UAV's state after eq. (1).
struct UavState {
  Vec3 position;
  double heading = 0;  // rad, from the +x axis, in (-π, π]
  double speed = 0;    // m/step
  double climb = 0;    // m/step (ω)
};

struct StepInfo {
  Outcome outcome = Outcome::none;
  Contact contact = Contact::none;  // what a collision hit
  RewardTerms reward;
  double distance_to_goal = 0;  // m, 3-D
  int step = 0;                 // steps taken so far in this episode
  UavState uav;
  std::array<double, kRangeFinderCount> ranges{};  // m
  bool refreshed = false;       // the obstacles were re-sampled before this observation
};

struct ResetResult {
  Observation observation;
  StepInfo info;
};

struct StepResult {
  Observation observation;
  double reward = 0;
  bool terminated = false;  // success, collision, or d_t > d_0
  bool truncated = false;   // step limit reached (outcome stray)
  StepInfo info;
};

class UavEnv {
 public:
  explicit UavEnv(EnvConfig config, uint64_t seed = 0);

  ResetResult reset(uint64_t seed);  // reseed, then a new scene and task
  ResetResult reset();               // a new scene and task from the env's RNG stream
  // Replays a saved task (world size, range finders, start, goal and obstacle sets from `scene`;
  // everything else from the config). Refreshes beyond the saved sets are drawn from the RNG.
  // The scene's world settings hold until the next reset(seed) / reset(), which restore the
  // configuration given to the constructor.
  ResetResult reset(const Scene& scene);
  StepResult step(const Action& action);  // components clamped to [-1, 1]

  const EnvConfig& config() const { return config_; }  // the settings of the current episode
  std::string rng_state() const { return rng_.state(); }
  void set_rng_state(const std::string& state) { rng_.set_state(state); }

  // The current episode's scene: every obstacle set used so far, for scene.json and figures.
  const Scene& scene() const { return scene_; }
  const std::vector<Obstacle>& obstacles() const { return scene_.obstacle_sets[active_set_].obstacles; }
  const UavState& uav() const { return uav_; }
  int steps() const { return step_; }
  bool episode_over() const { return done_; }

 private:
  ResetResult begin_episode();
  void activate_set(size_t index);
  void refresh_obstacles();
  bool maybe_refresh();
  struct Hit {
    double distance;  // +infinity when nothing is hit
    Contact what;
    static Hit nothing() { return {std::numeric_limits<double>::infinity(), Contact::none}; }
  };
  // How a move ends: the fraction of it flown, and why it stopped short (none: it did not).
  struct MoveEnd {
    Outcome outcome = Outcome::none;
    Contact contact = Contact::none;
    double travelled = 1.0;
  };
  Vec3 apply_action(const Action& action);
  MoveEnd end_of_move(const Vec3& from, const Vec3& to) const;
  // Distance along the unit direction `dir` from `from` to the first obstacle, the ground or the
  // world's boundary, or +infinity if none within `length`.
  Hit first_contact(Vec3 from, Vec3 dir, double length) const;
  void update_heading_trig();
  // The range finder readings; `nearest_for_reward` gets r_obs's min_i d_i (without the walls'
  // readings when walls_in_obstacle_reward is off).
  std::array<double, kRangeFinderCount> read_ranges(double* nearest_for_reward = nullptr) const;
  double approach_distance() const;  // d_t of r_tag
  Observation observe(const std::array<double, kRangeFinderCount>& ranges) const;
  StepInfo make_info(const std::array<double, kRangeFinderCount>& ranges) const;

  EnvConfig base_config_;  // as constructed
  EnvConfig config_;       // in force: base_config_ with a replayed scene's world settings
  base::Rng rng_;
  Scene scene_;
  SpatialGrid grid_;
  size_t active_set_ = 0;
  UavState uav_;
  int step_ = 0;
  bool done_ = true;
  bool replaying_ = false;
  double previous_distance_ = 0;  // d_t of r_tag before the next move
  double previous_nearest_ = 0;   // r_obs's min_i d_i before the next move
  double heading_cos_ = 1, heading_sin_ = 0;  // of uav_.heading, shared by the move and the rays
  std::array<double, kRangeFinderCount> angle_cos_{}, angle_sin_{};  // of the range finder angles
};

}  // namespace sdnav::envs
