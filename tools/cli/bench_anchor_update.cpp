// `sdnav bench update` without --agent: the update of the anchors, mirrored on core's engine so
// that the engines can be timed side by side on the same problem (docs/performance.md, "Measured
// side by side"). The anchors are a PyTorch script and a LibTorch program of one SDDPG-NAV update,
// kept beside this repository, not in it (tests/bench/compare_update.py finds and runs them).
//
// It is a copy on purpose. The anchors' state has 19 floats (internal 3, ranges 12, target 4),
// the project's 20, and the anchors' update is the bare one (no reward scale, no terminal mask
// beyond "done = 0", no TD3): to compare engines the networks and the steps must be theirs, so
// neither nets::Agent nor envs/observation.h's layout can be used. The networks are nets::Network
// specs of the anchors' shapes (the widths below); the loop is the anchors' loop, line for line.
// `--agent` times nets::Agent::update itself, which is what training runs.
#include <chrono>
#include <cstdio>
#include <memory>

#include "core/base/rng.h"
#include "core/loss.h"
#include "core/no_grad.h"
#include "core/ops.h"
#include "core/optim.h"
#include "nets/agent/network.h"
#include "tools/cli/bench.h"

namespace sdnav::cli {
namespace {

using core::Index;
using core::Matrix;
using core::Tensor;

// The anchors' state: [internal (3), ranges (12), target (4)], and their action.
constexpr int kAnchorInternal = 3;
constexpr int kAnchorRanges = 12;
constexpr int kAnchorTarget = 4;
constexpr int kAnchorState = kAnchorInternal + kAnchorRanges + kAnchorTarget;  // 19
constexpr int kAnchorAction = 3;
// Their sub-networks: ranges -> 32 -> 16 -> 3 and target -> 32 -> 16 -> 3, tanh outputs.
constexpr int kBranchHidden1 = 32, kBranchHidden2 = 16, kBranchOutput = 3;

nets::NetworkSpec anchor_actor(int hidden) {
  const int ranges_end = kAnchorInternal + kAnchorRanges;
  nets::BlockSpec obstacle{"sub_obstacle", {{"s", kAnchorInternal, ranges_end}},
                           {kAnchorRanges, kBranchHidden1, kBranchHidden2, kBranchOutput}};
  nets::BlockSpec target{"sub_target", {{"s", ranges_end, kAnchorState}},
                         {kAnchorTarget, kBranchHidden1, kBranchHidden2, kBranchOutput}};
  nets::BlockSpec global{"glob", {{"sub_obstacle"}, {"sub_target"}, {"s"}},
                         {2 * kBranchOutput + kAnchorState, hidden, hidden, kAnchorAction}};
  return {nets::NetworkKind::sddpg_actor, {{"s", kAnchorState}}, {obstacle, target, global}, "glob", ""};
}

nets::NetworkSpec anchor_critic(int hidden) {
  nets::BlockSpec q{"q", {{"s"}, {"a"}}, {kAnchorState + kAnchorAction, hidden, hidden, 1}, "relu", "identity"};
  return {nets::NetworkKind::critic, {{"s", kAnchorState}, {"a", kAnchorAction}}, {q}, "q", ""};
}

Matrix random_normal(Index rows, Index cols, base::Rng& rng) {
  Matrix m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal());
  return m;
}

// The one minibatch every update of the bench trains on.
struct AnchorBatch {
  Tensor s, a, r, s2, done;
};

AnchorBatch anchor_batch(int batch, base::Rng& rng) {
  AnchorBatch b;
  b.s = Tensor(random_normal(batch, kAnchorState, rng));
  Matrix actions(batch, kAnchorAction);
  for (Index i = 0; i < actions.size(); ++i) actions.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
  b.a = Tensor(actions);
  b.r = Tensor(random_normal(batch, 1, rng));
  b.s2 = Tensor(random_normal(batch, kAnchorState, rng));
  b.done = Tensor(Matrix::Zero(batch, 1));
  return b;
}

}  // namespace

void run_anchor_update_bench(int hidden, int batch, int updates, int warmup) {
  base::Rng rng(0);
  nets::Network actor(anchor_actor(hidden), rng);
  nets::Network critic(anchor_critic(hidden), rng);
  const std::shared_ptr<nets::Network> actor_target = actor.clone(), critic_target = critic.clone();
  core::Adam actor_opt(actor.parameters(), core::AdamOptions{.lr = 4e-4f});
  core::Adam critic_opt(critic.parameters(), core::AdamOptions{.lr = 4e-3f});
  const float gamma = 0.99f, tau = 1e-3f;

  const AnchorBatch b = anchor_batch(batch, rng);

  auto update = [&] {
    Tensor y;
    {
      core::NoGradGuard no_grad;
      y = b.r + gamma * (1.0f - b.done) * critic_target->forward({b.s2, actor_target->forward({b.s2})});
    }
    Tensor critic_loss = core::smooth_l1_loss(critic.forward({b.s, b.a}), y);
    critic_opt.zero_grad();
    critic_loss.backward();
    critic_opt.step();
    // The critic is frozen for the actor step: torch computes its weight grads here and the next
    // critic zero_grad() discards them, so skipping them changes no number.
    {
      const core::FrozenParameters frozen_critic(critic);
      Tensor actor_loss = -core::mean(critic.forward({b.s, actor.forward({b.s})}));
      actor_opt.zero_grad();
      actor_loss.backward();
      actor_opt.step();
    }
    core::soft_update(actor, *actor_target, tau);
    core::soft_update(critic, *critic_target, tau);
  };

  for (int i = 0; i < warmup; ++i) update();
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < updates; ++i) update();
  const std::chrono::duration<double, std::micro> elapsed = std::chrono::steady_clock::now() - start;
  const double cpu_us = (thread_cpu_seconds() - cpu_start) * 1e6;
  char config[160];
  std::snprintf(config, sizeof config, "engine=sdnav-core batch=%d hidden=%d updates=%d warmup=%d", batch, hidden,
                updates, warmup);
  print_update_results(actor, config, cpu_us, elapsed.count(), updates);
}

}  // namespace sdnav::cli
