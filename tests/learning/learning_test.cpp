// Evidence that the agents learn: train in an obstacle-free world (x_d = 0), then fly 50 missions
// the training never saw with the saved model (the deterministic policy) and count arrivals.
//
// The budget is 1000 episodes (about a minute on one core here, half the paper's 2000). ε's floor
// is raised from the paper's 0.001 to 0.05 for SDDPG-NAV: with the paper's floor ε is gone after
// 350 episodes, and the last goals it misses, those next to the boundary wall, need the
// exploration (docs/results.md, "Learning evidence": seeds 2 and 3 reach 75 % and 83 % with 0.001,
// 89 % and 91 % with 0.05).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>

#include "envs/uav_env.h"
#include "nets/policy.h"
#include "nets/trainer.h"

namespace sdnav::nets {
namespace {

namespace fs = std::filesystem;

constexpr int kEvaluationMissions = 50;
constexpr uint64_t kEvaluationSeedBase = 1'000'000;  // training episodes never draw these tasks

RunConfig empty_world(const std::string& algorithm, uint64_t seed) {
  RunConfig c = RunConfig::defaults(algorithm);
  c.env.density = 0.0;
  c.train.episodes = 1000;
  c.train.seed = seed;
  c.train.checkpoint_every = 0;
  return c;
}

using Controller = std::function<envs::Action(const envs::Observation&)>;

double greedy_success_rate(const Controller& act, const envs::EnvConfig& world) {
  envs::UavEnv env(world);
  int arrived = 0;
  for (int m = 0; m < kEvaluationMissions; ++m) {
    envs::Observation obs = env.reset(kEvaluationSeedBase + m).observation;
    while (true) {
      const envs::StepResult r = env.step(act(obs));
      obs = r.observation;
      if (r.terminated || r.truncated) {
        arrived += r.info.outcome == envs::Outcome::success;
        break;
      }
    }
  }
  return static_cast<double>(arrived) / kEvaluationMissions;
}

// Trains `config` and returns {success before training, success of the saved model.safetensors}.
std::pair<double, double> train_and_evaluate(const RunConfig& config, const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("sdnav_learning_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  const Agent untrained(config.agent, config.train.seed);
  const double before = greedy_success_rate([&](const envs::Observation& o) { return untrained.act(o); }, config.env);
  Trainer(config, dir.string(), false).run();
  const std::unique_ptr<Policy> trained = load_model_policy((dir / "model.safetensors").string());
  const double after = greedy_success_rate([&](const envs::Observation& o) { return trained->act(o); }, config.env);
  std::printf("%s: success %.0f %% before training, %.0f %% after %d episodes\n", name.c_str(), 100 * before,
              100 * after, config.train.episodes);
  fs::remove_all(dir);
  return {before, after};
}

TEST(Learning, SddpgNavArrivesInAnEmptyWorld) {
  RunConfig c = empty_world("sddpg", 3);
  c.agent.epsilon_min = 0.05;
  const auto [before, after] = train_and_evaluate(c, "sddpg");
  EXPECT_LE(before, 0.1);
  EXPECT_GE(after, 0.9);
}

// DDPG and TD3 with their own papers' ingredients and the same budget; the issue asks them to
// show learning, not to match SDDPG-NAV. An untrained actor arrives in none of the missions (a
// 10 m sphere hundreds of metres away is not reached by chance). Measured with this seed on
// these missions: TD3 100 %, bar 70 %. DDPG 56 %, bar 40 %: its saved, Polyak-averaged actor
// trails its online actor (94 %) after 1000 episodes (docs/paper-notes.md, "Saved actor"). The
// margins leave room for another compiler's bits.
TEST(Learning, DdpgLearnsInAnEmptyWorld) {
  const auto [before, after] = train_and_evaluate(empty_world("ddpg", 3), "ddpg");
  EXPECT_LE(before, 0.1);
  EXPECT_GE(after, 0.4);
}

TEST(Learning, Td3LearnsInAnEmptyWorld) {
  const auto [before, after] = train_and_evaluate(empty_world("td3", 3), "td3");
  EXPECT_LE(before, 0.1);
  EXPECT_GE(after, 0.7);
}

}  // namespace
}  // namespace sdnav::nets
