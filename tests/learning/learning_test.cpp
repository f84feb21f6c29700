// Evidence that the agents learn: train in an obstacle-free world (x_d = 0), then fly 50 missions
// the training never saw with the deterministic policy μ(s) and count arrivals.
//
// The budget is 1000 episodes (about a minute on one core here, half the paper's 2000). ε's floor
// is raised from the paper's 0.001 to 0.05 for SDDPG-NAV: with the paper's floor ε is gone after
// 350 episodes, and the last goals it misses, those next to the boundary wall, need the
// exploration (docs/results.md, "Learning evidence": seeds 2 and 3 reach 75 % and 83 % with 0.001,
// 89 % and 91 % with 0.05).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "envs/uav_env.h"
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

double greedy_success_rate(const Agent& agent, const envs::EnvConfig& world) {
  envs::UavEnv env(world);
  int arrived = 0;
  for (int m = 0; m < kEvaluationMissions; ++m) {
    envs::Observation obs = env.reset(kEvaluationSeedBase + m).observation;
    while (true) {
      const envs::StepResult r = env.step(agent.act(obs));
      obs = r.observation;
      if (r.terminated || r.truncated) {
        arrived += r.info.outcome == envs::Outcome::success;
        break;
      }
    }
  }
  return static_cast<double>(arrived) / kEvaluationMissions;
}

// Trains `config` and returns {success before training, success after}.
std::pair<double, double> train_and_evaluate(const RunConfig& config, const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("sdnav_learning_" + name);
  fs::remove_all(dir);
  const double before = greedy_success_rate(Agent(config.agent, config.train.seed), config.env);
  Trainer trainer(config, dir.string(), false);
  trainer.run();
  const double after = greedy_success_rate(trainer.agent(), config.env);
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

// DDPG and TD3 with their own papers' ingredients and the same budget. Their bar is 70 %: an
// untrained actor arrives in none (a 10 m sphere hundreds of metres away is not reached by
// chance), and on the evaluation protocol they reached 82 % (DDPG) and 96 % (TD3) with this seed
// (94 % and 100 % on these 50 missions); 70 leaves room for another compiler's bits.
TEST(Learning, DdpgLearnsInAnEmptyWorld) {
  const auto [before, after] = train_and_evaluate(empty_world("ddpg", 3), "ddpg");
  EXPECT_LE(before, 0.1);
  EXPECT_GE(after, 0.7);
}

TEST(Learning, Td3LearnsInAnEmptyWorld) {
  const auto [before, after] = train_and_evaluate(empty_world("td3", 3), "td3");
  EXPECT_LE(before, 0.1);
  EXPECT_GE(after, 0.7);
}

}  // namespace
}  // namespace sdnav::nets
