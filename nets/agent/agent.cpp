#include "nets/agent/agent.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/base/random_streams.h"
#include "core/loss.h"
#include "core/no_grad.h"
#include "core/ops.h"
#include "core/state_dict.h"
#include "core/state_reader.h"

namespace sdnav::nets {
namespace {

NetworkSpec actor_spec(const AgentConfig& c) {
  const int width = c.input_width(), state = c.actor_recurrent_width;
  return c.decomposed_actor ? sddpg_actor_spec(c.sddpg_actor, width, c.actor_norm, state)
                            : mlp_actor_spec(c.actor_hidden, width, c.actor_norm, state);
}

core::Tensor row_tensor(std::span<const float> input) {
  core::Matrix m(1, static_cast<core::Index>(input.size()));
  std::copy(input.begin(), input.end(), m.data());
  return core::Tensor(std::move(m));
}

core::Tensor critic_loss(const AgentConfig& c, const core::Tensor& q, const core::Tensor& target) {
  return c.critic_loss == CriticLoss::mse ? core::mse_loss(q, target) : core::smooth_l1_loss(q, target, c.smooth_l1_beta);
}

AgentConfig validated(AgentConfig config) {
  config.validate();
  return config;
}

// A learner's checkpoint entries: "<key>." the network, "<key>_target." its target, "<key>_adam."
// its optimiser.
void save_learner(const Agent::Learner& learner, core::TensorFile& file, const std::string& key) {
  core::save_state_dict(*learner.net, file, key + ".");
  core::save_state_dict(*learner.target, file, key + "_target.");
  core::save_state_dict(*learner.optimizer, file, key + "_adam.");
}

// A copy of `live` with the saved values of `key`; `live` itself is not touched.
Agent::Learner load_learner(const Agent::Learner& live, const core::TensorFile& file, const std::string& key) {
  Agent::Learner copy{live.net->clone(), live.target->clone(), nullptr};
  copy.optimizer = std::make_unique<core::Adam>(copy.net->parameters(), live.optimizer->options());
  core::load_state_dict(*copy.net, file, key + ".");
  core::load_state_dict(*copy.target, file, key + "_target.");
  core::load_state_dict(*copy.optimizer, file, key + "_adam.");
  return copy;
}

Agent::Learner make_learner(std::shared_ptr<Network> net, double lr) {
  Agent::Learner learner{std::move(net), nullptr, nullptr};
  learner.target = learner.net->clone();
  learner.optimizer = std::make_unique<core::Adam>(learner.net->parameters(), core::AdamOptions{.lr = float(lr)});
  return learner;
}

}  // namespace

Agent::Agent(AgentConfig config, uint64_t seed)
    : config_(validated(std::move(config))),
      init_rng_(base::stream_seed(seed, base::kInitStream)),
      explore_rng_(base::stream_seed(seed, base::kExploreStream)),
      smoothing_rng_(base::stream_seed(seed, base::kSmoothingStream)),
      ou_(envs::kActionSize, config_.ou),
      epsilon_(config_.epsilon_start) {
  actor_ = make_learner(std::make_shared<Network>(actor_spec(config_), init_rng_), config_.actor_lr);
  const int n_critics = config_.twin_critics ? 2 : 1;
  const int unread = config_.critic_reads_actor_state ? 0 : config_.actor_recurrent_width;
  const NetworkSpec critic = critic_spec(config_.critic_hidden, config_.input_width(), config_.critic_norm, unread);
  for (int i = 0; i < n_critics; ++i)
    critics_.push_back(make_learner(std::make_shared<Network>(critic, init_rng_), config_.critic_lr));
  // In float, as the target is computed: gamma^1 is exactly the float gamma of a one-step target.
  const float gamma = static_cast<float>(config_.gamma);
  for (int m = 0; m <= config_.n_step; ++m) bootstrap_discount_.push_back(std::pow(gamma, static_cast<float>(m)));
}

envs::Action Agent::act(std::span<const float> input, std::vector<float>* next_state) const {
  core::NoGradGuard no_grad;
  const Network::Step step = actor_.net->step({row_tensor(input)});
  const core::Matrix& a = step.output.value();
  envs::Action action;
  for (int i = 0; i < envs::kActionSize; ++i) action[i] = a(0, i);
  if (next_state && step.state.defined())
    next_state->assign(step.state.value().data(), step.state.value().data() + step.state.value().size());
  return action;
}

envs::Action Agent::explore(std::span<const float> input, std::vector<float>* next_state) {
  envs::Action action = act(input, next_state);
  const std::vector<double> noise = config_.noise == ExplorationNoise::ou ? ou_.sample(explore_rng_)
                                                          : gaussian_noise(envs::kActionSize, config_.gaussian_sigma,
                                                                           explore_rng_);
  for (int i = 0; i < envs::kActionSize; ++i)
    action[i] = std::clamp(static_cast<float>(action[i] + epsilon_ * noise[i]), -1.0f, 1.0f);
  return action;
}

void Agent::begin_episode() { ou_.reset(); }

void Agent::end_episode() {
  if (config_.decay_epsilon) epsilon_ = std::max(epsilon_ - config_.epsilon_decay, config_.epsilon_min);
}

core::Tensor Agent::q_target(const Batch& batch) {
  core::NoGradGuard no_grad;
  const core::Tensor next_obs(batch.next_observation);
  core::Tensor next_action = actor_.target->forward({next_obs});
  if (config_.target_noise > 0) {  // TD3's target policy smoothing
    core::Matrix eps(next_action.rows(), next_action.cols());
    const float clip = static_cast<float>(config_.target_noise_clip);
    for (Eigen::Index i = 0; i < eps.size(); ++i)
      eps.data()[i] = std::clamp(static_cast<float>(config_.target_noise * smoothing_rng_.normal()), -clip, clip);
    next_action = core::clamp(next_action + core::Tensor(std::move(eps)), -1.0f, 1.0f);
  }
  core::Tensor next_q = critics_[0].target->forward({next_obs, next_action});
  for (size_t i = 1; i < critics_.size(); ++i)  // clipped double-Q
    next_q = core::minimum(next_q, critics_[i].target->forward({next_obs, next_action}));
  core::Matrix discount(batch.not_terminated.rows(), 1);
  for (Eigen::Index i = 0; i < discount.rows(); ++i)
    discount(i, 0) = batch.not_terminated(i, 0) * bootstrap_discount_.at(static_cast<size_t>(batch.steps(i, 0)));
  return core::Tensor(batch.reward * static_cast<float>(config_.reward_scale)) + core::Tensor(std::move(discount)) * next_q;
}

float Agent::critic_step(const Batch& batch, const core::Tensor& target) {
  const core::Tensor obs(batch.observation), action(batch.action);
  float total = 0;
  for (Learner& critic : critics_) {
    core::Tensor loss = critic_loss(config_, critic.net->forward({obs, action}), target);
    critic.optimizer->zero_grad();
    loss.backward();
    critic.optimizer->step();
    total += loss.item();
  }
  return total / static_cast<float>(critics_.size());
}

core::Tensor Agent::actor_rows(const Batch& batch) {
  const core::Tensor obs(batch.observation);
  const int state_width = config_.actor_recurrent_width;
  if (state_width == 0) return obs;
  const auto seen = static_cast<core::Index>(config_.input_width() - state_width);
  const auto rows = batch.observation.rows();
  const auto steps = static_cast<int>(batch.history.size());
  // The start: the state stored with each row's oldest history row, or with the row itself.
  core::Matrix start(rows, state_width);
  for (core::Index b = 0; b < rows; ++b) {
    int oldest = 0;
    while (oldest < steps && batch.in_flight(b, oldest) == 0.0f) ++oldest;
    const core::Matrix& from = oldest < steps ? batch.history[oldest] : batch.observation;
    start.row(b) = from.row(b).tail(state_width);
  }
  // Rows whose history begins later keep their start state until it does (in_flight is 0 before).
  core::Tensor state(std::move(start));
  for (int j = 0; j < steps; ++j) {
    const core::Tensor row(batch.history[j]), in_flight(batch.in_flight.col(j));
    std::optional<core::NoGradGuard> burn_in;
    if (j < config_.actor_burn_in) burn_in.emplace();
    const core::Tensor next = actor_.net->next_state({core::concat({core::slice_cols(row, 0, seen), state})});
    state = next * in_flight + state * (1.0f - in_flight);
  }
  return core::concat({core::slice_cols(obs, 0, seen), state});
}

float Agent::actor_step(const Batch& batch) {
  const core::Tensor obs(batch.observation);
  const core::FrozenParameters frozen_critic(*critics_[0].net);  // only the actor learns here
  const core::Tensor rows = actor_rows(batch);
  const core::Tensor action = actor_.net->forward({rows});
  // The critic ranks the action on the recomputed state, as the flight would have it; only
  // through the action does its gradient reach the cell, which must not learn states the critic
  // merely likes better.
  const core::Tensor seen = config_.actor_recurrent_width > 0 ? rows.detach() : obs;
  core::Tensor loss = -core::mean(critics_[0].net->forward({seen, action}));
  if (config_.action_l2 > 0) loss = loss + core::mean(action * action) * static_cast<float>(config_.action_l2);
  actor_.optimizer->zero_grad();
  loss.backward();
  actor_.optimizer->step();
  return loss.item();
}

void Agent::soft_update_targets() {
  const float tau = static_cast<float>(config_.tau);
  core::soft_update(*actor_.net, *actor_.target, tau);
  for (const Learner& critic : critics_) core::soft_update(*critic.net, *critic.target, tau);
}

void Agent::set_training_progress(double done) {
  if (config_.lr_schedule == LearningRateSchedule::constant) return;
  const double scale = 1.0 - std::clamp(done, 0.0, 1.0) * (1.0 - config_.lr_final_fraction);
  actor_.optimizer->set_lr(static_cast<float>(config_.actor_lr * scale));
  for (Learner& critic : critics_) critic.optimizer->set_lr(static_cast<float>(config_.critic_lr * scale));
}

UpdateStats Agent::update(const Batch& batch) {
  UpdateStats stats;
  stats.critic_loss = critic_step(batch, q_target(batch));
  ++updates_;
  if (updates_ % config_.policy_delay == 0) {
    stats.actor_loss = actor_step(batch);
    soft_update_targets();
  }
  return stats;
}

std::string Agent::critic_key(size_t i) { return "critic" + std::to_string(i); }

std::vector<std::pair<std::string, const core::Matrix*>> Agent::all_parameters() const {
  std::vector<std::pair<std::string, const core::Matrix*>> out;
  auto add = [&out](const std::string& net, const core::Module& m) {
    for (const auto& [name, t] : m.named_parameters()) out.emplace_back(net + "." + name, &t.value());
  };
  add("actor", *actor_.net);
  add("actor_target", *actor_.target);
  for (size_t i = 0; i < critics_.size(); ++i) {
    add(critic_key(i), *critics_[i].net);
    add(critic_key(i) + "_target", *critics_[i].target);
  }
  return out;
}

void Agent::save_state(core::TensorFile& file, const std::string& prefix) const {
  save_learner(actor_, file, prefix + "actor");
  for (size_t i = 0; i < critics_.size(); ++i) save_learner(critics_[i], file, prefix + critic_key(i));
  file.metadata[prefix + "explore_rng"] = explore_rng_.state();
  file.metadata[prefix + "smoothing_rng"] = smoothing_rng_.state();
  file.metadata[prefix + "ou"] = nlohmann::json(ou_.value()).dump();
  file.metadata[prefix + "epsilon"] = nlohmann::json(epsilon_).dump();
  file.metadata[prefix + "updates"] = std::to_string(updates_);
}

// Every part is read into a copy first and the agent changes only after all of them read: a
// checkpoint that fails half-way leaves the agent as it was.
void Agent::load_state(const core::TensorFile& file, const std::string& prefix) {
  Learner actor = load_learner(actor_, file, prefix + "actor");
  std::vector<Learner> critics;
  for (size_t i = 0; i < critics_.size(); ++i) critics.push_back(load_learner(critics_[i], file, prefix + critic_key(i)));
  base::Rng explore_rng = explore_rng_, smoothing_rng = smoothing_rng_;
  explore_rng.set_state(file.meta(prefix + "explore_rng"));
  smoothing_rng.set_state(file.meta(prefix + "smoothing_rng"));
  OuNoise ou = ou_;
  const core::StateReader state(file, prefix);
  ou.set_value(state.get<std::vector<double>>("ou"));
  const auto epsilon = state.get<double>("epsilon");
  const auto updates = state.get<int64_t>("updates");

  actor_ = std::move(actor);
  critics_ = std::move(critics);
  explore_rng_ = explore_rng;
  smoothing_rng_ = smoothing_rng;
  ou_ = std::move(ou);
  epsilon_ = epsilon;
  updates_ = updates;
}

}  // namespace sdnav::nets
