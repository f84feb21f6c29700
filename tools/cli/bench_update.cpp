// sdnav bench update: times one training update, in one of two forms.
// - Without --agent: the anchors' update on core's engine (bench_anchor_update.cpp): TD target from
//   the target networks, smooth-L1 critic step (Adam 4e-3), actor step through the critic (Adam
//   4e-4), Polyak update of both targets (tau 1e-3). This is the side-by-side with PyTorch and LibTorch.
// - With --agent sddpg|ddpg|td3: nets::Agent::update itself, the algorithm's default config, on
//   minibatches sampled from a replay buffer filled with real transitions of its world. This is
//   what training runs.
// One thread; the last line is `us_per_update <float>` (wall), the line before it CPU time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "envs/uav_env.h"
#include "nets/agent/agent.h"
#include "nets/agent/replay_buffer.h"
#include "nets/training/run_config.h"
#include "tools/cli/bench.h"
#include "tools/cli/flags.h"

namespace sdnav::cli {

namespace {

struct UpdateBenchOptions {
  std::string agent;  // empty: the anchors' networks
  int hidden = 64;    // with --agent: only when given (else the config's sizes)
  bool hidden_given = false;
  int batch = 128;    // with --agent: only when given (else the config's batch_size)
  bool batch_given = false;
  int updates = 2000;
  int warmup = 200;
  int64_t fill = 20000;  // --agent: transitions in the replay buffer
  std::string actor_norm = "none";   // --agent: agent.actor_norm
  std::string critic_norm = "none";  // --agent: agent.critic_norm
};

void check_options(const UpdateBenchOptions& options) {
  if (options.hidden <= 0 || options.batch <= 0 || options.updates <= 0 || options.warmup < 0 || options.fill <= 0)
    throw std::invalid_argument("bench update: hidden, batch, updates and fill must be > 0 and warmup >= 0");
}

// The algorithm's default config; --hidden and --batch, when given, replace its sizes.
nets::RunConfig agent_bench_config(const UpdateBenchOptions& options) {
  nets::RunConfig c = nets::RunConfig::defaults(options.agent);
  if (options.hidden_given) {
    const std::vector<int> hidden{options.hidden, options.hidden};
    c.agent.sddpg_actor.global_hidden = hidden;
    c.agent.actor_hidden = hidden;
    c.agent.critic_hidden = hidden;
  }
  if (options.batch_given) c.agent.batch_size = options.batch;
  c.agent.actor_norm = *base::mode_named(nets::kHiddenNormNames, options.actor_norm);
  c.agent.critic_norm = *base::mode_named(nets::kHiddenNormNames, options.critic_norm);
  c.validate();
  return c;
}

// Times nets::Agent::update as the trainer calls it. The buffer holds real transitions (random
// actions in the algorithm's world), so activations and losses have training's magnitudes.
void run_agent_update_bench(const UpdateBenchOptions& options) {
  const nets::RunConfig config = agent_bench_config(options);
  envs::UavEnv env(config.env, 1);
  base::Rng action_rng(2), replay_rng(3);
  nets::ReplayBuffer replay(std::max(config.agent.replay_capacity, options.fill), envs::kObservationSize,
                            envs::kActionSize);
  envs::Observation obs = env.reset().observation;
  for (int64_t i = 0; i < options.fill; ++i) {
    envs::Action action;
    for (float& a : action) a = static_cast<float>(action_rng.uniform(-1.0, 1.0));
    const envs::StepResult r = env.step(action);
    replay.push({obs.data(), action.data(), static_cast<float>(r.reward), r.observation.data(), r.terminated});
    obs = (r.terminated || r.truncated) ? env.reset().observation : r.observation;
  }
  nets::Agent agent(config.agent, 0);
  nets::Batch batch;
  for (int i = 0; i < options.warmup; ++i) {
    replay.sample(config.agent.batch_size, replay_rng, batch);
    agent.update(batch);
  }
  // Sampling is timed apart: the update alone is what compares with the anchors.
  double update_cpu = 0, sample_cpu = 0, update_wall = 0;
  for (int i = 0; i < options.updates; ++i) {
    const double t0 = thread_cpu_seconds();
    replay.sample(config.agent.batch_size, replay_rng, batch);
    const double t1 = thread_cpu_seconds();
    const auto wall0 = std::chrono::steady_clock::now();
    agent.update(batch);
    const std::chrono::duration<double, std::micro> wall = std::chrono::steady_clock::now() - wall0;
    update_cpu += thread_cpu_seconds() - t1;
    sample_cpu += t1 - t0;
    update_wall += wall.count();
  }
  char text[260];
  std::snprintf(text, sizeof text,
                "engine=nets::Agent agent=%s batch=%d hidden=%d actor_norm=%s critic_norm=%s updates=%d warmup=%d "
                "fill=%lld",
                options.agent.c_str(), config.agent.batch_size, config.agent.critic_hidden.front(),
                options.actor_norm.c_str(), options.critic_norm.c_str(), options.updates, options.warmup,
                static_cast<long long>(options.fill));
  std::printf("cpu_us_per_sample %.1f\n", 1e6 * sample_cpu / options.updates);
  print_update_results(agent.actor(), text, 1e6 * update_cpu, update_wall, options.updates);
}

void run_update_bench(const UpdateBenchOptions& options) {
  check_options(options);
  if (options.agent.empty()) {
    run_anchor_update_bench(options.hidden, options.batch, options.updates, options.warmup);
  } else {
    run_agent_update_bench(options);
  }
}

}  // namespace

void add_bench_update(CLI::App& bench) {
  auto options = std::make_shared<UpdateBenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "update", "Time one training update: the anchors' networks, or nets::Agent::update with --agent");
  cmd->add_option("--agent", options->agent,
                  algorithm_choices_text() + ": time nets::Agent::update with that default config")
      ->check(CLI::IsMember(nets::algorithm_words()));
  // Widths as the agent config allows them; batches as large.
  const base::SettingRange width = nets::kLayerWidthRange;
  CLI::Option* hidden = add_number(*cmd, "--hidden", options->hidden, width,
                                   "Hidden width H of the global actor network and the critic (with --agent: "
                                   "replaces the config's hidden sizes by H, H)");
  CLI::Option* batch =
      add_number(*cmd, "--batch", options->batch, width, "Minibatch size (with --agent: default the config's batch_size)");
  add_number(*cmd, "--updates", options->updates, base::SettingRange::at_least(1).whole_numbers(), "Timed updates");
  add_number(*cmd, "--warmup", options->warmup, base::SettingRange::at_least(0).whole_numbers(), "Untimed updates before timing");
  add_number(*cmd, "--fill", options->fill, base::SettingRange::at_least(1).whole_numbers(),
             "With --agent: transitions put in the replay buffer first");
  const std::vector<std::string> norms = base::words_of(nets::kHiddenNormNames);
  cmd->add_option("--actor-norm", options->actor_norm, "With --agent: agent.actor_norm (none | layer_norm)")
      ->check(CLI::IsMember(norms));
  cmd->add_option("--critic-norm", options->critic_norm, "With --agent: agent.critic_norm (none | layer_norm)")
      ->check(CLI::IsMember(norms));
  cmd->callback([options, hidden, batch] {
    options->hidden_given = hidden->count() > 0;
    options->batch_given = batch->count() > 0;
    run_update_bench(*options);
  });
}

}  // namespace sdnav::cli
