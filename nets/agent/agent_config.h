// Every setting of the learning side, with Table II's values as defaults.
//
// SDDPG-NAV, DDPG and TD3 are three configurations of one agent: the switches below (decomposed
// actor, critic loss, noise kind and decay, twin critics, policy delay, target smoothing) are what
// distinguish them, so each ingredient can also be ablated on its own. Which switches an algorithm
// sets is its file's business (nets/agent/algorithms/, registered in nets/agent/algorithm.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/names.h"
#include "core/base/setting_range.h"

#include "nets/agent/action_mapping.h"
#include "nets/agent/algorithm.h"
#include "nets/memory/actor_memory.h"
#include "nets/agent/network.h"
#include "nets/agent/noise.h"

namespace sdnav::nets {

enum class CriticLoss { smooth_l1, mse };  // eq. (9) | eq. (6)
enum class ExplorationNoise { ou, gaussian };
// How the learning rates move over a run: "constant" (the paper's), or "linear", from actor_lr and
// critic_lr at the first episode to lr_final_fraction of them at the last.
enum class LearningRateSchedule { constant, linear };

// The words a config file, a model file and the command line use for them.
inline constexpr base::NameTable<CriticLoss, 2> kCriticLossNames{
    {{"smooth_l1", CriticLoss::smooth_l1}, {"mse", CriticLoss::mse}}};
inline constexpr base::NameTable<ExplorationNoise, 2> kExplorationNoiseNames{
    {{"ou", ExplorationNoise::ou}, {"gaussian", ExplorationNoise::gaussian}}};
inline constexpr base::NameTable<LearningRateSchedule, 2> kLearningRateScheduleNames{
    {{"constant", LearningRateSchedule::constant}, {"linear", LearningRateSchedule::linear}}};

// The layer widths a config may ask for (agent.*_hidden); `sdnav bench update --hidden` too.
inline constexpr base::SettingRange kLayerWidthRange = base::SettingRange::closed(1, 4096).whole_numbers();

struct AgentConfig {
  std::string algorithm = "sddpg";  // a registered algorithm's name (nets/agent/algorithm.h)

  // Networks (§III-B, Fig. 4). The global network's and the critic's hidden sizes are not in the
  // paper; 64-64 is the anchors' reference shape (docs/paper-notes.md).
  bool decomposed_actor = true;
  SddpgActorSizes sddpg_actor;
  std::vector<int> actor_hidden{64, 64};  // the single MLP actor when decomposed_actor is false
  std::vector<int> critic_hidden{64, 64};
  // A LayerNorm after each hidden layer, before its activation (nets/agent/network.h, HiddenNorm), in
  // every block of the actor and in the critics: none in the paper.
  HiddenNorm actor_norm = HiddenNorm::none;
  HiddenNorm critic_norm = HiddenNorm::none;
  // What the actor's speed output commands (nets/agent/action_mapping.h): "change", eq. (1)'s Δv (the
  // paper), or "target", a speed the mapping approaches. The world's action is eq. (1)'s either way.
  SpeedAction speed_action = SpeedAction::change;
  // m: the goal distance the actor and critic see is clipped here (nets/agent/observation_mapping.h);
  // 0 = none, the paper's.
  double goal_distance_limit = 0;
  // What the actor and critic see besides the observation (nets/memory/actor_memory.h): "none" (the
  // paper) or "previous_action", the action the policy sent at the previous step.
  std::string actor_memory = "none";
  // A recurrent actor (nets/agent/network.h): a GRU cell of this width before the actor's blocks,
  // its state carried through a flight (nets/memory/actor_memory.h) and stored with the rows it
  // was acted on; 0 = none, the paper's. Its update unrolls the cell over the
  // actor_sequence_length rows of the flight before each sampled one (fewer at the episode's
  // start), from the state stored with the first, the first actor_burn_in of them without gradient
  // (R2D2's stored state and burn-in, Kapturowski et al. 2019). The critic is blind to the state
  // unless critic_reads_actor_state: one that reads it learns on states older actors made, and
  // measured 15 points worse in WALLS-SPARSE (docs/results.md), though a blind one ranks actions
  // on what the row shows alone.
  int actor_recurrent_width = 0;
  int actor_sequence_length = 8;
  int actor_burn_in = 0;
  bool critic_reads_actor_state = false;

  // Optimisation (Table II).
  double actor_lr = 4e-4;
  double critic_lr = 4e-3;
  LearningRateSchedule lr_schedule = LearningRateSchedule::constant;
  double lr_final_fraction = 0.1;  // of actor_lr and critic_lr at the last episode, under "linear"
  double gamma = 0.99;
  // Steps per stored transition (nets/agent/n_step_returns.h): 1, the paper's one-step target.
  int n_step = 1;
  int batch_size = 128;
  int64_t replay_capacity = 1'000'000;
  double tau = 1e-3;
  CriticLoss critic_loss = CriticLoss::smooth_l1;
  double smooth_l1_beta = 1.0;
  // Multiplies every reward before it enters the critic's target, so Q is learnt in units the
  // network and smooth L1 suit; the policy it ranks is unchanged (docs/paper-notes.md). 1 = paper.
  double reward_scale = 1.0;
  // Adds action_l2 * mean(a²) to the actor's loss (a = the tanh output; in the critic's reward units,
  // after reward_scale), as HER's DDPG does: it keeps the actor out of tanh saturation, where
  // ∂Q/∂a reaches it through a vanishing tanh'. 0 = paper.
  double action_l2 = 0.0;
  int64_t learning_starts = 128;  // transitions stored before the first update
  int updates_per_step = 1;       // Algorithm 1: one minibatch per environment step

  // Exploration (eq. 10, Algorithm 1 line 23).
  ExplorationNoise noise = ExplorationNoise::ou;
  OuNoiseOptions ou;
  double gaussian_sigma = 0.1;
  bool decay_epsilon = true;  // false: epsilon stays at epsilon_start
  double epsilon_start = 0.7;
  double epsilon_decay = 0.002;  // subtracted once per episode
  double epsilon_min = 0.001;

  // TD3 (Fujimoto et al. 2018).
  bool twin_critics = false;
  int policy_delay = 1;
  double target_noise = 0.0;  // std of the target policy smoothing noise; 0 = off
  double target_noise_clip = 0.5;

  // The defaults of one registered algorithm: Table II's settings with its switches set
  // (nets/agent/algorithms/); another name throws naming the known ones.
  static AgentConfig defaults(std::string_view algorithm);
  nlohmann::json to_json() const;
  // Keys absent from `j` keep `base`'s value; an unknown key or a bad value throws naming it.
  static AgentConfig from_json(const nlohmann::json& j, const AgentConfig& defaults);
  void validate() const;
  // The columns of the rows the actor reads and the replay buffer stores: the observation, the
  // memory's, then a recurrent actor's state.
  int input_width() const { return actor_input_width(actor_memory) + actor_recurrent_width; }
};

}  // namespace sdnav::nets
