// The actor-critic agent of SDDPG-NAV, DDPG and TD3 (Algorithm 1, lines 10-22).
//
// One class for all three: AgentConfig decides the actor's shape, the critic loss, the noise, twin
// critics, the policy delay and target smoothing. The agent owns its networks, optimisers and
// its two random streams (exploration, target smoothing); the replay buffer and the world belong
// to the training loop.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/optim.h"
#include "core/safetensors.h"
#include "envs/observation.h"
#include "nets/agent/agent_config.h"
#include "nets/agent/network.h"
#include "nets/agent/noise.h"
#include "nets/agent/replay_buffer.h"

namespace sdnav::nets {

struct UpdateStats {
  float critic_loss = 0;
  std::optional<float> actor_loss;  // absent on steps where a delayed actor does not update
};

class Agent {
 public:
  Agent(AgentConfig config, uint64_t seed);

  // The deterministic policy mu(s), in [-1, 1]^3, on one input row: the observation as the actor
  // sees it, then what it remembers and a recurrent actor's state (config().input_width() columns
  // in all). A recurrent actor's next state goes to `next_state` when given.
  envs::Action act(std::span<const float> input, std::vector<float>* next_state = nullptr) const;
  // mu(s) + epsilon * N, clipped to [-1, 1]^3 (eq. 10).
  envs::Action explore(std::span<const float> input, std::vector<float>* next_state = nullptr);
  void begin_episode();  // a fresh noise process
  void end_episode();    // epsilon <- max(epsilon - decay, min)
  // The learning rates of lr_schedule at `done` of the run's episodes finished (in [0, 1]); the
  // trainer sets them before every episode, so a resumed run takes them up again exactly.
  void set_training_progress(double done);

  // One gradient step on a minibatch: critic(s), then (every policy_delay steps) actor and targets.
  // A recurrent actor's batch carries each row's history (ReplayBuffer::sample's `history`,
  // history_length() rows).
  UpdateStats update(const Batch& batch);
  int history_length() const { return config_.actor_recurrent_width > 0 ? config_.actor_sequence_length : 0; }

  const AgentConfig& config() const { return config_; }
  double epsilon() const { return epsilon_; }
  const Network& actor() const { return *actor_.net; }
  // The Polyak average of the actor (τ per update): the frozen policy that flies better.
  const Network& actor_target() const { return *actor_.target; }
  // Every parameter tensor of every network, named "<net>.<param>", for the divergence check.
  std::vector<std::pair<std::string, const core::Matrix*>> all_parameters() const;

  // Checkpoint: every piece of state that continues training exactly. load_state changes nothing
  // when it throws (a missing, misshapen or malformed entry).
  void save_state(core::TensorFile& file, const std::string& prefix) const;
  void load_state(const core::TensorFile& file, const std::string& prefix);

  // A network with its Polyak target and its optimiser: what is trained, saved and restored together.
  struct Learner {
    std::shared_ptr<Network> net, target;
    std::unique_ptr<core::Adam> optimizer;
  };

 private:
  core::Tensor q_target(const Batch& batch);
  float critic_step(const Batch& batch, const core::Tensor& target);
  float actor_step(const Batch& batch);
  // The rows the actor's update reads: the batch's, with a recurrent actor's state recomputed by
  // the cell over each row's history from the state stored with the oldest (gradients through all
  // but the burn-in steps).
  core::Tensor actor_rows(const Batch& batch);
  void soft_update_targets();
  static std::string critic_key(size_t i);  // "critic<i>": its parameters' and checkpoint entries' name

  AgentConfig config_;
  base::Rng init_rng_, explore_rng_, smoothing_rng_;
  Learner actor_;
  std::vector<Learner> critics_;  // one, or two for TD3
  OuNoise ou_;
  double epsilon_;
  int64_t updates_ = 0;
  // gamma^m for a transition spanning m steps, m = 0..n_step (nets/agent/n_step_returns.h).
  std::vector<float> bootstrap_discount_;
};

}  // namespace sdnav::nets
