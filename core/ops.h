// The differentiable ops. Each is one free function: compute the value, record a node whose closure
// knows the op's backward. Shape errors throw std::invalid_argument naming the op and both shapes.
//
// Broadcasting of binary elementwise ops: the shapes match, or one side is a 1 x n row, an m x 1
// column or 1 x 1 (either operand); the broadcast side's gradient is summed over the repeats.
#pragma once

#include <vector>

#include "core/tensor.h"

namespace sdnav::core {

// Matrix algebra (core/ops_linear_algebra.cpp).
Tensor matmul(const Tensor& a, const Tensor& b);  // (m x k)(k x n)
// x (batch x in) * weight^T (weight: out x in) + bias (1 x out; may be undefined for no bias).
Tensor linear(const Tensor& x, const Tensor& weight, const Tensor& bias);
// Fused linear + activation: one node, one pass over the output, the same numbers as
// relu(linear(...)) / tanh(linear(...)).
Tensor linear_relu(const Tensor& x, const Tensor& weight, const Tensor& bias);
Tensor linear_tanh(const Tensor& x, const Tensor& weight, const Tensor& bias);

// Elementwise arithmetic (core/ops_elementwise.cpp).
Tensor operator+(const Tensor& a, const Tensor& b);
Tensor operator-(const Tensor& a, const Tensor& b);
Tensor operator*(const Tensor& a, const Tensor& b);
Tensor operator/(const Tensor& a, const Tensor& b);
Tensor operator-(const Tensor& x);
Tensor operator+(const Tensor& x, float c);
Tensor operator+(float c, const Tensor& x);
Tensor operator-(const Tensor& x, float c);
Tensor operator-(float c, const Tensor& x);
Tensor operator*(const Tensor& x, float c);
Tensor operator*(float c, const Tensor& x);
Tensor operator/(const Tensor& x, float c);
Tensor minimum(const Tensor& a, const Tensor& b);  // elementwise, broadcasting; ties split the grad
Tensor maximum(const Tensor& a, const Tensor& b);

// Elementwise functions (core/ops_elementwise.cpp); derivatives from ceres::Jet.
Tensor relu(const Tensor& x);
Tensor tanh(const Tensor& x);
Tensor sigmoid(const Tensor& x);
Tensor exp(const Tensor& x);
Tensor log(const Tensor& x);
Tensor rsqrt(const Tensor& x);  // 1 / sqrt(x)
Tensor square(const Tensor& x);
Tensor abs(const Tensor& x);
Tensor clamp(const Tensor& x, float lo, float hi);  // throws if lo > hi

// Shape ops and reductions (core/ops_shape.cpp).
Tensor concat(const std::vector<Tensor>& parts);            // along columns; equal row counts
Tensor slice_cols(const Tensor& x, Index begin, Index end);  // columns [begin, end)
Tensor sum(const Tensor& x);                                 // -> 1 x 1
Tensor mean(const Tensor& x);                                // -> 1 x 1
Tensor sum(const Tensor& x, int axis);   // axis 0 -> 1 x cols, axis 1 -> rows x 1
Tensor mean(const Tensor& x, int axis);

}  // namespace sdnav::core
