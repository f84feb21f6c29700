// State dicts (core/state_dict.h): the documented names, a round trip, and the refusals.
#include "core/state_dict.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/activation.h"
#include "core/linear.h"
#include "core/loss.h"
#include "core/sequential.h"

namespace sdnav::core {
namespace {

std::shared_ptr<Sequential> small_mlp(uint64_t seed) {
  base::Rng rng(seed);
  auto m = std::make_shared<Sequential>();
  m->push_back(std::make_shared<Linear>(3, 4, rng));
  m->push_back(std::make_shared<ReLU>());
  m->push_back(std::make_shared<Linear>(4, 2, rng));
  return m;
}

// Two Adam steps on a fixed batch, so the moments are not zero.
void train_twice(Module& m, Adam& adam) {
  Matrix x(2, 3);
  x << 1, 2, 3, -1, 0.5f, 2;
  for (int i = 0; i < 2; ++i) {
    Tensor loss = mse_loss(dynamic_cast<UnaryModule&>(m).forward(Tensor(x)), Tensor(Matrix::Ones(2, 2)));
    adam.zero_grad();
    loss.backward();
    adam.step();
  }
}

TEST(StateDict, ModuleEntriesAreThePrefixedParameterNames) {
  TensorFile file;
  save_state_dict(*small_mlp(1), file, "net.");
  ASSERT_EQ(file.tensors.size(), 4u);
  EXPECT_EQ(file.tensors[0].name, "net.0.weight");
  EXPECT_EQ(file.tensors[0].shape, (std::vector<int64_t>{4, 3}));
  EXPECT_EQ(file.tensors[1].name, "net.0.bias");
  EXPECT_EQ(file.tensors[1].shape, (std::vector<int64_t>{4}));  // PyTorch's shape, as model files store it
  EXPECT_EQ(file.tensors[3].name, "net.2.bias");
}

// Early checkpoints held biases [1, out]; such a file is refused, and the module keeps every value.
TEST(StateDict, ABiasStoredAsOneRowIsRefusedAndNothingLoads) {
  TensorFile file;
  const auto saved = small_mlp(1);
  save_state_dict(*saved, file, "net.");
  for (TensorRecord& t : file.tensors)
    if (t.name == "net.2.bias") t.shape = {1, t.shape[0]};
  auto loaded = small_mlp(2);
  const Matrix first_weight = loaded->named_parameters()[0].second.value();
  EXPECT_THAT([&] { load_state_dict(*loaded, file, "net."); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("net.2.bias has the wrong size")));
  EXPECT_EQ(loaded->named_parameters()[0].second.value(), first_weight);
}

TEST(StateDict, ModuleAndOptimiserRoundTrip) {
  auto trained = small_mlp(1);
  Adam adam(trained->parameters(), AdamOptions{.lr = 0.01f});
  train_twice(*trained, adam);
  TensorFile file;
  save_state_dict(*trained, file, "net.");
  save_state_dict(adam, file, "net_adam.");
  EXPECT_EQ(file.meta("net_adam.step"), "2");
  EXPECT_NE(file.find("net_adam.slot.0"), nullptr);

  auto restored = small_mlp(2);
  Adam restored_adam(restored->parameters(), AdamOptions{.lr = 0.01f});
  load_state_dict(*restored, file, "net.");
  load_state_dict(restored_adam, file, "net_adam.");
  const auto a = trained->named_parameters(), b = restored->named_parameters();
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].second.value(), b[i].second.value()) << a[i].first;
  const OptimizerState sa = adam.state(), sb = restored_adam.state();
  EXPECT_EQ(sa.step, sb.step);
  for (size_t i = 0; i < sa.slots.size(); ++i) EXPECT_EQ(sa.slots[i], sb.slots[i]) << i;
  // Both continue identically.
  train_twice(*trained, adam);
  train_twice(*restored, restored_adam);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].second.value(), b[i].second.value()) << a[i].first;
}

TEST(StateDict, MissingOrMisshapenEntriesAreRefusedByName) {
  TensorFile file;
  save_state_dict(*small_mlp(1), file, "net.");
  auto m = small_mlp(2);
  EXPECT_THROW(load_state_dict(*m, file, "other."), std::runtime_error);
  file.tensors[2].data.pop_back();
  file.tensors[2].shape = {1, 7};
  try {
    load_state_dict(*m, file, "net.");
    FAIL() << "a tensor of the wrong size was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("net.2.weight"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sdnav::core
