// Tensor handle semantics, backward() bookkeeping and NoGradGuard.
#include "core/tensor.h"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "core/no_grad.h"
#include "core/ops.h"

namespace sdnav::core {
namespace {

Matrix filled(Index rows, Index cols, float start) {
  Matrix m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = start + 0.5f * static_cast<float>(i);
  return m;
}

TEST(Tensor, DefaultIsUndefinedAndThrowsOnUse) {
  Tensor t;
  EXPECT_FALSE(t.defined());
  EXPECT_FALSE(t.requires_grad());
  EXPECT_THROW(t.value(), std::logic_error);
}

TEST(Tensor, CopiesShareValueAndGrad) {
  Tensor a(filled(2, 3, 1.0f), true);
  Tensor b = a;
  b.mutable_value()(0, 0) = 42.0f;
  EXPECT_EQ(a.value()(0, 0), 42.0f);
  b.mutable_grad()(1, 2) = 7.0f;
  EXPECT_EQ(a.grad()(1, 2), 7.0f);
  EXPECT_EQ(a.grad().rows(), 2);
  EXPECT_EQ(a.grad()(0, 0), 0.0f);
}

TEST(Tensor, ItemNeedsOneByOne) {
  EXPECT_FLOAT_EQ(Tensor(Matrix::Constant(1, 1, 3.5f)).item(), 3.5f);
  try {
    Tensor(filled(2, 3, 0.0f)).item();
    FAIL() << "item on 2x3 must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2x3"), std::string::npos) << e.what();
  }
}

TEST(Tensor, BackwardAccumulatesIntoLeavesAndFreesTheGraph) {
  Tensor w(filled(2, 2, 1.0f), true);
  Tensor x(filled(3, 2, -1.0f), false);
  Tensor loss = sum(matmul(x, w));
  loss.backward();
  const Matrix expected = x.value().transpose() * Matrix::Ones(3, 2);
  EXPECT_TRUE(w.grad().isApprox(expected)) << w.grad();
  EXPECT_EQ(x.grad().size(), 0) << "a constant input gets no grad";
  // Graph freed: a second backward through the same loss is refused.
  EXPECT_THROW(loss.backward(), std::invalid_argument);
  // A new graph accumulates (+=) into the same leaf grad.
  sum(matmul(x, w)).backward();
  EXPECT_TRUE(w.grad().isApprox(2.0f * expected));
}

TEST(Tensor, SharedSubexpressionGetsBothContributions) {
  Tensor x(filled(1, 3, 0.5f), true);
  Tensor y = x * x;           // used twice below
  Tensor loss = sum(y + y);   // d/dx = 4x
  loss.backward();
  EXPECT_TRUE(x.grad().isApprox(4.0f * x.value())) << x.grad();
}

// Every op's backward goes through the one accumulation path: its first visit sets the grad, a
// later one adds to it. With the leaf used once per graph, two graphs give exactly twice the grad
// of one, and a graph that sums two copies, one scaled by 0.5, exactly 1.5 times it.
TEST(Tensor, EveryOpAddsItsContributionToTheGradAlreadyThere) {
  const Tensor weights(filled(3, 4, 0.25f)), other(filled(3, 4, 1.5f)), square_weight(filled(4, 4, -2.0f));
  const Tensor bias(filled(1, 4, 0.1f));
  struct Case {
    const char* name;
    Index rows, cols;  // the leaf's shape
    std::function<Tensor(const Tensor&)> op;
  };
  const std::vector<Case> cases = {
      {"relu", 3, 4, [](const Tensor& x) { return relu(x - 1.0f); }},
      {"mul", 3, 4, [&](const Tensor& x) { return x * other; }},
      {"mul, broadcast row", 1, 4, [&](const Tensor& x) { return other * x; }},
      {"slice_cols", 3, 6, [](const Tensor& x) { return slice_cols(x, 1, 5); }},
      {"concat", 3, 2, [&](const Tensor& x) { return concat({x, slice_cols(other, 0, 2)}); }},
      {"sum", 3, 4, [](const Tensor& x) { return sum(x) * 1.0f; }},
      {"mean over rows", 3, 4, [](const Tensor& x) { return mean(x, 0); }},
      {"sum over columns", 3, 4, [](const Tensor& x) { return sum(x, 1); }},
      {"matmul", 3, 4, [&](const Tensor& x) { return matmul(x, square_weight); }},
      {"linear_relu", 3, 4, [&](const Tensor& x) { return linear_relu(x, square_weight, bias); }},
  };
  for (const Case& c : cases) {
    Tensor x(filled(c.rows, c.cols, -2.0f), true);
    const auto loss = [&] { return sum(c.op(x) * weights); };
    loss().backward();
    const Matrix once = x.grad();
    ASSERT_EQ(once.rows(), c.rows) << c.name;
    loss().backward();
    EXPECT_EQ(x.grad(), (2.0f * once).eval()) << c.name;
    x.reset_grad();
    (loss() + loss() * 0.5f).backward();
    EXPECT_EQ(x.grad(), (once + 0.5f * once).eval()) << c.name;
  }
}

TEST(Tensor, IntermediateGradsAreFreedAfterBackward) {
  Tensor x(filled(2, 2, 0.5f), true);
  Tensor h = tanh(x);
  Tensor loss = sum(h);
  loss.backward();
  EXPECT_EQ(h.grad().size(), 0);
  EXPECT_FALSE(h.requires_grad());
  EXPECT_EQ(x.grad().rows(), 2);
}

TEST(Tensor, BackwardNeedsScalarThatRequiresGrad) {
  Tensor x(filled(2, 2, 0.5f), true);
  EXPECT_THROW(tanh(x).backward(), std::invalid_argument);
  EXPECT_THROW(sum(Tensor(filled(2, 2, 0.5f))).backward(), std::invalid_argument);
}

TEST(NoGrad, RecordsNothingAndRestoresTheMode) {
  Tensor w(filled(2, 2, 1.0f), true);
  EXPECT_TRUE(grad_mode_enabled());
  Tensor y;
  {
    NoGradGuard outer;
    {
      NoGradGuard inner;
      EXPECT_FALSE(grad_mode_enabled());
    }
    EXPECT_FALSE(grad_mode_enabled());
    y = sum(relu(matmul(w, w)) * 2.0f);
  }
  EXPECT_TRUE(grad_mode_enabled());
  EXPECT_FALSE(y.requires_grad());
  EXPECT_TRUE(y.impl()->inputs.empty());
  EXPECT_FALSE(static_cast<bool>(y.impl()->backward));
  EXPECT_THROW(y.backward(), std::invalid_argument);
  EXPECT_EQ(w.grad().size(), 0);
  // Values are the same as with the graph recorded.
  EXPECT_FLOAT_EQ(y.item(), sum(relu(matmul(w, w)) * 2.0f).item());
}

}  // namespace
}  // namespace sdnav::core
