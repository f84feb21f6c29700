#include "nets/agent/agent_config.h"

#include <stdexcept>

#include "core/base/settings.h"

namespace sdnav::nets {

AgentConfig AgentConfig::defaults(std::string_view algorithm) {
  const Algorithm* named = find_algorithm(algorithm);
  if (!named)
    throw std::runtime_error("unknown algorithm \"" + std::string(algorithm) + "\" (known: " + algorithms().choices() + ")");
  AgentConfig c;
  c.algorithm = named->name;
  named->configure(c);
  return c;
}

namespace {

using base::SettingRange;

constexpr SettingRange kPositive = SettingRange::above(0);
constexpr SettingRange kAtLeastZero = SettingRange::at_least(0);
constexpr SettingRange kFraction = SettingRange::closed(0, 1);

// Every setting once, in the order of the file, with its range (core/base/settings.h); the rules
// between settings follow in validate().
const auto visit_settings = [](auto& c, auto& v) {
  v("algorithm", c.algorithm);  // a registered algorithm (validate)
  v("decomposed_actor", c.decomposed_actor);
  v.section("sddpg_actor", [&](auto& s) {
    s("obstacle_hidden", c.sddpg_actor.obstacle_hidden);
    s("target_hidden", c.sddpg_actor.target_hidden);
    s("branch_output", c.sddpg_actor.branch_output, kPositive);
    s("global_hidden", c.sddpg_actor.global_hidden);
    s("target_branch_sees_internal", c.sddpg_actor.target_branch_sees_internal);
    s("memory_hidden", c.sddpg_actor.memory_hidden);
    s("memory_output", c.sddpg_actor.memory_output, kPositive);
  });
  v("actor_hidden", c.actor_hidden);
  v("critic_hidden", c.critic_hidden);
  v("actor_norm", c.actor_norm, kHiddenNormNames);
  v("critic_norm", c.critic_norm, kHiddenNormNames);
  v("speed_action", c.speed_action, kSpeedActionNames);
  v("goal_distance_limit", c.goal_distance_limit, kAtLeastZero);
  v("actor_memory", c.actor_memory);  // a registered memory kind (validate)
  v("actor_recurrent_width", c.actor_recurrent_width, SettingRange::closed(0, 4096).whole_numbers());
  v("actor_sequence_length", c.actor_sequence_length, SettingRange::closed(0, 1000).whole_numbers());
  v("actor_burn_in", c.actor_burn_in, kAtLeastZero);
  v("critic_reads_actor_state", c.critic_reads_actor_state);
  v("actor_lr", c.actor_lr, kPositive);
  v("critic_lr", c.critic_lr, kPositive);
  v("lr_schedule", c.lr_schedule, kLearningRateScheduleNames);
  v("lr_final_fraction", c.lr_final_fraction, SettingRange::closed(0, 1));
  v("gamma", c.gamma, kFraction);
  v("n_step", c.n_step, SettingRange::closed(1, 100).whole_numbers());
  v("batch_size", c.batch_size, kPositive);
  v("replay_capacity", c.replay_capacity);
  v("tau", c.tau, SettingRange::left_open(0, 1));
  v("critic_loss", c.critic_loss, kCriticLossNames);
  v("smooth_l1_beta", c.smooth_l1_beta, kPositive);
  v("reward_scale", c.reward_scale, kPositive);
  v("action_l2", c.action_l2, kAtLeastZero);
  v("learning_starts", c.learning_starts);
  v("updates_per_step", c.updates_per_step, kAtLeastZero);
  v("noise", c.noise, kExplorationNoiseNames);
  v.section("ou", [&](auto& s) {
    s("theta", c.ou.theta, kFraction);
    s("sigma", c.ou.sigma, kAtLeastZero);
    s("mu", c.ou.mu, SettingRange::finite());
  });
  v("gaussian_sigma", c.gaussian_sigma, kAtLeastZero);
  v("decay_epsilon", c.decay_epsilon);
  v("epsilon_start", c.epsilon_start, SettingRange::closed(0, 10));
  v("epsilon_decay", c.epsilon_decay, kFraction);
  v("epsilon_min", c.epsilon_min);
  v("twin_critics", c.twin_critics);
  v("policy_delay", c.policy_delay, SettingRange::at_least(1));
  v("target_noise", c.target_noise, kAtLeastZero);
  v("target_noise_clip", c.target_noise_clip, kAtLeastZero);
};

// A list of layer widths: one or more, each in kLayerWidthRange.
void require_sizes(const std::vector<int>& sizes, const std::string& key) {
  base::require_setting(!sizes.empty(), "agent." + key, "a list of one or more layer sizes", "[]");
  for (int s : sizes)
    base::require_setting(kLayerWidthRange.contains(s), "agent." + key, "layer sizes in 1..4096", std::to_string(s));
}

}  // namespace

nlohmann::json AgentConfig::to_json() const { return base::settings_to_json(*this, visit_settings); }

AgentConfig AgentConfig::from_json(const nlohmann::json& j, const AgentConfig& defaults) {
  AgentConfig c = defaults;
  base::load_settings(j, "agent", c, visit_settings);
  c.validate();
  return c;
}

void AgentConfig::validate() const {
  base::check_setting_ranges("agent", *this, visit_settings);
  // The rules between settings, and the lists of layer widths.
  require_sizes(sddpg_actor.obstacle_hidden, "sddpg_actor.obstacle_hidden");
  require_sizes(sddpg_actor.target_hidden, "sddpg_actor.target_hidden");
  require_sizes(sddpg_actor.global_hidden, "sddpg_actor.global_hidden");
  require_sizes(actor_hidden, "actor_hidden");
  require_sizes(critic_hidden, "critic_hidden");
  base::require_setting(replay_capacity >= batch_size, "agent.replay_capacity", ">= batch_size",
                        std::to_string(replay_capacity));
  base::require_setting(learning_starts >= batch_size, "agent.learning_starts", ">= batch_size",
                        std::to_string(learning_starts));
  base::require_setting(epsilon_min >= 0 && epsilon_min <= epsilon_start, "agent.epsilon_min", "in [0, epsilon_start]",
                        base::setting_value_text(epsilon_min));
  base::require_setting(find_algorithm(algorithm) != nullptr, "agent.algorithm", "one of " + algorithms().choices(),
                        "'" + algorithm + "'");
  base::require_setting(find_memory_kind(actor_memory) != nullptr, "agent.actor_memory", "one of " + memory_kind_choices(),
                        "'" + actor_memory + "'");
  base::require_setting(actor_burn_in <= actor_sequence_length, "agent.actor_burn_in", "<= actor_sequence_length",
                        std::to_string(actor_burn_in));
  if (!sddpg_actor.memory_hidden.empty()) {
    require_sizes(sddpg_actor.memory_hidden, "sddpg_actor.memory_hidden");
    base::require_setting(decomposed_actor && memory_width(actor_memory) > 0, "agent.sddpg_actor.memory_hidden",
                          "[] unless the decomposed actor has a memory (agent.actor_memory)",
                          "a memory sub-network with actor_memory '" + actor_memory + "'");
  }
}

}  // namespace sdnav::nets
