// Module bookkeeping, Linear's initialisation, Sequential, deep copies and target-network updates.
#include "core/module.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/loss.h"
#include "core/ops.h"
#include "core/sequential.h"

namespace sdnav::core {
namespace {

// The anchors' sub-network shape with a nested module, to exercise dotted names.
class TwoBranch : public Cloneable<TwoBranch> {
 public:
  explicit TwoBranch(base::Rng& rng) {
    scale_ = register_parameter("scale", Matrix::Ones(1, 3));
    branch_ = register_module("sub_obstacle", std::make_shared<Sequential>());
    branch_->push_back(std::make_shared<Linear>(4, 5, rng));
    branch_->push_back(std::make_shared<ReLU>());
    branch_->push_back(std::make_shared<Linear>(5, 3, rng));
  }
  Tensor forward(const Tensor& x) { return branch_->forward(x) * scale_; }
  std::shared_ptr<Module> empty_like() const override {
    base::Rng unused(0);
    return std::make_shared<TwoBranch>(unused);
  }

 private:
  Tensor scale_;
  std::shared_ptr<Sequential> branch_;
};

TEST(Module, NamedParametersAreDottedInTorchOrder) {
  base::Rng rng(1);
  TwoBranch net(rng);
  std::vector<std::string> names;
  for (const auto& [name, tensor] : net.named_parameters()) {
    names.push_back(name);
    EXPECT_TRUE(tensor.requires_grad()) << name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"scale", "sub_obstacle.0.weight", "sub_obstacle.0.bias",
                                             "sub_obstacle.2.weight", "sub_obstacle.2.bias"}));
  EXPECT_EQ(net.parameters().size(), 5u);
  EXPECT_EQ(net.parameters()[1].rows(), 5);  // weight is out x in
  EXPECT_EQ(net.parameters()[1].cols(), 4);
  EXPECT_EQ(net.parameters()[2].rows(), 1);  // bias is 1 x out
  EXPECT_EQ(net.parameters()[2].cols(), 5);
}

TEST(Module, RejectsBadAndDuplicateNames) {
  base::Rng rng(1);
  Sequential seq;
  EXPECT_THROW(seq.register_parameter("", Matrix::Ones(1, 1)), std::invalid_argument);
  EXPECT_THROW(seq.register_parameter("a.b", Matrix::Ones(1, 1)), std::invalid_argument);
  seq.register_parameter("w", Matrix::Ones(1, 1));
  EXPECT_THROW(seq.register_parameter("w", Matrix::Ones(1, 1)), std::invalid_argument);
  EXPECT_THROW(seq.register_module("w", std::make_shared<ReLU>()), std::invalid_argument);
}

TEST(Module, ZeroGradZeroesEveryParameterGrad) {
  base::Rng rng(1);
  TwoBranch net(rng);
  sum(net.forward(Tensor(Matrix::Ones(2, 4)))).backward();
  for (const Tensor& p : net.parameters()) ASSERT_EQ(p.grad().rows(), p.rows());
  net.zero_grad();
  for (const Tensor& p : net.parameters()) EXPECT_EQ(p.grad().cwiseAbs().maxCoeff(), 0.0f);
}

TEST(FrozenParameters, FreezesForItsScopeAndRestoresEachParameter) {
  base::Rng rng(3);
  TwoBranch net(rng);
  std::vector<Tensor> params = net.parameters();
  params[0].set_requires_grad(false);  // frozen before the guard: must stay frozen after it
  {
    const FrozenParameters frozen(net);
    for (const Tensor& p : net.parameters()) EXPECT_FALSE(p.requires_grad());
  }
  EXPECT_FALSE(params[0].requires_grad());
  for (size_t i = 1; i < params.size(); ++i) EXPECT_TRUE(params[i].requires_grad()) << i;
  try {
    const FrozenParameters frozen(net);
    throw std::runtime_error("leaves the scope");
  } catch (const std::runtime_error&) {
  }
  for (size_t i = 1; i < params.size(); ++i) EXPECT_TRUE(params[i].requires_grad()) << i;
}

// The actor step's claim: through a frozen critic the input gradient is the same to the bit, and
// the frozen weights receive nothing.
TEST(FrozenParameters, BackwardThroughAFrozenModuleGivesTheSameInputGradient) {
  base::Rng rng(4);
  Sequential critic;
  critic.push_back(std::make_shared<Linear>(5, 64, rng));
  critic.push_back(std::make_shared<ReLU>());
  critic.push_back(std::make_shared<Linear>(64, 64, rng));
  critic.push_back(std::make_shared<ReLU>());
  critic.push_back(std::make_shared<Linear>(64, 1, rng));
  Matrix x(128, 5);
  for (Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(rng.uniform(-2, 2));
  auto input_grad = [&](bool freeze) {
    critic.zero_grad();
    Tensor in(x, true);
    std::optional<FrozenParameters> frozen;
    if (freeze) frozen.emplace(critic);
    mean(critic.forward(in)).backward();
    return in.grad();
  };
  const Matrix trained = input_grad(false);
  for (const Tensor& p : critic.parameters()) ASSERT_GT(p.grad().cwiseAbs().sum(), 0.0f);
  const Matrix frozen = input_grad(true);
  EXPECT_EQ(frozen, trained);
  for (const Tensor& p : critic.parameters()) EXPECT_EQ(p.grad().cwiseAbs().sum(), 0.0f);
}

TEST(Linear, InitialisesLikeTorchFromTheRng) {
  base::Rng rng(3), replay(3);
  const Index in = 16, out = 4;
  Linear layer(in, out, rng);
  const double bound = 1.0 / std::sqrt(16.0);
  // Weight row-major first, then bias, each U(-1/sqrt(in), 1/sqrt(in)) as floats.
  for (Index i = 0; i < layer.weight().value().size(); ++i)
    EXPECT_EQ(layer.weight().value().data()[i], static_cast<float>(replay.uniform(-bound, bound)));
  for (Index i = 0; i < out; ++i) EXPECT_EQ(layer.bias().value()(0, i), static_cast<float>(replay.uniform(-bound, bound)));
  EXPECT_LE(layer.weight().value().cwiseAbs().maxCoeff(), bound);
  EXPECT_THROW(Linear(0, 3, rng), std::invalid_argument);
}

TEST(Linear, ForwardIsXTimesWeightTransposedPlusBias) {
  base::Rng rng(4);
  Linear layer(3, 2, rng);
  Matrix x(2, 3);
  x << 1, 2, 3, -1, 0, 0.5f;
  const Matrix expected = (x * layer.weight().value().transpose()).rowwise() + layer.bias().value().row(0);
  EXPECT_TRUE(layer.forward(Tensor(x)).value().isApprox(expected));
}

TEST(Sequential, FusedForwardEqualsLayerByLayer) {
  base::Rng rng(5);
  Sequential seq;
  auto l0 = std::make_shared<Linear>(3, 6, rng);
  auto l1 = std::make_shared<Linear>(6, 2, rng);
  auto l2 = std::make_shared<Linear>(2, 2, rng);
  seq.push_back(l0, activation_named("relu"));     // fused
  seq.push_back(l1, activation_named("tanh"));     // fused
  seq.push_back(l2, activation_named("sigmoid"));  // two steps
  base::Rng data(6);
  Matrix x(4, 3);
  for (Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(data.uniform(-2, 2));
  const Tensor input(x);
  EXPECT_EQ(seq.forward(input).value(), sigmoid(l2->forward(tanh(l1->forward(relu(l0->forward(input)))))).value());
  EXPECT_EQ(seq.size(), 6u);  // nn.Sequential's numbering: the activations are children too
  EXPECT_EQ(seq.named_parameters()[2].first, "2.weight");
  // A clone keeps the fusion and the values.
  const std::shared_ptr<Sequential> copy = seq.clone();
  EXPECT_EQ(copy->forward(input).value(), seq.forward(input).value());
}

// Each word of the table is its op, as a module and after a Linear (fused or not).
TEST(Activation, EachWordIsItsOpAsAModuleAndAfterALinear) {
  const std::vector<std::pair<const char*, Tensor (*)(const Tensor&)>> ops = {
      {"relu", relu}, {"tanh", tanh}, {"sigmoid", sigmoid}, {"identity", [](const Tensor& x) { return x; }}};
  base::Rng rng(8);
  Matrix x(3, 4);
  for (Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(rng.uniform(-3, 3));
  const Tensor input(x);
  for (const auto& [word, op] : ops) {
    const Activation& activation = activation_named(word);
    EXPECT_EQ(activation.name, word);
    EXPECT_EQ(find_activation(word), &activation);
    EXPECT_EQ(ActivationModule(activation).forward(input).value(), op(input).value()) << word;
    auto layer = std::make_shared<Linear>(4, 2, rng);
    Sequential seq;
    seq.push_back(layer, activation);
    EXPECT_EQ(seq.forward(input).value(), op(layer->forward(input)).value()) << word;
    EXPECT_EQ(seq.size(), 2u) << word;
  }
}

TEST(Activation, AnUnknownWordIsRefusedNamingTheKnownOnes) {
  EXPECT_EQ(find_activation("swish"), nullptr);
  try {
    activation_named("swish");
    FAIL() << "an unknown activation must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown activation \"swish\" (one of relu, tanh, sigmoid, identity)");
  }
}

TEST(Clone, IsADeepIndependentCopy) {
  base::Rng rng(7);
  TwoBranch net(rng);
  const std::shared_ptr<TwoBranch> copy = net.clone();  // typed by Cloneable
  const Tensor x(Matrix::Constant(2, 4, 0.3f));
  EXPECT_EQ(copy->forward(x).value(), net.forward(x).value());
  auto original = net.parameters(), copied = copy->parameters();
  for (size_t i = 0; i < original.size(); ++i) {
    EXPECT_NE(original[i].impl(), copied[i].impl());
    EXPECT_EQ(original[i].value(), copied[i].value());
  }
  // Training the copy changes neither the original's values nor its grads.
  const Matrix before = original[1].value();
  sum(copy->forward(x)).backward();
  copied[1].mutable_value().array() += 1.0f;
  EXPECT_EQ(original[1].value(), before);
  EXPECT_EQ(original[1].grad().size(), 0);
}

TEST(TargetUpdates, SoftUpdateIsPolyakAverage) {
  base::Rng rng(8);
  TwoBranch source(rng), target(rng);
  const auto src = source.parameters(), dst = target.parameters();
  std::vector<Matrix> before;
  for (const Tensor& t : dst) before.push_back(t.value());
  soft_update(source, target, 0.25f);
  for (size_t i = 0; i < dst.size(); ++i) {
    const Matrix expected = before[i] * 0.75f + src[i].value() * 0.25f;
    EXPECT_EQ(dst[i].value(), expected);
  }
  soft_update(source, target, 1.0f);
  for (size_t i = 0; i < dst.size(); ++i) EXPECT_EQ(dst[i].value(), src[i].value());
  EXPECT_THROW(soft_update(source, target, 1.5f), std::invalid_argument);
}

TEST(TargetUpdates, CopyParametersChecksArchitecture) {
  base::Rng rng(9);
  TwoBranch a(rng), b(rng);
  copy_parameters(a, b);
  EXPECT_EQ(a.parameters()[3].value(), b.parameters()[3].value());
  Linear other(4, 5, rng);
  EXPECT_THROW(copy_parameters(a, other), std::invalid_argument);
  Linear wide(4, 5, rng), narrow(4, 6, rng);
  try {
    soft_update(wide, narrow, 0.1f);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("5x4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("6x4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sdnav::core
