// Evidence that the agents learn: train in an obstacle-free world (x_d = 0), then fly 50 missions
// the training never saw with the saved model (the deterministic policy) and count arrivals.
//
// The budget is 1000 episodes (about a minute on one core here, half the paper's 2000), with the
// default recipe's settings for SDDPG-NAV (kDefaultRecipe; its ε floor 0.05, from sdnav-1 on, is
// what the last goals near the boundary wall need: docs/results-history.md, "Learning evidence")
// and sdnav-1's for DDPG and TD3 (below).
//
// Each test asks whether one of seeds 3, 4, 5 learns, trying them in turn. One fixed seed was not
// enough: a run is chaotic in its bits, so another instruction-set level or compiler draws another
// run from the same seed, and every algorithm has seeds that collapse in this world. Measured on
// seeds 3-7 under sdnav-1 (1000 episodes, 50 other missions): SDDPG-NAV 80 / 62 / 80 / 82 / 78 % at x86-64-v4
// and 78 / 0 / 0 / 70 / 92 % at x86-64-v3 (seeds 4 and 5 learn, then fly into the ground or the
// ceiling from episode 600 on); TD3 76 / 96 / 84 / 16 / 0 % at v4 and 0 / 86 / 80 / 92 / 40 % at v3
// (its seed 3, the old one-seed test, hovers to the step limit at v3). So the claim a test can
// make on any build is that the algorithm learns (a broken update learns on no seed); how often,
// is a seed-set result (docs/results.md), and the curves themselves are guarded exactly by
// tests/regression. The bars are below every seed that learned.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>

#include "envs/uav_env.h"
#include "nets/agent/action_mapping.h"
#include "nets/policies/policy.h"
#include "nets/agent/recipe.h"
#include "nets/training/trainer.h"

namespace sdnav::nets {
namespace {

namespace fs = std::filesystem;

constexpr int kEvaluationMissions = 50;
constexpr uint64_t kEvaluationSeedBase = 1'000'000;  // training episodes never draw these tasks

RunConfig empty_world(const std::string& algorithm, uint64_t seed, Recipe recipe = kDefaultRecipe) {
  RunConfig c = RunConfig::defaults(algorithm, recipe);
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
  const ActionMapping mapping(config.agent.speed_action, config.env);  // what the trainer sends the world
  const double before =
      greedy_success_rate([&](const envs::Observation& o) { return mapping.to_world(o, untrained.act(o)); }, config.env);
  Trainer(config, dir.string(), Trainer::Start::fresh).run();
  const std::unique_ptr<Policy> trained = load_model_policy((dir / "model.safetensors").string());
  const double after = greedy_success_rate([&](const envs::Observation& o) { return trained->act(o); }, config.env);
  std::printf("%s: success %.0f %% before training, %.0f %% after %d episodes\n", name.c_str(), 100 * before,
              100 * after, config.train.episodes);
  fs::remove_all(dir);
  return {before, after};
}

// Whether one of seeds 3, 4, 5 learns: untrained, the actor arrives in at most 10 % of the missions
// (a 10 m sphere hundreds of metres away is not reached by chance); trained, in at least `bar`.
bool some_seed_learns(const std::function<RunConfig(uint64_t)>& config_for, const std::string& name, double bar) {
  for (uint64_t seed : {3, 4, 5}) {
    const auto [before, after] = train_and_evaluate(config_for(seed), name + "_seed" + std::to_string(seed));
    EXPECT_LE(before, 0.1) << name << " seed " << seed << " arrives before training";
    if (before <= 0.1 && after >= bar) return true;
  }
  return false;
}

// On these missions seed 3 reached 100 % at x86-64-v4 under sdnav-2 and 94 % / 90 % / 96 % at
// v4 / x86-64-v3 / portable under sdnav-1; under sdnav-3 the test passes at v4.
TEST(Learning, SddpgNavArrivesInAnEmptyWorld) {
  EXPECT_TRUE(some_seed_learns([](uint64_t seed) { return empty_world("sddpg", seed); }, "sddpg", 0.6));
}

// DDPG and TD3 with their own papers' ingredients and the same budget; the issue asks them to
// show learning, not to match SDDPG-NAV. They are trained under sdnav-1 here (the paper's reward,
// eq. (1)'s Δv action): under sdnav-2 both hover in this empty world (0 % on seeds 3, 4, 5 each at
// x86-64-v4; TD3 seed 3: 70 % strays, the rest into the boundary wall; DDPG seed 3 learns with Δv, 0 % with
// the target speed), while in ENV-I, the task, sdnav-2 is their better recipe (docs/results.md).
// Seed 3 on these missions under sdnav-1: DDPG 100 % (v4), 76 % (v3), 56 % (portable; its seed 4
// collapses there, 2 %); TD3 72 % (v4), 0 % (v3, where seed 4 reaches 94 %), 100 % (portable).
TEST(Learning, DdpgLearnsInAnEmptyWorld) {
  EXPECT_TRUE(some_seed_learns([](uint64_t seed) { return empty_world("ddpg", seed, Recipe::sdnav1); }, "ddpg", 0.4));
}

TEST(Learning, Td3LearnsInAnEmptyWorld) {
  EXPECT_TRUE(some_seed_learns([](uint64_t seed) { return empty_world("td3", seed, Recipe::sdnav1); }, "td3", 0.5));
}

}  // namespace
}  // namespace sdnav::nets
