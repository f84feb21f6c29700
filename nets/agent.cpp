#include "nets/agent.h"

#include <algorithm>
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
  const int width = actor_input_width(c.actor_memory);
  return c.decomposed_actor ? sddpg_actor_spec(c.sddpg_actor, width) : mlp_actor_spec(c.actor_hidden, width);
}

core::Tensor row_tensor(std::span<const float> input) {
  core::Matrix m(1, static_cast<core::Index>(input.size()));
  std::copy(input.begin(), input.end(), m.data());
  return core::Tensor(std::move(m));
}

core::Tensor critic_loss(const AgentConfig& c, const core::Tensor& q, const core::Tensor& target) {
  return c.critic_loss == CriticLoss::mse ? core::mse_loss(q, target) : core::smooth_l1_loss(q, target, c.smooth_l1_beta);
}

}  // namespace

Agent::Agent(AgentConfig config, uint64_t seed)
    : config_(std::move(config)),
      init_rng_(base::stream_seed(seed, base::kInitStream)),
      explore_rng_(base::stream_seed(seed, base::kExploreStream)),
      smoothing_rng_(base::stream_seed(seed, base::kSmoothingStream)),
      ou_(envs::kActionSize, config_.ou),
      epsilon_(config_.epsilon_start) {
  config_.validate();
  actor_ = std::make_shared<Network>(actor_spec(config_), init_rng_);
  actor_target_ = actor_->clone();
  actor_optimizer_ = std::make_unique<core::Adam>(actor_->parameters(), core::AdamOptions{.lr = float(config_.actor_lr)});
  const int n_critics = config_.twin_critics ? 2 : 1;
  const NetworkSpec critic = critic_spec(config_.critic_hidden, actor_input_width(config_.actor_memory));
  for (int i = 0; i < n_critics; ++i) {
    critics_.push_back(std::make_shared<Network>(critic, init_rng_));
    critic_targets_.push_back(critics_.back()->clone());
    critic_optimizers_.push_back(
        std::make_unique<core::Adam>(critics_.back()->parameters(), core::AdamOptions{.lr = float(config_.critic_lr)}));
  }
}

envs::Action Agent::act(std::span<const float> input) const {
  core::NoGradGuard no_grad;
  const core::Matrix a = actor_->forward({row_tensor(input)}).value();
  envs::Action action;
  for (int i = 0; i < envs::kActionSize; ++i) action[i] = a(0, i);
  return action;
}

envs::Action Agent::explore(std::span<const float> input) {
  envs::Action action = act(input);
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
  core::Tensor next_action = actor_target_->forward({next_obs});
  if (config_.target_noise > 0) {  // TD3's target policy smoothing
    core::Matrix eps(next_action.rows(), next_action.cols());
    const float clip = static_cast<float>(config_.target_noise_clip);
    for (Eigen::Index i = 0; i < eps.size(); ++i)
      eps.data()[i] = std::clamp(static_cast<float>(config_.target_noise * smoothing_rng_.normal()), -clip, clip);
    next_action = core::clamp(next_action + core::Tensor(std::move(eps)), -1.0f, 1.0f);
  }
  core::Tensor next_q = critic_targets_[0]->forward({next_obs, next_action});
  for (size_t i = 1; i < critic_targets_.size(); ++i)  // clipped double-Q
    next_q = core::minimum(next_q, critic_targets_[i]->forward({next_obs, next_action}));
  const core::Tensor discount(batch.not_terminated * static_cast<float>(config_.gamma));
  return core::Tensor(batch.reward * static_cast<float>(config_.reward_scale)) + discount * next_q;
}

float Agent::critic_step(const Batch& batch, const core::Tensor& target) {
  const core::Tensor obs(batch.observation), action(batch.action);
  float total = 0;
  for (size_t i = 0; i < critics_.size(); ++i) {
    core::Tensor loss = critic_loss(config_, critics_[i]->forward({obs, action}), target);
    critic_optimizers_[i]->zero_grad();
    loss.backward();
    critic_optimizers_[i]->step();
    total += loss.item();
  }
  return total / static_cast<float>(critics_.size());
}

float Agent::actor_step(const Batch& batch) {
  const core::Tensor obs(batch.observation);
  const core::FrozenParameters frozen_critic(*critics_[0]);  // only the actor learns here
  const core::Tensor action = actor_->forward({obs});
  core::Tensor loss = -core::mean(critics_[0]->forward({obs, action}));
  if (config_.action_l2 > 0) loss = loss + core::mean(action * action) * static_cast<float>(config_.action_l2);
  actor_optimizer_->zero_grad();
  loss.backward();
  actor_optimizer_->step();
  return loss.item();
}

void Agent::soft_update_targets() {
  const float tau = static_cast<float>(config_.tau);
  core::soft_update(*actor_, *actor_target_, tau);
  for (size_t i = 0; i < critics_.size(); ++i) core::soft_update(*critics_[i], *critic_targets_[i], tau);
}

void Agent::set_training_progress(double done) {
  if (config_.lr_schedule == LearningRateSchedule::constant) return;
  const double scale = 1.0 - std::clamp(done, 0.0, 1.0) * (1.0 - config_.lr_final_fraction);
  actor_optimizer_->set_lr(static_cast<float>(config_.actor_lr * scale));
  for (auto& optimizer : critic_optimizers_) optimizer->set_lr(static_cast<float>(config_.critic_lr * scale));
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

std::vector<std::pair<std::string, const core::Matrix*>> Agent::all_parameters() const {
  std::vector<std::pair<std::string, const core::Matrix*>> out;
  auto add = [&out](const std::string& net, const core::Module& m) {
    for (const auto& [name, t] : m.named_parameters()) out.emplace_back(net + "." + name, &t.value());
  };
  add("actor", *actor_);
  add("actor_target", *actor_target_);
  for (size_t i = 0; i < critics_.size(); ++i) {
    add("critic" + std::to_string(i), *critics_[i]);
    add("critic" + std::to_string(i) + "_target", *critic_targets_[i]);
  }
  return out;
}

void Agent::save_state(core::TensorFile& file, const std::string& prefix) const {
  core::save_state_dict(*actor_, file, prefix + "actor.");
  core::save_state_dict(*actor_target_, file, prefix + "actor_target.");
  core::save_state_dict(*actor_optimizer_, file, prefix + "actor_adam.");
  for (size_t i = 0; i < critics_.size(); ++i) {
    const std::string c = prefix + "critic" + std::to_string(i);
    core::save_state_dict(*critics_[i], file, c + ".");
    core::save_state_dict(*critic_targets_[i], file, c + "_target.");
    core::save_state_dict(*critic_optimizers_[i], file, c + "_adam.");
  }
  file.metadata[prefix + "explore_rng"] = explore_rng_.state();
  file.metadata[prefix + "smoothing_rng"] = smoothing_rng_.state();
  file.metadata[prefix + "ou"] = nlohmann::json(ou_.value()).dump();
  file.metadata[prefix + "epsilon"] = nlohmann::json(epsilon_).dump();
  file.metadata[prefix + "updates"] = std::to_string(updates_);
}

void Agent::load_state(const core::TensorFile& file, const std::string& prefix) {
  core::load_state_dict(*actor_, file, prefix + "actor.");
  core::load_state_dict(*actor_target_, file, prefix + "actor_target.");
  core::load_state_dict(*actor_optimizer_, file, prefix + "actor_adam.");
  for (size_t i = 0; i < critics_.size(); ++i) {
    const std::string c = prefix + "critic" + std::to_string(i);
    core::load_state_dict(*critics_[i], file, c + ".");
    core::load_state_dict(*critic_targets_[i], file, c + "_target.");
    core::load_state_dict(*critic_optimizers_[i], file, c + "_adam.");
  }
  explore_rng_.set_state(file.meta(prefix + "explore_rng"));
  smoothing_rng_.set_state(file.meta(prefix + "smoothing_rng"));
  const core::StateReader state(file, prefix);
  ou_.set_value(state.get<std::vector<double>>("ou"));
  state.read("epsilon", epsilon_);
  state.read("updates", updates_);
}

}  // namespace sdnav::nets
