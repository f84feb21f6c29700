// sdnav bench update: times one training update, in one of two forms.
// - Without --agent: the anchors' update built from core/ alone, the same networks and steps as
//   ../shared/anchors (torch_update_bench.py, libtorch/): TD target from the target networks,
//   smooth-L1 critic step (Adam 4e-3), actor step through the critic (Adam 4e-4), Polyak update of
//   both targets (tau 1e-3). This is the side-by-side with PyTorch and LibTorch.
// - With --agent sddpg|ddpg|td3: nets::Agent::update itself, the algorithm's default config, on
//   minibatches sampled from a replay buffer filled with real transitions of its world. This is
//   what training runs.
// One thread; the last line is `us_per_update <float>` (wall), the line before it CPU time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/activation.h"
#include "core/base/rng.h"
#include "core/isa.h"
#include "core/linear.h"
#include "core/loss.h"
#include "core/no_grad.h"
#include "core/ops.h"
#include "core/optim.h"
#include "core/sequential.h"
#include "envs/uav_env.h"
#include "nets/agent.h"
#include "nets/replay_buffer.h"
#include "nets/run_config.h"
#include "tools/cli/bench.h"
#include "tools/cli/flags.h"

namespace sdnav::cli {

namespace {

using core::Index;
using core::Matrix;
using core::Tensor;

// Linear layers with ReLU between them and an optional tanh at the end (the anchors' mlp()).
std::shared_ptr<core::Sequential> mlp(const std::vector<Index>& sizes, bool tanh_out, base::Rng& rng) {
  auto net = std::make_shared<core::Sequential>();
  for (size_t i = 0; i + 1 < sizes.size(); ++i) {
    net->push_back(std::make_shared<core::Linear>(sizes[i], sizes[i + 1], rng));
    if (i + 2 < sizes.size()) net->push_back(std::make_shared<core::ReLU>());
  }
  if (tanh_out) net->push_back(std::make_shared<core::Tanh>());
  return net;
}

// State 19 = internal 3 + ranges 12 + target 4; action 3.
class BenchActor : public core::Module {
 public:
  BenchActor(Index hidden, base::Rng& rng)
      : hidden_(hidden),
        sub_obstacle_(register_module("sub_obstacle", mlp({12, 32, 16, 3}, true, rng))),
        sub_target_(register_module("sub_target", mlp({4, 32, 16, 3}, true, rng))),
        global_(register_module("glob", mlp({25, hidden, hidden, 3}, true, rng))) {}

  Tensor forward(const Tensor& s) {
    const Tensor a_o = sub_obstacle_->forward(core::slice_cols(s, 3, 15));
    const Tensor a_g = sub_target_->forward(core::slice_cols(s, 15, 19));
    return global_->forward(core::concat({a_o, a_g, s}));
  }

  std::shared_ptr<core::Module> clone() const override {
    base::Rng unused(0);
    auto copy = std::make_shared<BenchActor>(hidden_, unused);
    core::copy_parameters(*this, *copy);
    return copy;
  }

 private:
  Index hidden_;
  std::shared_ptr<core::Sequential> sub_obstacle_, sub_target_, global_;
};

class BenchCritic : public core::Module {
 public:
  BenchCritic(Index hidden, base::Rng& rng) : hidden_(hidden), q_(register_module("q", mlp({22, hidden, hidden, 1}, false, rng))) {}

  Tensor forward(const Tensor& s, const Tensor& a) { return q_->forward(core::concat({s, a})); }

  std::shared_ptr<core::Module> clone() const override {
    base::Rng unused(0);
    auto copy = std::make_shared<BenchCritic>(hidden_, unused);
    core::copy_parameters(*this, *copy);
    return copy;
  }

 private:
  Index hidden_;
  std::shared_ptr<core::Sequential> q_;
};

Matrix random_normal(Index rows, Index cols, base::Rng& rng) {
  Matrix m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal());
  return m;
}

// CPU time of this thread: unlike wall time it does not grow when other processes share the core.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct UpdateBenchOptions {
  std::string agent;  // empty: the anchors' networks
  int hidden = 64;    // with --agent: only when given (else the config's sizes)
  bool hidden_given = false;
  int batch = 128;    // with --agent: only when given (else the config's batch_size)
  bool batch_given = false;
  int updates = 2000;
  int warmup = 200;
  int64_t fill = 20000;  // --agent: transitions in the replay buffer
};

void check_options(const UpdateBenchOptions& options) {
  if (options.hidden <= 0 || options.batch <= 0 || options.updates <= 0 || options.warmup < 0 || options.fill <= 0)
    throw std::invalid_argument("bench update: hidden, batch, updates and fill must be > 0 and warmup >= 0");
}

void print_results(double checksum, const std::string& config, double cpu_us, double wall_us, int updates) {
  std::printf("actor_parameter_sum %.17g\n", checksum);
  std::printf("config %s isa=%s\n", config.c_str(), core::isa_level());
  // Wall time last, as the anchors measure it; CPU time is the fairer number on a shared machine.
  std::printf("cpu_us_per_update %.1f\n", cpu_us / updates);
  std::printf("us_per_update %.1f\n", wall_us / updates);
}

void run_anchor_update_bench(const UpdateBenchOptions& options) {
  base::Rng rng(0);
  const Index h = options.hidden, b = options.batch;
  BenchActor actor(h, rng);
  BenchCritic critic(h, rng);
  auto actor_target = std::static_pointer_cast<BenchActor>(actor.clone());
  auto critic_target = std::static_pointer_cast<BenchCritic>(critic.clone());
  core::Adam actor_opt(actor.parameters(), core::AdamOptions{.lr = 4e-4f});
  core::Adam critic_opt(critic.parameters(), core::AdamOptions{.lr = 4e-3f});
  const float gamma = 0.99f, tau = 1e-3f;

  const Tensor s(random_normal(b, 19, rng));
  Matrix actions(b, 3);
  for (Index i = 0; i < actions.size(); ++i) actions.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
  const Tensor a(actions);
  const Tensor r(random_normal(b, 1, rng));
  const Tensor s2(random_normal(b, 19, rng));
  const Tensor done(Matrix::Zero(b, 1));

  auto update = [&] {
    Tensor y;
    {
      core::NoGradGuard no_grad;
      y = r + gamma * (1.0f - done) * critic_target->forward(s2, actor_target->forward(s2));
    }
    Tensor critic_loss = core::smooth_l1_loss(critic.forward(s, a), y);
    critic_opt.zero_grad();
    critic_loss.backward();
    critic_opt.step();
    // The critic is frozen for the actor step: torch computes its weight grads here and the next
    // critic zero_grad() discards them, so skipping them changes no number.
    {
      const core::FrozenParameters frozen_critic(critic);
      Tensor actor_loss = -core::mean(critic.forward(s, actor.forward(s)));
      actor_opt.zero_grad();
      actor_loss.backward();
      actor_opt.step();
    }
    core::soft_update(actor, *actor_target, tau);
    core::soft_update(critic, *critic_target, tau);
  };

  for (int i = 0; i < options.warmup; ++i) update();
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < options.updates; ++i) update();
  const std::chrono::duration<double, std::micro> elapsed = std::chrono::steady_clock::now() - start;
  const double cpu_us = (thread_cpu_seconds() - cpu_start) * 1e6;
  // Bit-level fingerprint of the trained actor: equal across runs of one build (determinism),
  // different between instruction-set levels (FMA / vector width).
  double checksum = 0.0;
  for (const Tensor& p : actor.parameters()) checksum += p.value().cast<double>().sum();
  char config[160];
  std::snprintf(config, sizeof config, "engine=sdnav-core batch=%d hidden=%d updates=%d warmup=%d", options.batch,
                options.hidden, options.updates, options.warmup);
  print_results(checksum, config, cpu_us, elapsed.count(), options.updates);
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
  double checksum = 0.0;
  for (const auto& [_, p] : agent.actor().named_parameters()) checksum += p.value().cast<double>().sum();
  char text[200];
  std::snprintf(text, sizeof text, "engine=nets::Agent agent=%s batch=%d hidden=%d updates=%d warmup=%d fill=%lld",
                options.agent.c_str(), config.agent.batch_size, config.agent.critic_hidden.front(), options.updates,
                options.warmup, static_cast<long long>(options.fill));
  std::printf("cpu_us_per_sample %.1f\n", 1e6 * sample_cpu / options.updates);
  print_results(checksum, text, 1e6 * update_cpu, update_wall, options.updates);
}

void run_update_bench(const UpdateBenchOptions& options) {
  check_options(options);
  if (options.agent.empty()) {
    run_anchor_update_bench(options);
  } else {
    run_agent_update_bench(options);
  }
}

}  // namespace

void add_bench_update(CLI::App& bench) {
  auto options = std::make_shared<UpdateBenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "update", "Time one training update: the anchors' networks, or nets::Agent::update with --agent");
  cmd->add_option("--agent", options->agent, "sddpg | ddpg | td3: time nets::Agent::update with that default config")
      ->check(CLI::IsMember({"sddpg", "ddpg", "td3"}));
  // Widths as the agent config allows them (agent.*_hidden: each size in 1..4096); batches as large.
  const auto width = envs::SettingRange::closed(1, 4096).whole_numbers();
  CLI::Option* hidden = add_number(*cmd, "--hidden", options->hidden, width,
                                   "Hidden width H of the global actor network and the critic (with --agent: "
                                   "replaces the config's hidden sizes by H, H)");
  CLI::Option* batch =
      add_number(*cmd, "--batch", options->batch, width, "Minibatch size (with --agent: default the config's batch_size)");
  add_number(*cmd, "--updates", options->updates, envs::SettingRange::at_least(1).whole_numbers(), "Timed updates");
  add_number(*cmd, "--warmup", options->warmup, envs::SettingRange::at_least(0).whole_numbers(), "Untimed updates before timing");
  add_number(*cmd, "--fill", options->fill, envs::SettingRange::at_least(1).whole_numbers(),
             "With --agent: transitions put in the replay buffer first");
  cmd->callback([options, hidden, batch] {
    options->hidden_given = hidden->count() > 0;
    options->batch_given = batch->count() > 0;
    run_update_bench(*options);
  });
}

}  // namespace sdnav::cli
