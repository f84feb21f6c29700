// Optimisers: the update formulas, skipped parameters, and checkpoint state that continues exactly.
#include "core/optim.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/loss.h"
#include "core/sequential.h"

namespace sdnav::core {
namespace {

std::shared_ptr<Sequential> small_net(uint64_t seed) {
  base::Rng rng(seed);
  auto net = std::make_shared<Sequential>();
  net->push_back(std::make_shared<Linear>(3, 5, rng));
  net->push_back(std::make_shared<Tanh>());
  net->push_back(std::make_shared<Linear>(5, 1, rng));
  return net;
}

void train_steps(Sequential& net, Optimizer& opt, int steps) {
  Matrix x(4, 3), y(4, 1);
  x << 1, 2, 3, -1, 0.5f, 0, 0.2f, -0.3f, 0.9f, 2, -2, 1;
  y << 0.5f, -1, 0.25f, 2;
  for (int i = 0; i < steps; ++i) {
    opt.zero_grad();
    mse_loss(net.forward(Tensor(x)), Tensor(y)).backward();
    opt.step();
  }
}

TEST(Adam, FirstStepMovesEachWeightByLrTimesSignOfGrad) {
  // After one step m/(sqrt v) = g/|g| (bias corrected), so |delta| = lr up to eps.
  Tensor w(Matrix::Constant(1, 3, 1.0f), true);
  w.mutable_grad() << 0.5f, -2.0f, 0.01f;
  Adam adam({w}, AdamOptions{.lr = 0.1f});
  adam.step();
  EXPECT_NEAR(w.value()(0, 0), 0.9f, 1e-6);
  EXPECT_NEAR(w.value()(0, 1), 1.1f, 1e-6);
  EXPECT_NEAR(w.value()(0, 2), 0.9f, 1e-5);
  EXPECT_EQ(adam.state().step, 1);
}

TEST(Adam, SkipsParametersThatNeverGotAGrad) {
  Tensor used(Matrix::Ones(1, 2), true), unused(Matrix::Ones(1, 2), true);
  used.mutable_grad().setConstant(1.0f);
  Adam adam({used, unused}, AdamOptions{});
  adam.step();
  EXPECT_EQ(unused.value(), Matrix::Ones(1, 2));
  EXPECT_NE(used.value(), Matrix::Ones(1, 2));
}

TEST(SGD, PlainAndMomentumUpdates) {
  Tensor w(Matrix::Constant(1, 1, 1.0f), true);
  SGD sgd({w}, SGDOptions{.lr = 0.1f, .momentum = 0.5f});
  w.mutable_grad().setConstant(2.0f);
  sgd.step();  // buffer = 2
  EXPECT_FLOAT_EQ(w.value()(0, 0), 0.8f);
  sgd.step();  // buffer = 0.5 * 2 + 2 = 3
  EXPECT_FLOAT_EQ(w.value()(0, 0), 0.5f);
}

TEST(Optimizer, RejectsParametersThatAreNotTrainableLeaves) {
  Tensor constant(Matrix::Ones(1, 1), false);
  EXPECT_THROW(Adam({constant}, AdamOptions{}), std::invalid_argument);
  EXPECT_THROW(Adam({Tensor()}, AdamOptions{}), std::invalid_argument);
  EXPECT_THROW(Adam({Tensor(Matrix::Ones(1, 1), true)}, AdamOptions{.beta1 = 1.0f}), std::invalid_argument);
}

template <class Opt, class Options>
void expect_state_round_trip_continues_identically(Options options, size_t slots_per_param) {
  auto reference = small_net(1);
  Opt reference_opt(reference->parameters(), options);
  train_steps(*reference, reference_opt, 3);

  // Checkpoint: parameter values + optimiser state, restored into fresh objects.
  auto restored = small_net(2);
  copy_parameters(*reference, *restored);
  Opt restored_opt(restored->parameters(), options);
  const OptimizerState saved = reference_opt.state();
  EXPECT_EQ(saved.step, 3);
  EXPECT_EQ(saved.slots.size(), slots_per_param * reference->parameters().size());
  restored_opt.load_state(saved);

  train_steps(*reference, reference_opt, 4);
  train_steps(*restored, restored_opt, 4);
  const auto a = reference->parameters(), b = restored->parameters();
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].value(), b[i].value()) << "parameter " << i;
}

TEST(OptimizerState, AdamSaveLoadContinuesIdentically) {
  expect_state_round_trip_continues_identically<Adam>(AdamOptions{.lr = 0.01f, .weight_decay = 0.1f}, 2);
}

TEST(OptimizerState, SgdSaveLoadContinuesIdentically) {
  expect_state_round_trip_continues_identically<SGD>(SGDOptions{.lr = 0.05f, .momentum = 0.9f}, 1);
}

TEST(OptimizerState, LoadValidatesCountsAndShapes) {
  auto net = small_net(3);
  Adam adam(net->parameters(), AdamOptions{});
  OptimizerState state = adam.state();
  OptimizerState too_few = state;
  too_few.slots.pop_back();
  EXPECT_THROW(adam.load_state(too_few), std::invalid_argument);
  OptimizerState wrong_shape = state;
  wrong_shape.slots[1] = Matrix::Zero(2, 2);
  EXPECT_THROW(adam.load_state(wrong_shape), std::invalid_argument);
  OptimizerState negative = state;
  negative.step = -1;
  EXPECT_THROW(adam.load_state(negative), std::invalid_argument);
  EXPECT_EQ(adam.state().slots.size(), state.slots.size());
}

}  // namespace
}  // namespace sdnav::core
