#include "nets/agent_config.h"

#include <cmath>

#include "core/base/number_text.h"
#include "core/base/settings_reader.h"

namespace sdnav::nets {

AgentConfig AgentConfig::defaults(const std::string& algorithm) {
  AgentConfig c;
  c.algorithm = algorithm;
  if (algorithm == "sddpg") return c;
  // The baselines share Table II's optimisation settings, so that the comparison isolates what
  // the paper claims (decomposition, smooth L1, decayed noise); their own papers' ingredients:
  c.decomposed_actor = false;
  c.critic_loss = "mse";
  c.decay_epsilon = false;
  c.epsilon_start = 1.0;
  if (algorithm == "ddpg") return c;  // OU(0.15, 0.2), Lillicrap et al. 2016
  if (algorithm == "td3") {           // Fujimoto et al. 2018
    c.noise = "gaussian";
    c.gaussian_sigma = 0.1;
    c.twin_critics = true;
    c.policy_delay = 2;
    c.target_noise = 0.2;
    c.target_noise_clip = 0.5;
    return c;
  }
  throw std::runtime_error("unknown algorithm \"" + algorithm + "\" (expected sddpg, ddpg or td3)");
}

nlohmann::json AgentConfig::to_json() const {
  return {
      {"algorithm", algorithm},
      {"decomposed_actor", decomposed_actor},
      {"sddpg_actor",
       {{"obstacle_hidden", sddpg_actor.obstacle_hidden},
        {"target_hidden", sddpg_actor.target_hidden},
        {"branch_output", sddpg_actor.branch_output},
        {"global_hidden", sddpg_actor.global_hidden},
        {"target_branch_sees_internal", sddpg_actor.target_branch_sees_internal}}},
      {"actor_hidden", actor_hidden},
      {"critic_hidden", critic_hidden},
      {"actor_lr", actor_lr},
      {"critic_lr", critic_lr},
      {"gamma", gamma},
      {"batch_size", batch_size},
      {"replay_capacity", replay_capacity},
      {"tau", tau},
      {"critic_loss", critic_loss},
      {"smooth_l1_beta", smooth_l1_beta},
      {"reward_scale", reward_scale},
      {"action_l2", action_l2},
      {"learning_starts", learning_starts},
      {"updates_per_step", updates_per_step},
      {"noise", noise},
      {"ou", {{"theta", ou.theta}, {"sigma", ou.sigma}, {"mu", ou.mu}}},
      {"gaussian_sigma", gaussian_sigma},
      {"decay_epsilon", decay_epsilon},
      {"epsilon_start", epsilon_start},
      {"epsilon_decay", epsilon_decay},
      {"epsilon_min", epsilon_min},
      {"twin_critics", twin_critics},
      {"policy_delay", policy_delay},
      {"target_noise", target_noise},
      {"target_noise_clip", target_noise_clip},
  };
}

AgentConfig AgentConfig::from_json(const nlohmann::json& j, const AgentConfig& defaults) {
  AgentConfig c = defaults;
  base::SettingsReader r(j, "agent");
  r.read("algorithm", c.algorithm);
  r.read("decomposed_actor", c.decomposed_actor);
  base::SettingsReader sub(r.child("sddpg_actor"), "agent.sddpg_actor");
  sub.read("obstacle_hidden", c.sddpg_actor.obstacle_hidden);
  sub.read("target_hidden", c.sddpg_actor.target_hidden);
  sub.read("branch_output", c.sddpg_actor.branch_output);
  sub.read("global_hidden", c.sddpg_actor.global_hidden);
  sub.read("target_branch_sees_internal", c.sddpg_actor.target_branch_sees_internal);
  sub.finish();
  r.read("actor_hidden", c.actor_hidden);
  r.read("critic_hidden", c.critic_hidden);
  r.read("actor_lr", c.actor_lr);
  r.read("critic_lr", c.critic_lr);
  r.read("gamma", c.gamma);
  r.read("batch_size", c.batch_size);
  r.read("replay_capacity", c.replay_capacity);
  r.read("tau", c.tau);
  r.read("critic_loss", c.critic_loss);
  r.read("smooth_l1_beta", c.smooth_l1_beta);
  r.read("reward_scale", c.reward_scale);
  r.read("action_l2", c.action_l2);
  r.read("learning_starts", c.learning_starts);
  r.read("updates_per_step", c.updates_per_step);
  r.read("noise", c.noise);
  base::SettingsReader ou(r.child("ou"), "agent.ou");
  ou.read("theta", c.ou.theta);
  ou.read("sigma", c.ou.sigma);
  ou.read("mu", c.ou.mu);
  ou.finish();
  r.read("gaussian_sigma", c.gaussian_sigma);
  r.read("decay_epsilon", c.decay_epsilon);
  r.read("epsilon_start", c.epsilon_start);
  r.read("epsilon_decay", c.epsilon_decay);
  r.read("epsilon_min", c.epsilon_min);
  r.read("twin_critics", c.twin_critics);
  r.read("policy_delay", c.policy_delay);
  r.read("target_noise", c.target_noise);
  r.read("target_noise_clip", c.target_noise_clip);
  r.finish();
  c.validate();
  return c;
}

namespace {

void require_sizes(const std::vector<int>& sizes, const std::string& key) {
  base::require_setting(!sizes.empty(), "agent." + key, "a list of one or more layer sizes", "[]");
  for (int s : sizes) base::require_setting(s > 0 && s <= 4096, "agent." + key, "layer sizes in 1..4096", std::to_string(s));
}

}  // namespace

void AgentConfig::validate() const {
  base::require_setting(algorithm == "sddpg" || algorithm == "ddpg" || algorithm == "td3", "agent.algorithm",
                  "sddpg, ddpg or td3", algorithm);
  require_sizes(sddpg_actor.obstacle_hidden, "sddpg_actor.obstacle_hidden");
  require_sizes(sddpg_actor.target_hidden, "sddpg_actor.target_hidden");
  require_sizes(sddpg_actor.global_hidden, "sddpg_actor.global_hidden");
  base::require_setting(sddpg_actor.branch_output > 0, "agent.sddpg_actor.branch_output", "> 0",
                  std::to_string(sddpg_actor.branch_output));
  require_sizes(actor_hidden, "actor_hidden");
  require_sizes(critic_hidden, "critic_hidden");
  auto positive_finite = [](double v) { return std::isfinite(v) && v > 0; };
  base::require_setting(positive_finite(actor_lr), "agent.actor_lr", "> 0", base::json_text(actor_lr));
  base::require_setting(positive_finite(critic_lr), "agent.critic_lr", "> 0", base::json_text(critic_lr));
  base::require_setting(gamma >= 0 && gamma <= 1, "agent.gamma", "in [0, 1]", base::json_text(gamma));
  base::require_setting(batch_size > 0, "agent.batch_size", "> 0", std::to_string(batch_size));
  base::require_setting(replay_capacity >= batch_size, "agent.replay_capacity", ">= batch_size",
                  std::to_string(replay_capacity));
  base::require_setting(tau > 0 && tau <= 1, "agent.tau", "in (0, 1]", base::json_text(tau));
  base::require_setting(critic_loss == "smooth_l1" || critic_loss == "mse", "agent.critic_loss", "smooth_l1 or mse",
                  critic_loss);
  base::require_setting(positive_finite(smooth_l1_beta), "agent.smooth_l1_beta", "> 0", base::json_text(smooth_l1_beta));
  base::require_setting(positive_finite(reward_scale), "agent.reward_scale", "> 0", base::json_text(reward_scale));
  base::require_setting(std::isfinite(action_l2) && action_l2 >= 0, "agent.action_l2", ">= 0", base::json_text(action_l2));
  base::require_setting(learning_starts >= batch_size, "agent.learning_starts", ">= batch_size",
                  std::to_string(learning_starts));
  base::require_setting(updates_per_step >= 0, "agent.updates_per_step", ">= 0", std::to_string(updates_per_step));
  base::require_setting(noise == "ou" || noise == "gaussian", "agent.noise", "ou or gaussian", noise);
  base::require_setting(ou.theta >= 0 && ou.theta <= 1, "agent.ou.theta", "in [0, 1]", base::json_text(ou.theta));
  base::require_setting(ou.sigma >= 0 && std::isfinite(ou.sigma), "agent.ou.sigma", ">= 0", base::json_text(ou.sigma));
  base::require_setting(std::isfinite(ou.mu), "agent.ou.mu", "finite", base::json_text(ou.mu));
  base::require_setting(gaussian_sigma >= 0 && std::isfinite(gaussian_sigma), "agent.gaussian_sigma", ">= 0",
                  base::json_text(gaussian_sigma));
  base::require_setting(epsilon_start >= 0 && epsilon_start <= 10, "agent.epsilon_start", "in [0, 10]", base::json_text(epsilon_start));
  base::require_setting(epsilon_decay >= 0 && epsilon_decay <= 1, "agent.epsilon_decay", "in [0, 1]", base::json_text(epsilon_decay));
  base::require_setting(epsilon_min >= 0 && epsilon_min <= epsilon_start, "agent.epsilon_min", "in [0, epsilon_start]",
                  base::json_text(epsilon_min));
  base::require_setting(policy_delay >= 1, "agent.policy_delay", ">= 1", std::to_string(policy_delay));
  base::require_setting(target_noise >= 0 && std::isfinite(target_noise), "agent.target_noise", ">= 0", base::json_text(target_noise));
  base::require_setting(target_noise_clip >= 0 && std::isfinite(target_noise_clip), "agent.target_noise_clip", ">= 0",
                  base::json_text(target_noise_clip));
}

}  // namespace sdnav::nets
