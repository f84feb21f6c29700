// sdnav bench update: times one SDDPG-NAV training update built from core/ alone, the same
// networks and steps as ../shared/anchors (torch_update_bench.py, libtorch/): TD target from the
// target networks, smooth-L1 critic step (Adam 4e-3), actor step through the critic (Adam 4e-4),
// Polyak update of both targets (tau 1e-3). One thread; the last line is `us_per_update <float>`.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/activation.h"
#include "core/linear.h"
#include "core/loss.h"
#include "core/no_grad.h"
#include "core/ops.h"
#include "core/optim.h"
#include "core/rng.h"
#include "core/sequential.h"
#include "tools/cli/bench.h"
#include "tools/cli/flags.h"

namespace sdnav::cli {

namespace {

using core::Index;
using core::Matrix;
using core::Tensor;

// Linear layers with ReLU between them and an optional tanh at the end (the anchors' mlp()).
std::shared_ptr<core::Sequential> mlp(const std::vector<Index>& sizes, bool tanh_out, core::Rng& rng) {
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
  BenchActor(Index hidden, core::Rng& rng)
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
    core::Rng unused(0);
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
  BenchCritic(Index hidden, core::Rng& rng) : hidden_(hidden), q_(register_module("q", mlp({22, hidden, hidden, 1}, false, rng))) {}

  Tensor forward(const Tensor& s, const Tensor& a) { return q_->forward(core::concat({s, a})); }

  std::shared_ptr<core::Module> clone() const override {
    core::Rng unused(0);
    auto copy = std::make_shared<BenchCritic>(hidden_, unused);
    core::copy_parameters(*this, *copy);
    return copy;
  }

 private:
  Index hidden_;
  std::shared_ptr<core::Sequential> q_;
};

Matrix random_normal(Index rows, Index cols, core::Rng& rng) {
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
  int hidden = 64;
  int batch = 128;
  int updates = 2000;
  int warmup = 200;
};

void run_update_bench(const UpdateBenchOptions& options) {
  core::Rng rng(0);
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
    critic.set_requires_grad(false);
    Tensor actor_loss = -core::mean(critic.forward(s, actor.forward(s)));
    actor_opt.zero_grad();
    actor_loss.backward();
    actor_opt.step();
    critic.set_requires_grad(true);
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
  // different between the portable and the -march=native build (FMA / vector width).
  double checksum = 0.0;
  for (const Tensor& p : actor.parameters()) checksum += p.value().cast<double>().sum();
  std::printf("actor_parameter_sum %.17g\n", checksum);
  std::printf("config engine=sdnav-core batch=%d hidden=%d updates=%d warmup=%d\n", options.batch, options.hidden,
              options.updates, options.warmup);
  // Wall time last, as the anchors measure it; CPU time is the fairer number on a shared machine.
  std::printf("cpu_us_per_update %.1f\n", cpu_us / options.updates);
  std::printf("us_per_update %.1f\n", elapsed.count() / options.updates);
}

}  // namespace

void add_bench_update(CLI::App& bench) {
  auto options = std::make_shared<UpdateBenchOptions>();
  CLI::App* cmd = bench.add_subcommand("update", "Time one SDDPG-NAV training update (the anchors' networks)");
  // Widths as the agent config allows them (agent.*_hidden: each size in 1..4096); batches as large.
  const auto width = envs::SettingRange::closed(1, 4096).whole_numbers();
  add_number(*cmd, "--hidden", options->hidden, width, "Hidden width H of the global actor network and the critic");
  add_number(*cmd, "--batch", options->batch, width, "Minibatch size");
  add_number(*cmd, "--updates", options->updates, envs::SettingRange::at_least(1).whole_numbers(), "Timed updates");
  add_number(*cmd, "--warmup", options->warmup, envs::SettingRange::at_least(0).whole_numbers(), "Untimed updates before timing");
  cmd->callback([options] { run_update_bench(*options); });
}

}  // namespace sdnav::cli
