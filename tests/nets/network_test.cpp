#include "nets/agent/network.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/no_grad.h"
#include "core/ops.h"
#include "envs/observation.h"

namespace sdnav::nets {
namespace {

core::Tensor random_batch(int rows, int cols, uint64_t seed) {
  base::Rng rng(seed);
  core::Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return core::Tensor(m);
}

TEST(Network, SddpgActorHasThePapersBlocksAndPyTorchNames) {
  base::Rng rng(0);
  Network actor(sddpg_actor_spec({}), rng);
  std::vector<std::string> names;
  for (const auto& [name, t] : actor.named_parameters()) names.push_back(name + ":" + t.shape_string());
  const std::vector<std::string> expected = {
      "sub_obstacle.0.weight:32x12", "sub_obstacle.0.bias:1x32", "sub_obstacle.2.weight:16x32",
      "sub_obstacle.2.bias:1x16",    "sub_obstacle.4.weight:3x16", "sub_obstacle.4.bias:1x3",
      "sub_target.0.weight:32x4",    "sub_target.0.bias:1x32",   "sub_target.2.weight:16x32",
      "sub_target.2.bias:1x16",      "sub_target.4.weight:3x16", "sub_target.4.bias:1x3",
      "global.0.weight:64x26",       "global.0.bias:1x64",       "global.2.weight:64x64",
      "global.2.bias:1x64",          "global.4.weight:3x64",     "global.4.bias:1x3"};
  EXPECT_EQ(names, expected);
}

// The decomposed forward pass equals the same computation written out by hand from the blocks.
TEST(Network, SddpgForwardIsTheCompositionOfItsBlocks) {
  base::Rng rng(1);
  Network actor(sddpg_actor_spec({}), rng);
  core::NoGradGuard no_grad;
  const core::Tensor s = random_batch(5, envs::kObservationSize, 2);
  auto p = [&](const std::string& n) {
    for (const auto& [name, t] : actor.named_parameters())
      if (name == n) return t;
    throw std::logic_error(n);
  };
  auto mlp3 = [&](const std::string& b, core::Tensor x) {
    x = core::relu(core::linear(x, p(b + ".0.weight"), p(b + ".0.bias")));
    x = core::relu(core::linear(x, p(b + ".2.weight"), p(b + ".2.bias")));
    return core::tanh(core::linear(x, p(b + ".4.weight"), p(b + ".4.bias")));
  };
  const core::Tensor a_o = mlp3("sub_obstacle", core::slice_cols(s, envs::kRanges.begin, envs::kRanges.end));
  const core::Tensor a_g = mlp3("sub_target", core::slice_cols(s, envs::kTarget.begin, envs::kTarget.end));
  const core::Tensor expected = mlp3("global", core::concat({a_o, a_g, s}));
  const core::Tensor got = actor.forward({s});
  ASSERT_EQ(got.rows(), 5);
  ASSERT_EQ(got.cols(), envs::kActionSize);
  EXPECT_TRUE(got.value().isApprox(expected.value(), 1e-6f));
  for (core::Index i = 0; i < got.value().size(); ++i) EXPECT_LE(std::abs(got.value().data()[i]), 1.0f);  // tanh
}

TEST(Network, TargetBranchCanSeeTheInternalState) {
  SddpgActorSizes sizes;
  sizes.target_branch_sees_internal = true;
  const NetworkSpec spec = sddpg_actor_spec(sizes);
  EXPECT_EQ(spec.blocks[1].sizes.front(), envs::kTarget.size() + envs::kInternal.size());
  base::Rng rng(3);
  Network actor(spec, rng);
  EXPECT_EQ(actor.forward({random_batch(2, envs::kObservationSize, 4)}).cols(), envs::kActionSize);
}

// With a memory sub-network the global network reads the three branches and the observation, and
// the memory's columns reach the action only through the memory branch.
TEST(Network, MemorySubNetworkIsTheOnlyWayTheMemoryReachesTheGlobalNetwork) {
  SddpgActorSizes sizes;
  sizes.memory_hidden = {16};
  sizes.memory_output = 5;
  const int width = envs::kObservationSize + 7;
  const NetworkSpec spec = sddpg_actor_spec(sizes, width);
  ASSERT_EQ(spec.blocks.size(), 4u);
  EXPECT_EQ(spec.blocks[2].name, "sub_memory");
  EXPECT_EQ(spec.blocks[2].sizes, (std::vector<int>{7, 16, 5}));
  EXPECT_EQ(spec.blocks[3].sizes.front(), 2 * sizes.branch_output + 5 + envs::kObservationSize);
  EXPECT_EQ(NetworkSpec::from_json(spec.to_json()).to_json(), spec.to_json());

  base::Rng rng(8);
  Network actor(spec, rng);
  core::NoGradGuard no_grad;
  const core::Tensor s = random_batch(4, width, 9);
  core::Matrix other = s.value();
  other.rightCols(7).setConstant(0.5f);  // another memory, the same observation
  const core::Tensor a = actor.forward({s}), b = actor.forward({core::Tensor(other)});
  EXPECT_FALSE(a.value().isApprox(b.value(), 1e-4f));
  // Without a memory the setting changes nothing: the paper's three blocks.
  EXPECT_EQ(sddpg_actor_spec(sizes).to_json(), sddpg_actor_spec({}).to_json());
}

TEST(Network, CriticReadsStateAndAction) {
  base::Rng rng(5);
  Network critic(critic_spec({64, 64}), rng);
  const core::Tensor q = critic.forward({random_batch(7, envs::kObservationSize, 6), random_batch(7, 3, 7)});
  EXPECT_EQ(q.rows(), 7);
  EXPECT_EQ(q.cols(), 1);
  EXPECT_THROW(critic.forward({random_batch(7, envs::kObservationSize, 6)}), std::invalid_argument);
  EXPECT_THROW(critic.forward({random_batch(7, 18, 6), random_batch(7, 3, 7)}), std::invalid_argument);
}

TEST(Network, SpecSurvivesJsonAndRejectsBrokenOnes) {
  const NetworkSpec spec = sddpg_actor_spec({});
  EXPECT_EQ(NetworkSpec::from_json(spec.to_json()).to_json(), spec.to_json());
  nlohmann::json j = spec.to_json();
  j["blocks"][2]["sizes"][0] = 24;
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
  j = spec.to_json();
  j["blocks"][0]["inputs"][0]["end"] = 30;
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
  j = spec.to_json();
  j["blocks"][1]["hidden_activation"] = "swish";
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
  j = spec.to_json();
  j["output"] = "nowhere";
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
  j = spec.to_json();
  j["blocks"][2]["inputs"][0]["from"] = "global";  // reads itself
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
}

// With a hidden LayerNorm each hidden layer is Linear, LayerNorm, activation, as nn.Sequential
// numbers them; the output layer has none; the spec says so in its JSON, and only then.
TEST(Network, LayerNormSitsBetweenEachHiddenLinearAndItsActivation) {
  const NetworkSpec plain = critic_spec({8, 8});
  EXPECT_FALSE(plain.to_json()["blocks"][0].contains("hidden_norm"));
  const NetworkSpec spec = critic_spec({8, 8}, envs::kObservationSize, HiddenNorm::layer_norm);
  EXPECT_EQ(spec.to_json()["blocks"][0]["hidden_norm"], "layer_norm");
  EXPECT_EQ(NetworkSpec::from_json(spec.to_json()).to_json(), spec.to_json());
  base::Rng rng(11);
  Network critic(spec, rng);
  std::vector<std::string> names;
  for (const auto& [name, t] : critic.named_parameters()) names.push_back(name + ":" + t.shape_string());
  const std::vector<std::string> expected = {"q.0.weight:8x23", "q.0.bias:1x8", "q.1.weight:1x8", "q.1.bias:1x8",
                                             "q.3.weight:8x8",  "q.3.bias:1x8", "q.4.weight:1x8", "q.4.bias:1x8",
                                             "q.6.weight:1x8",  "q.6.bias:1x1"};
  EXPECT_EQ(names, expected);
  // The forward pass is the layers written out: each hidden row normalised before its relu.
  core::NoGradGuard no_grad;
  const core::Tensor s = random_batch(4, envs::kObservationSize, 12), a = random_batch(4, 3, 13);
  auto p = [&](const std::string& n) {
    for (const auto& [name, t] : critic.named_parameters())
      if (name == n) return t;
    throw std::logic_error(n);
  };
  auto normalised = [](const core::Tensor& x) {
    const core::Tensor centred = x - core::mean(x, 1);
    return centred * core::rsqrt(core::mean(core::square(centred), 1) + 1e-5f);
  };
  core::Tensor x = core::concat({s, a});
  x = core::relu(normalised(core::linear(x, p("q.0.weight"), p("q.0.bias"))));
  x = core::relu(normalised(core::linear(x, p("q.3.weight"), p("q.3.bias"))));
  const core::Tensor want = core::linear(x, p("q.6.weight"), p("q.6.bias"));
  EXPECT_TRUE(critic.forward({s, a}).value().isApprox(want.value(), 1e-5f));
  // Built from the same draws as the plain critic: a LayerNorm takes nothing from the generator.
  base::Rng same(11);
  Network plain_critic(plain, same);
  EXPECT_EQ(plain_critic.named_parameters()[2].second.value(), critic.named_parameters()[4].second.value());
  nlohmann::json j = spec.to_json();
  j["blocks"][0]["hidden_norm"] = "batch_norm";
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
}

TEST(Network, CloneIsDeepAndEqual) {
  base::Rng rng(8);
  Network actor(mlp_actor_spec({16, 16}), rng);
  auto copy = std::static_pointer_cast<Network>(actor.clone());
  core::NoGradGuard no_grad;
  const core::Tensor s = random_batch(3, envs::kObservationSize, 9);
  EXPECT_EQ(actor.forward({s}).value(), copy->forward({s}).value());
  actor.parameters()[0].mutable_value().setZero();
  EXPECT_NE(copy->parameters()[0].value().norm(), 0.0f);
}

}  // namespace
}  // namespace sdnav::nets
