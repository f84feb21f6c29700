// What an actor's outputs command, and the world action that carries it out.
//
// The world's action is always the paper's (eq. 1): a change of speed, heading and climb rate,
// each in [-1, 1] of its per-step maximum. An actor may instead output a *target speed*: a in
// [-1, 1] names the speed min_speed + (a + 1) / 2 (max_speed - min_speed), and the mapping sends
// the world the speed change that approaches it by at most max_speed_change, computed from the
// speed the UAV observes. At a hover, where every braking command of eq. (1) has the same effect,
// a target speed still moves with its output, so neither the critic's gradient nor the noise
// sits on a flat edge (docs/paper-notes.md, "Learning recipe").
//
// A *stoppable target* is a target speed whose top is the speed from which braking at
// max_speed_change stops the UAV within its range finders' range (envs::stopping_speed of D_r:
// 29.2 m/step for the paper's 100 m and 5 m/step) rather than max_speed: a policy that can never
// fly faster than its sensors can stop it from (docs/paper-notes.md, "Learning recipe").
//
// It is the policy's, not the world's: the trainer applies it between the actor and the world,
// the model file records it (`speed_action` metadata), and eval, act and Python apply it, so a
// model trained this way flies in the unchanged ENV-I..IV presets. The replay buffer holds the
// actor's own outputs.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "core/base/names.h"
#include "envs/env_config.h"
#include "envs/observation.h"

namespace sdnav::nets {

enum class SpeedAction { change, target, stoppable_target };
// The words a config file and a model file use (agent.speed_action, the `speed_action` metadata).
inline constexpr base::NameTable<SpeedAction, 3> kSpeedActionNames{{{"change", SpeedAction::change},
                                                                    {"target", SpeedAction::target},
                                                                    {"stoppable_target", SpeedAction::stoppable_target}}};

// An actor output in [-1, 1], NaN read as 0: how to_world and to_actor read every action.
float clamp_unit(float a);

class ActionMapping {
 public:
  ActionMapping() = default;  // change: the identity
  // The world's speed limits, its per-step speed change and (for a stoppable target) its range
  // finders' range give a target speed its meaning.
  ActionMapping(SpeedAction speed, const envs::EnvConfig& world);

  SpeedAction speed() const { return speed_; }
  // The world action for the actor's output `action` (clamped to [-1, 1], in place), at the
  // observed state `observation`.
  void to_world(const float* observation, float* action) const;
  envs::Action to_world(const envs::Observation& observation, envs::Action action) const {
    to_world(observation.data(), action.data());
    return action;
  }
  // The actor output that to_world maps to `world_action` (up to its clamp): how a helper's
  // flight enters the replay buffer in the actor's terms.
  envs::Action to_actor(const envs::Observation& observation, envs::Action world_action) const;

 private:
  SpeedAction speed_ = SpeedAction::change;
  envs::ObservationScales scales_;
  double min_speed_ = 0;
  double top_speed_ = 0;  // the speed an output of +1 names
  double max_speed_change_ = 0;
};

}  // namespace sdnav::nets
