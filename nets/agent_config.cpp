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
  c.critic_loss = CriticLoss::mse;
  c.decay_epsilon = false;
  c.epsilon_start = 1.0;
  if (algorithm == "ddpg") return c;  // OU(0.15, 0.2), Lillicrap et al. 2016
  if (algorithm == "td3") {           // Fujimoto et al. 2018
    c.noise = ExplorationNoise::gaussian;
    c.gaussian_sigma = 0.1;
    c.twin_critics = true;
    c.policy_delay = 2;
    c.target_noise = 0.2;
    c.target_noise_clip = 0.5;
    return c;
  }
  throw std::runtime_error("unknown algorithm \"" + algorithm + "\" (expected sddpg, ddpg or td3)");
}

namespace {

// One list of the settings serves to_json and from_json (and so the unknown-key check), so a new
// setting is added here and in validate(). The visitor `v` is called as
//   v(key, field)                 a number, a flag, a word or a list
//   v(key, field, names)          one of a few words, held as an enum
//   v.section(key, body)          a nested object; body(v') visits its settings
template <class Config, class Visitor>
void visit_settings(Config& c, Visitor& v) {
  v("algorithm", c.algorithm);
  v("decomposed_actor", c.decomposed_actor);
  v.section("sddpg_actor", [&](auto& s) {
    s("obstacle_hidden", c.sddpg_actor.obstacle_hidden);
    s("target_hidden", c.sddpg_actor.target_hidden);
    s("branch_output", c.sddpg_actor.branch_output);
    s("global_hidden", c.sddpg_actor.global_hidden);
    s("target_branch_sees_internal", c.sddpg_actor.target_branch_sees_internal);
  });
  v("actor_hidden", c.actor_hidden);
  v("critic_hidden", c.critic_hidden);
  v("speed_action", c.speed_action, kSpeedActionNames);
  v("actor_lr", c.actor_lr);
  v("critic_lr", c.critic_lr);
  v("gamma", c.gamma);
  v("batch_size", c.batch_size);
  v("replay_capacity", c.replay_capacity);
  v("tau", c.tau);
  v("critic_loss", c.critic_loss, kCriticLossNames);
  v("smooth_l1_beta", c.smooth_l1_beta);
  v("reward_scale", c.reward_scale);
  v("action_l2", c.action_l2);
  v("learning_starts", c.learning_starts);
  v("updates_per_step", c.updates_per_step);
  v("noise", c.noise, kExplorationNoiseNames);
  v.section("ou", [&](auto& s) {
    s("theta", c.ou.theta);
    s("sigma", c.ou.sigma);
    s("mu", c.ou.mu);
  });
  v("gaussian_sigma", c.gaussian_sigma);
  v("decay_epsilon", c.decay_epsilon);
  v("epsilon_start", c.epsilon_start);
  v("epsilon_decay", c.epsilon_decay);
  v("epsilon_min", c.epsilon_min);
  v("twin_critics", c.twin_critics);
  v("policy_delay", c.policy_delay);
  v("target_noise", c.target_noise);
  v("target_noise_clip", c.target_noise_clip);
}

struct JsonWriter {
  nlohmann::json& out;
  template <class T>
  void operator()(const char* key, const T& field) {
    out[key] = field;
  }
  template <class Mode, std::size_t N>
  void operator()(const char* key, const Mode& field, const std::array<std::pair<std::string_view, Mode>, N>& names) {
    out[key] = std::string(base::choice_name(names, field));
  }
  template <class Body>
  void section(const char* key, Body&& body) {
    JsonWriter inner{out[key] = nlohmann::json::object()};
    body(inner);
  }
};

struct JsonReader {
  base::SettingsReader& in;
  std::string section_path;
  template <class T>
  void operator()(const char* key, T& field) {
    in.read(key, field);
  }
  template <class Mode, std::size_t N>
  void operator()(const char* key, Mode& field, const std::array<std::pair<std::string_view, Mode>, N>& names) {
    in.read_choice(key, field, names);
  }
  template <class Body>
  void section(const char* key, Body&& body) {
    const std::string path = section_path + "." + key;
    base::SettingsReader sub(in.child(key), path);
    JsonReader inner{sub, path};
    body(inner);
    sub.finish();
  }
};

}  // namespace

nlohmann::json AgentConfig::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  JsonWriter writer{j};
  visit_settings(*this, writer);
  return j;
}

AgentConfig AgentConfig::from_json(const nlohmann::json& j, const AgentConfig& defaults) {
  AgentConfig c = defaults;
  base::SettingsReader r(j, "agent");
  JsonReader reader{r, "agent"};
  visit_settings(c, reader);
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
  base::require_setting(positive_finite(smooth_l1_beta), "agent.smooth_l1_beta", "> 0", base::json_text(smooth_l1_beta));
  base::require_setting(positive_finite(reward_scale), "agent.reward_scale", "> 0", base::json_text(reward_scale));
  base::require_setting(std::isfinite(action_l2) && action_l2 >= 0, "agent.action_l2", ">= 0", base::json_text(action_l2));
  base::require_setting(learning_starts >= batch_size, "agent.learning_starts", ">= batch_size",
                  std::to_string(learning_starts));
  base::require_setting(updates_per_step >= 0, "agent.updates_per_step", ">= 0", std::to_string(updates_per_step));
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
