// Shape errors throw std::invalid_argument naming the op and both shapes; never undefined behaviour.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/loss.h"
#include "core/ops.h"

namespace sdnav::core {
namespace {

void expect_shape_error(const std::function<void()>& call, const std::string& op, const std::string& first,
                        const std::string& second) {
  try {
    call();
    FAIL() << op << " accepted mismatched shapes";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(op), std::string::npos) << message;
    EXPECT_NE(message.find(first), std::string::npos) << message;
    EXPECT_NE(message.find(second), std::string::npos) << message;
  }
}

TEST(ShapeErrors, NameTheOpAndBothShapes) {
  Tensor a(Matrix::Ones(2, 3)), b(Matrix::Ones(4, 5)), c(Matrix::Ones(2, 5));
  expect_shape_error([&] { matmul(a, b); }, "matmul", "2x3", "4x5");
  expect_shape_error([&] { linear(a, b, Tensor()); }, "linear", "2x3", "4x5");
  expect_shape_error([&] { linear(a, Tensor(Matrix::Ones(4, 3)), Tensor(Matrix::Ones(1, 3))); }, "linear", "4x3",
                     "1x3");
  expect_shape_error([&] { linear_relu(a, b, Tensor()); }, "linear_relu", "2x3", "4x5");
  expect_shape_error([&] { a + b; }, "add", "2x3", "4x5");
  expect_shape_error([&] { a - c; }, "sub", "2x3", "2x5");
  expect_shape_error([&] { a * c; }, "mul", "2x3", "2x5");
  expect_shape_error([&] { a / b; }, "div", "2x3", "4x5");
  expect_shape_error([&] { minimum(a, b); }, "minimum", "2x3", "4x5");
  expect_shape_error([&] { maximum(a, b); }, "maximum", "2x3", "4x5");
  expect_shape_error([&] { concat({a, b}); }, "concat", "2x3", "4x5");
  expect_shape_error([&] { mse_loss(a, c); }, "mse_loss", "2x3", "2x5");
  expect_shape_error([&] { smooth_l1_loss(Tensor(Matrix::Ones(3, 1)), Tensor(Matrix::Ones(1, 3))); },
                     "smooth_l1_loss", "3x1", "1x3");
}

TEST(ShapeErrors, RangesAndArguments) {
  Tensor a(Matrix::Ones(2, 3));
  expect_shape_error([&] { slice_cols(a, 2, 4); }, "slice_cols", "[2, 4)", "2x3");
  EXPECT_THROW(slice_cols(a, 2, 1), std::invalid_argument);
  EXPECT_THROW(sum(a, 2), std::invalid_argument);
  EXPECT_THROW(mean(a, -1), std::invalid_argument);
  EXPECT_THROW(clamp(a, 1.0f, 0.0f), std::invalid_argument);
  EXPECT_THROW(concat({}), std::invalid_argument);
  EXPECT_THROW(smooth_l1_loss(a, a, -1.0f), std::invalid_argument);
}

}  // namespace
}  // namespace sdnav::core
