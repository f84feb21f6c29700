// Every op's backward against central differences (tests/core/gradcheck.h), broadcasting included.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "core/autograd.h"
#include "core/loss.h"
#include "core/ops.h"
#include "gradcheck.h"

namespace sdnav::core {
namespace {

using testing::expect_gradients_match;
using testing::random_matrix;
using Inputs = std::vector<Tensor>;

// Values away from the kinks of relu/abs/clamp/min/max so that central differences are valid.
Matrix away_from_zero(Index rows, Index cols, base::Rng& rng) {
  Matrix m = random_matrix(rows, cols, rng, 0.2, 1.0);
  for (Index i = 0; i < m.size(); i += 2) m.data()[i] = -m.data()[i];
  return m;
}

// y = 2x with a backward that forgets the factor 2: the checker must notice.
Tensor doubled_with_wrong_backward(const Tensor& x) {
  return detail::make_result(x.value() * 2.0f, {&x}, [](detail::TensorImpl& self) {
    detail::accumulate_grad(*self.inputs[0], self.grad);
  });
}

void check_wrong_backward() {
  base::Rng rng(0);
  expect_gradients_match([](const Inputs& in) { return doubled_with_wrong_backward(in[0]); },
                         {random_matrix(1, 1, rng)});  // one element: exactly one reported failure
}

TEST(GradCheck, CatchesAWrongBackward) { EXPECT_NONFATAL_FAILURE(check_wrong_backward(), "input 0"); }

TEST(OpGradients, Matmul) {
  base::Rng rng(1);
  expect_gradients_match([](const Inputs& in) { return matmul(in[0], in[1]); },
                         {random_matrix(3, 4, rng), random_matrix(4, 2, rng)});
}

TEST(OpGradients, LinearWithAndWithoutBias) {
  base::Rng rng(2);
  expect_gradients_match([](const Inputs& in) { return linear(in[0], in[1], in[2]); },
                         {random_matrix(5, 3, rng), random_matrix(4, 3, rng), random_matrix(1, 4, rng)});
  expect_gradients_match([](const Inputs& in) { return linear(in[0], in[1], Tensor()); },
                         {random_matrix(5, 3, rng), random_matrix(4, 3, rng)});
}

TEST(OpGradients, FusedLinearActivations) {
  base::Rng rng(3);
  // Pre-activations well away from relu's kink: a large bias shifted sign by column.
  Matrix bias(1, 4);
  bias << 2.0f, -2.0f, 1.5f, -1.5f;
  expect_gradients_match([](const Inputs& in) { return linear_relu(in[0], in[1], in[2]); },
                         {random_matrix(5, 3, rng, -0.3, 0.3), random_matrix(4, 3, rng, -0.3, 0.3), bias});
  expect_gradients_match([](const Inputs& in) { return linear_tanh(in[0], in[1], in[2]); },
                         {random_matrix(5, 3, rng), random_matrix(4, 3, rng), random_matrix(1, 4, rng)});
}

TEST(OpGradients, FusedLinearEqualsUnfused) {
  base::Rng rng(4);
  Tensor x(random_matrix(6, 3, rng)), w(random_matrix(5, 3, rng)), b(random_matrix(1, 5, rng));
  EXPECT_EQ(linear_relu(x, w, b).value(), relu(linear(x, w, b)).value());
  EXPECT_EQ(linear_tanh(x, w, b).value(), tanh(linear(x, w, b)).value());
}

struct BroadcastCase {
  Index a_rows, a_cols, b_rows, b_cols;
};

class BinaryBroadcast : public ::testing::TestWithParam<BroadcastCase> {};

TEST_P(BinaryBroadcast, ArithmeticAndMinMax) {
  const BroadcastCase c = GetParam();
  base::Rng rng(5);
  const Matrix a = away_from_zero(c.a_rows, c.a_cols, rng);
  Matrix b = away_from_zero(c.b_rows, c.b_cols, rng);
  b.array() += 0.05f;  // no ties between a and b for min/max
  expect_gradients_match([](const Inputs& in) { return in[0] + in[1]; }, {a, b});
  expect_gradients_match([](const Inputs& in) { return in[0] - in[1]; }, {a, b});
  expect_gradients_match([](const Inputs& in) { return in[0] * in[1]; }, {a, b});
  expect_gradients_match([](const Inputs& in) { return in[0] / in[1]; }, {a, b}, 1e-3, 5e-3);
  expect_gradients_match([](const Inputs& in) { return minimum(in[0], in[1]); }, {a, b}, 1e-3);
  expect_gradients_match([](const Inputs& in) { return maximum(in[0], in[1]); }, {a, b}, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Shapes, BinaryBroadcast,
                         ::testing::Values(BroadcastCase{3, 4, 3, 4},   // same shape
                                           BroadcastCase{3, 4, 1, 4},   // row
                                           BroadcastCase{3, 4, 3, 1},   // column
                                           BroadcastCase{3, 4, 1, 1},   // scalar
                                           BroadcastCase{1, 4, 3, 4},   // row on the left
                                           BroadcastCase{3, 1, 3, 4},   // column on the left
                                           BroadcastCase{1, 1, 3, 4})); // scalar on the left

TEST(OpGradients, BroadcastShapesAreThoseOfTorch) {
  Tensor a(Matrix::Ones(3, 4)), row(Matrix::Ones(1, 4)), col(Matrix::Ones(3, 1));
  EXPECT_EQ((a + row).rows(), 3);
  EXPECT_EQ((a * col).cols(), 4);
  EXPECT_EQ((row - col).rows(), 3);  // outer broadcast: 1x4 against 3x1
  EXPECT_EQ((row - col).cols(), 4);
}

TEST(OpGradients, ScalarOps) {
  base::Rng rng(6);
  const Matrix x = random_matrix(2, 3, rng);
  expect_gradients_match([](const Inputs& in) { return -in[0]; }, {x});
  expect_gradients_match([](const Inputs& in) { return in[0] + 1.5f; }, {x});
  expect_gradients_match([](const Inputs& in) { return 1.5f + in[0]; }, {x});
  expect_gradients_match([](const Inputs& in) { return in[0] - 2.0f; }, {x});
  expect_gradients_match([](const Inputs& in) { return 2.0f - in[0]; }, {x});
  expect_gradients_match([](const Inputs& in) { return in[0] * -3.0f; }, {x});
  expect_gradients_match([](const Inputs& in) { return 0.5f * in[0]; }, {x});
  expect_gradients_match([](const Inputs& in) { return in[0] / 4.0f; }, {x});
}

TEST(OpGradients, ScalarOpValues) {
  Tensor x(Matrix::Constant(1, 1, 3.0f));
  EXPECT_FLOAT_EQ((2.0f - x).item(), -1.0f);
  EXPECT_FLOAT_EQ((x - 2.0f).item(), 1.0f);
  EXPECT_FLOAT_EQ((x / 4.0f).item(), 0.75f);
  EXPECT_FLOAT_EQ((-x).item(), -3.0f);
}

TEST(OpGradients, Activations) {
  base::Rng rng(7);
  const Matrix x = away_from_zero(3, 4, rng);
  expect_gradients_match([](const Inputs& in) { return relu(in[0]); }, {x}, 1e-3);
  expect_gradients_match([](const Inputs& in) { return tanh(in[0]); }, {x});
  expect_gradients_match([](const Inputs& in) { return sigmoid(in[0]); }, {x});
  expect_gradients_match([](const Inputs& in) { return sigmoid(in[0] * 30.0f); }, {x}, 1e-4, 5e-3);
  expect_gradients_match([](const Inputs& in) { return exp(in[0]); }, {x});
  expect_gradients_match([](const Inputs& in) { return log(in[0]); }, {random_matrix(3, 4, rng, 0.5, 2.0)});
  expect_gradients_match([](const Inputs& in) { return square(in[0]); }, {x});
  expect_gradients_match([](const Inputs& in) { return abs(in[0]); }, {x}, 1e-3);
  expect_gradients_match([](const Inputs& in) { return clamp(in[0], -0.5f, 0.6f); }, {x}, 1e-3);
}

TEST(OpGradients, DerivativesAtKinksFollowTorch) {
  Matrix x(1, 5);
  x << -1.0f, 0.0f, 0.5f, 1.0f, 2.0f;
  auto grad_of = [&](auto op) {
    Tensor t(x, true);
    sum(op(t)).backward();
    return Matrix(t.grad());
  };
  Matrix relu_grad(1, 5), abs_grad(1, 5), clamp_grad(1, 5);
  relu_grad << 0, 0, 1, 1, 1;   // relu'(0) = 0
  abs_grad << -1, 0, 1, 1, 1;   // sign(0) = 0
  clamp_grad << 0, 1, 1, 1, 0;  // 1 on the closed interval [lo, hi]
  EXPECT_EQ(grad_of([](const Tensor& t) { return relu(t); }), relu_grad);
  EXPECT_EQ(grad_of([](const Tensor& t) { return abs(t); }), abs_grad);
  EXPECT_EQ(grad_of([](const Tensor& t) { return clamp(t, 0.0f, 1.0f); }), clamp_grad);
}

TEST(OpGradients, MinMaxTiesSplitTheGradient) {
  Tensor a(Matrix::Constant(1, 2, 1.0f), true), b(Matrix::Constant(1, 2, 1.0f), true);
  sum(minimum(a, b) + maximum(a, b)).backward();
  EXPECT_EQ(a.grad(), Matrix::Constant(1, 2, 1.0f));  // 0.5 from each op
  EXPECT_EQ(b.grad(), Matrix::Constant(1, 2, 1.0f));
}

TEST(OpGradients, ConcatAndSlice) {
  base::Rng rng(8);
  expect_gradients_match([](const Inputs& in) { return concat({in[0], in[1], in[2]}); },
                         {random_matrix(3, 2, rng), random_matrix(3, 1, rng), random_matrix(3, 4, rng)});
  expect_gradients_match([](const Inputs& in) { return slice_cols(in[0], 1, 4); }, {random_matrix(3, 5, rng)});
  expect_gradients_match([](const Inputs& in) { return concat({slice_cols(in[0], 3, 5), in[0]}); },
                         {random_matrix(2, 5, rng)});
}

TEST(OpGradients, Reductions) {
  base::Rng rng(9);
  const Matrix x = random_matrix(3, 4, rng);
  expect_gradients_match([](const Inputs& in) { return sum(in[0]); }, {x});
  expect_gradients_match([](const Inputs& in) { return mean(in[0]); }, {x});
  expect_gradients_match([](const Inputs& in) { return sum(in[0], 0); }, {x});
  expect_gradients_match([](const Inputs& in) { return sum(in[0], 1); }, {x});
  expect_gradients_match([](const Inputs& in) { return mean(in[0], 0); }, {x});
  expect_gradients_match([](const Inputs& in) { return mean(in[0], 1); }, {x});
  EXPECT_EQ(sum(Tensor(x), 0).cols(), 4);
  EXPECT_EQ(sum(Tensor(x), 1).rows(), 3);
  EXPECT_NEAR(mean(Tensor(x)).item(), x.mean(), 1e-6);
}

TEST(OpGradients, Losses) {
  base::Rng rng(10);
  const Matrix prediction = random_matrix(6, 1, rng, -3.0, 3.0);
  const Matrix target = random_matrix(6, 1, rng, -3.0, 3.0);
  expect_gradients_match([](const Inputs& in) { return mse_loss(in[0], in[1]); }, {prediction, target});
  expect_gradients_match([](const Inputs& in) { return smooth_l1_loss(in[0], in[1]); }, {prediction, target}, 1e-3);
  expect_gradients_match([](const Inputs& in) { return smooth_l1_loss(in[0], in[1], 0.5f); }, {prediction, target},
                         1e-3);
}

TEST(Losses, SmoothL1MatchesTorchDefinition) {
  Matrix p(1, 4), t(1, 4);
  p << 0.0f, 0.5f, 3.0f, -2.0f;
  t << 0.0f, 0.0f, 0.0f, 0.0f;
  // beta 1: 0, 0.5*0.25, 3-0.5, 2-0.5 -> mean
  EXPECT_FLOAT_EQ(smooth_l1_loss(Tensor(p), Tensor(t)).item(), (0.0f + 0.125f + 2.5f + 1.5f) / 4.0f);
  // beta 0 is L1
  EXPECT_FLOAT_EQ(smooth_l1_loss(Tensor(p), Tensor(t), 0.0f).item(), (0.0f + 0.5f + 3.0f + 2.0f) / 4.0f);
  EXPECT_FLOAT_EQ(mse_loss(Tensor(p), Tensor(t)).item(), (0.25f + 9.0f + 4.0f) / 4.0f);
}

}  // namespace
}  // namespace sdnav::core
