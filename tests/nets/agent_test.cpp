#include "nets/agent/agent.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace sdnav::nets {
namespace {

AgentConfig small(const std::string& algorithm) {
  AgentConfig c = AgentConfig::defaults(algorithm);
  c.sddpg_actor.global_hidden = {16, 16};
  c.actor_hidden = {16, 16};
  c.critic_hidden = {16, 16};
  c.batch_size = 8;
  c.learning_starts = 8;
  return c;
}

envs::Observation observation(uint64_t seed) {
  base::Rng rng(seed);
  envs::Observation o;
  for (float& v : o) v = static_cast<float>(rng.uniform(-1, 1));
  return o;
}

Batch random_batch(uint64_t seed, int rows = 8) {
  base::Rng rng(seed);
  Batch b;
  auto fill = [&](core::Matrix& m, int cols, double lo, double hi) {
    m.resize(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(lo, hi));
  };
  fill(b.observation, envs::kObservationSize, -1, 1);
  fill(b.next_observation, envs::kObservationSize, -1, 1);
  fill(b.action, envs::kActionSize, -1, 1);
  fill(b.reward, 1, -5, 5);
  b.not_terminated = core::Matrix::Ones(rows, 1);
  b.steps = core::Matrix::Ones(rows, 1);  // one-step transitions, as the replay buffer gives them at n_step 1
  return b;
}

TEST(Agent, ActionsStayInTheUnitBoxWithAndWithoutNoise) {
  for (const char* algo : {"sddpg", "ddpg", "td3"}) {
    AgentConfig c = small(algo);
    c.epsilon_start = 10;  // noise far larger than the box
    c.ou.sigma = 5;
    c.gaussian_sigma = 5;
    Agent agent(c, 1);
    for (int i = 0; i < 50; ++i) {
      for (float a : agent.explore(observation(i))) EXPECT_TRUE(a >= -1 && a <= 1) << algo << " " << a;
      for (float a : agent.act(observation(i))) EXPECT_TRUE(a >= -1 && a <= 1) << algo << " " << a;
    }
  }
}

TEST(Agent, EpsilonDecaysPerEpisodeToItsFloor) {
  Agent agent(small("sddpg"), 0);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.7);
  agent.end_episode();
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.7 - 0.002);
  for (int i = 0; i < 1000; ++i) agent.end_episode();
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.001);
  Agent ddpg(small("ddpg"), 0);
  ddpg.end_episode();
  EXPECT_DOUBLE_EQ(ddpg.epsilon(), 1.0);  // constant noise for the baselines
}

TEST(Agent, CriticLearnsAFixedBatch) {
  Agent agent(small("sddpg"), 2);
  const Batch batch = random_batch(3);
  const float first = agent.update(batch).critic_loss;
  float last = first;
  for (int i = 0; i < 300; ++i) last = agent.update(batch).critic_loss;
  EXPECT_LT(last, 0.2f * first);
}

// The actor's action penalty keeps its outputs off the box's edges, where tanh saturates: the
// same agent and batches, with and without it.
TEST(Agent, ActionPenaltyKeepsTheActorOffTheEdges) {
  auto mean_abs_action = [](double action_l2) {
    AgentConfig c = small("ddpg");
    c.action_l2 = action_l2;
    Agent agent(c, 4);
    for (int i = 0; i < 400; ++i) agent.update(random_batch(100 + i % 4));
    double sum = 0;
    for (int i = 0; i < 40; ++i)
      for (float a : agent.act(observation(500 + i))) sum += std::abs(a);
    return sum / (40 * envs::kActionSize);
  };
  const double plain = mean_abs_action(0), penalised = mean_abs_action(50);
  EXPECT_GT(plain, 0.5) << "without the penalty the critic drives the actor towards the edges";
  EXPECT_LT(penalised, 0.5 * plain);
}

TEST(Agent, Td3UpdatesTheActorEverySecondStep) {
  Agent agent(small("td3"), 4);
  const Batch batch = random_batch(5);
  EXPECT_FALSE(agent.update(batch).actor_loss.has_value());
  EXPECT_TRUE(agent.update(batch).actor_loss.has_value());
  EXPECT_FALSE(agent.update(batch).actor_loss.has_value());
}

TEST(Agent, SameSeedSameAgentDifferentSeedDifferentAgent) {
  Agent a(small("sddpg"), 7), b(small("sddpg"), 7), c(small("sddpg"), 8);
  EXPECT_EQ(a.act(observation(1)), b.act(observation(1)));
  EXPECT_NE(a.act(observation(1)), c.act(observation(1)));
}

// A restored agent continues exactly: same exploration, same losses, same parameters.
TEST(Agent, SavedStateContinuesIdentically) {
  Agent a(small("td3"), 11);
  for (int i = 0; i < 5; ++i) {
    a.update(random_batch(20 + i));
    a.explore(observation(i));
    a.end_episode();
  }
  core::TensorFile file;
  a.save_state(file, "agent.");
  Agent b(small("td3"), 999);
  b.load_state(core::parse_safetensors(core::serialize_safetensors(file)), "agent.");
  for (int i = 0; i < 5; ++i) {
    const Batch batch = random_batch(40 + i);
    EXPECT_EQ(a.update(batch).critic_loss, b.update(batch).critic_loss);
    EXPECT_EQ(a.explore(observation(i)), b.explore(observation(i)));
  }
  EXPECT_EQ(a.epsilon(), b.epsilon());
  EXPECT_EQ(a.act(observation(77)), b.act(observation(77)));
}

// Every number of the saved state is read strictly (core/state_reader.h), and a malformed one is
// refused with its key, where std::stoll said "stoll" and took "12x" as 12.
TEST(Agent, AMalformedSavedEntryIsRefusedNamingItsKey) {
  Agent a(small("td3"), 11);
  core::TensorFile file;
  a.save_state(file, "agent.");
  const std::vector<std::array<std::string, 3>> cases = {
      {"agent.updates", "12x", "checkpoint entry 'agent.updates' must be a whole number in [0, 9223372036854775807], got '12x'"},
      {"agent.actor_adam.step", "-3", "checkpoint entry 'agent.actor_adam.step' must be a whole number"},
      {"agent.epsilon", "nan", "checkpoint entry 'agent.epsilon' must be a finite number, got 'nan'"},
      {"agent.ou", "[0.1, 0.2", "checkpoint entry 'agent.ou' must be a JSON list of finite numbers, got '[0.1, 0.2'"}};
  for (const auto& [key, text, message] : cases) {
    core::TensorFile bad = file;
    ASSERT_TRUE(bad.metadata.count(key)) << key;
    bad.metadata[key] = text;
    Agent b(small("td3"), 3);
    EXPECT_THAT([&] { b.load_state(bad, "agent."); },
                testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(message)));
  }
}

// A checkpoint whose networks read but whose later parts do not changes nothing of the agent: its
// networks, optimisers, random streams, noise, epsilon and update count are the ones it had.
TEST(Agent, ALoadThatFailsHalfWayLeavesTheAgentAsItWas) {
  Agent a(small("td3"), 11);
  for (int i = 0; i < 3; ++i) a.update(random_batch(60 + i));
  core::TensorFile saved;
  a.save_state(saved, "agent.");
  const auto truncated = [](core::TensorFile f, const std::string& name) {
    for (core::TensorRecord& r : f.tensors)
      if (r.name == name) {
        r.shape = {1};
        r.data.resize(1);
      }
    return f;
  };
  const auto with = [](core::TensorFile f, const std::string& key, const std::string& text) {
    f.metadata[key] = text;
    return f;
  };
  const std::vector<core::TensorFile> broken = {
      truncated(saved, "agent.critic1_adam.slot.0"), with(saved, "agent.smoothing_rng", "xoshiro256** 1 2"),
      with(saved, "agent.ou", "[0.1]"), with(saved, "agent.updates", "-1")};
  Agent b(small("td3"), 12);
  for (int i = 0; i < 2; ++i) {
    b.update(random_batch(70 + i));
    b.explore(observation(i));
    b.end_episode();
  }
  core::TensorFile before;
  b.save_state(before, "agent.");
  ASSERT_NE(core::serialize_safetensors(before), core::serialize_safetensors(saved));
  for (size_t i = 0; i < broken.size(); ++i) {
    EXPECT_THROW(b.load_state(broken[i], "agent."), std::runtime_error) << i;
    core::TensorFile after;
    b.save_state(after, "agent.");
    EXPECT_EQ(core::serialize_safetensors(after), core::serialize_safetensors(before)) << i;
  }
}

}  // namespace
}  // namespace sdnav::nets
