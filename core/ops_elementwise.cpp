// Elementwise ops: each is one scalar functor from core/elementwise.h.
#include <stdexcept>
#include <string>

#include "core/elementwise.h"
#include "core/ops.h"

namespace sdnav::core {

Tensor operator+(const Tensor& a, const Tensor& b) { return binary_op(a, b, fn::Add{}, "add"); }
Tensor operator-(const Tensor& a, const Tensor& b) { return binary_op(a, b, fn::Subtract{}, "sub"); }
Tensor operator*(const Tensor& a, const Tensor& b) { return binary_op(a, b, fn::Multiply{}, "mul"); }
Tensor operator/(const Tensor& a, const Tensor& b) { return binary_op(a, b, fn::Divide{}, "div"); }
Tensor minimum(const Tensor& a, const Tensor& b) { return binary_op(a, b, fn::Minimum{}, "minimum"); }
Tensor maximum(const Tensor& a, const Tensor& b) { return binary_op(a, b, fn::Maximum{}, "maximum"); }

Tensor operator-(const Tensor& x) { return unary_op(x, fn::Negate{}); }
Tensor operator+(const Tensor& x, float c) { return unary_op(x, fn::AddScalar{c}); }
Tensor operator+(float c, const Tensor& x) { return unary_op(x, fn::AddScalar{c}); }
Tensor operator-(const Tensor& x, float c) { return unary_op(x, fn::AddScalar{-c}); }
Tensor operator-(float c, const Tensor& x) { return unary_op(x, fn::ScalarMinus{c}); }
Tensor operator*(const Tensor& x, float c) { return unary_op(x, fn::MulScalar{c}); }
Tensor operator*(float c, const Tensor& x) { return unary_op(x, fn::MulScalar{c}); }
Tensor operator/(const Tensor& x, float c) { return unary_op(x, fn::DivScalar{c}); }

Tensor relu(const Tensor& x) { return unary_op(x, fn::Relu{}); }
Tensor tanh(const Tensor& x) { return unary_op(x, fn::Tanh{}); }
Tensor sigmoid(const Tensor& x) { return unary_op(x, fn::Sigmoid{}); }
Tensor exp(const Tensor& x) { return unary_op(x, fn::Exp{}); }
Tensor log(const Tensor& x) { return unary_op(x, fn::Log{}); }
Tensor rsqrt(const Tensor& x) { return unary_op(x, fn::Rsqrt{}); }
Tensor square(const Tensor& x) { return unary_op(x, fn::Square{}); }
Tensor abs(const Tensor& x) { return unary_op(x, fn::Abs{}); }

Tensor clamp(const Tensor& x, float lo, float hi) {
  if (!(lo <= hi))
    throw std::invalid_argument("clamp: needs lo <= hi, got lo " + std::to_string(lo) + " and hi " +
                                std::to_string(hi));
  return unary_op(x, fn::Clamp{lo, hi});
}

}  // namespace sdnav::core
