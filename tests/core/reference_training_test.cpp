// A small MLP trained a few optimiser steps matches PyTorch number for number (to float rounding).
// The reference, tests/data/adam_reference.json, was written once by
// tests/data/make_adam_reference.py (torch 1.13 from Debian); this test needs no torch.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/loss.h"
#include "core/optim.h"
#include "core/sequential.h"
#include "torch_reference.h"

namespace sdnav::core {
namespace {

using testing::matrix_from_json;

nlohmann::json load_reference() { return testing::load_torch_reference("adam_reference.json"); }

// The script's network: 3 -> 8 (relu) -> 8 (tanh) -> 2, parameters overwritten from the file.
std::shared_ptr<Sequential> build_network(const nlohmann::json& params) {
  base::Rng rng(0);
  auto net = std::make_shared<Sequential>();
  net->push_back(std::make_shared<Linear>(3, 8, rng));
  net->push_back(std::make_shared<ReLU>());
  net->push_back(std::make_shared<Linear>(8, 8, rng));
  net->push_back(std::make_shared<Tanh>());
  net->push_back(std::make_shared<Linear>(8, 2, rng));
  for (auto& [name, tensor] : net->named_parameters()) tensor.mutable_value() = matrix_from_json(params.at(name));
  return net;
}

void expect_parameters_near(const Module& net, const nlohmann::json& expected, int step) {
  for (const auto& [name, tensor] : net.named_parameters()) {
    const Matrix want = matrix_from_json(expected.at(name));
    ASSERT_EQ(want.rows(), tensor.rows()) << name;
    ASSERT_EQ(want.cols(), tensor.cols()) << name;
    const float error = (want - tensor.value()).cwiseAbs().maxCoeff();
    EXPECT_LT(error, 2e-6f) << name << " after step " << step;
  }
}

std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const Module& net) {
  if (name == "adam_smooth_l1")
    return std::make_unique<Adam>(net.parameters(), AdamOptions{.lr = 0.01f, .weight_decay = 0.01f});
  if (name == "adam_defaults_mse") return std::make_unique<Adam>(net.parameters(), AdamOptions{.lr = 0.05f});
  if (name == "sgd_momentum_mse")
    return std::make_unique<SGD>(net.parameters(), SGDOptions{.lr = 0.1f, .momentum = 0.9f, .weight_decay = 0.001f});
  ADD_FAILURE() << "unknown case " << name;
  return nullptr;
}

TEST(ReferenceTraining, MatchesTorchStepByStep) {
  const nlohmann::json reference = load_reference();
  ASSERT_EQ(reference.at("cases").size(), 3u);
  for (const auto& c : reference.at("cases")) {
    const std::string name = c.at("name");
    SCOPED_TRACE(name);
    auto net = build_network(c.at("initial"));
    auto optimizer = make_optimizer(name, *net);
    ASSERT_TRUE(optimizer);
    const Tensor x(matrix_from_json(c.at("x"))), y(matrix_from_json(c.at("y")));
    int step = 0;
    for (const auto& expected : c.at("steps")) {
      ++step;
      optimizer->zero_grad();
      Tensor loss = name == "adam_smooth_l1" ? smooth_l1_loss(net->forward(x), y) : mse_loss(net->forward(x), y);
      loss.backward();
      optimizer->step();
      const float want = expected.at("loss").get<float>();
      EXPECT_NEAR(loss.item(), want, 2e-6f * std::max(1.0f, std::abs(want))) << "loss at step " << step;
      expect_parameters_near(*net, expected.at("params"), step);
    }
  }
}

}  // namespace
}  // namespace sdnav::core
