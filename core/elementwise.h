// Elementwise ops from one scalar function each.
//
// A functor is `template <class T> T operator()(const T& x) const` (or (x, y) for binary ops).
// The forward pass evaluates it on float; the backward pass evaluates it on ceres::Jet to read off
// the derivative (Jet<float, 1> for unary, Jet<float, 2> for binary: one infinitesimal per input).
// Adding an activation therefore means writing one functor and one line calling unary_op.
// Branches must be written as comparisons (Jets compare by value), which also fixes the
// derivative at kinks the way PyTorch does (relu'(0) = 0, abs'(0) = 0, clamp' = 1 on [lo, hi]).
#pragma once

#include "core/eigen.h"  // before ceres/jet.h, which includes Eigen too (core/eigen.h says why)

#include <ceres/jet.h>

#include <cmath>
#include <stdexcept>

#include "core/autograd.h"

namespace sdnav::core {

namespace fn {

struct Relu {
  template <class T> T operator()(const T& x) const { return x > T(0) ? x : T(0); }
};
struct Tanh {
  template <class T> T operator()(const T& x) const { using std::tanh; return tanh(x); }
};
struct Sigmoid {  // two branches so that exp never overflows (and the Jet never sees inf / inf)
  template <class T> T operator()(const T& x) const {
    using std::exp;
    if (x >= T(0)) return T(1) / (T(1) + exp(-x));
    const T e = exp(x);
    return e / (T(1) + e);
  }
};
struct Exp {
  template <class T> T operator()(const T& x) const { using std::exp; return exp(x); }
};
struct Log {
  template <class T> T operator()(const T& x) const { using std::log; return log(x); }
};
struct Rsqrt {  // 1 / sqrt(x): LayerNorm's inverse standard deviation
  template <class T> T operator()(const T& x) const { using std::sqrt; return T(1) / sqrt(x); }
};
struct Square {
  template <class T> T operator()(const T& x) const { return x * x; }
};
struct Abs {  // written out: ceres' abs has derivative copysign(1, x), i.e. +1 at 0; torch has 0
  template <class T> T operator()(const T& x) const { return x > T(0) ? x : (x < T(0) ? -x : x * T(0)); }
};
struct Negate {
  template <class T> T operator()(const T& x) const { return -x; }
};
struct Clamp {
  float lo, hi;
  template <class T> T operator()(const T& x) const { return x < T(lo) ? T(lo) : (x > T(hi) ? T(hi) : x); }
};
struct AddScalar {
  float c;
  template <class T> T operator()(const T& x) const { return x + T(c); }
};
struct MulScalar {
  float c;
  template <class T> T operator()(const T& x) const { return x * T(c); }
};
struct DivScalar {
  float c;
  template <class T> T operator()(const T& x) const { return x / T(c); }
};
struct ScalarMinus {  // c - x
  float c;
  template <class T> T operator()(const T& x) const { return T(c) - x; }
};
// PyTorch's smooth_l1 on a difference d: 0.5 d^2 / beta if |d| < beta, else |d| - 0.5 beta.
struct SmoothL1 {
  float beta;
  template <class T> T operator()(const T& d) const {
    const T magnitude = Abs{}(d);
    if (beta > 0.0f && magnitude < T(beta)) return T(0.5f) * d * d / T(beta);
    return magnitude - T(0.5f * beta);
  }
};

struct Add {
  template <class T> T operator()(const T& x, const T& y) const { return x + y; }
};
struct Subtract {
  template <class T> T operator()(const T& x, const T& y) const { return x - y; }
};
struct Multiply {
  template <class T> T operator()(const T& x, const T& y) const { return x * y; }
};
struct Divide {
  template <class T> T operator()(const T& x, const T& y) const { return x / y; }
};
// Ties split the gradient in halves, as torch.minimum / torch.maximum do.
struct Minimum {
  template <class T> T operator()(const T& x, const T& y) const {
    return x < y ? x : (y < x ? y : (x + y) * T(0.5f));
  }
};
struct Maximum {
  template <class T> T operator()(const T& x, const T& y) const {
    return x > y ? x : (y > x ? y : (x + y) * T(0.5f));
  }
};

}  // namespace fn

// y = f(x) elementwise; dy/dx from f on Jet<float, 1>.
template <class F>
Tensor unary_op(const Tensor& x, F f) {
  const Matrix& in = x.value();
  Matrix out(in.rows(), in.cols());
  const float* src = in.data();
  float* dst = out.data();
  for (Index i = 0; i < in.size(); ++i) dst[i] = f(src[i]);
  return detail::make_result(std::move(out), {&x}, [f](detail::TensorImpl& self) {
    detail::TensorImpl& input = *self.inputs[0];
    const auto chain_rule = [f](float grad, float value) {
      return grad * f(ceres::Jet<float, 1>(value, 0)).v[0];
    };
    detail::accumulate_grad(input, self.grad.binaryExpr(input.value, chain_rule));
  });
}

namespace detail {

// How a (rows x cols) operand is read at output element (i, j) under broadcasting: a dimension of
// size 1 has stride 0. Row-major data, so element (i, j) is data[i * row_stride + j * col_stride].
struct BroadcastView {
  Index row_stride, col_stride;
  explicit BroadcastView(const Matrix& m)
      : row_stride(m.rows() == 1 ? 0 : m.cols()), col_stride(m.cols() == 1 ? 0 : 1) {}
  Index at(Index i, Index j) const { return i * row_stride + j * col_stride; }
};

// Output size of one dimension: equal sizes, or 1 against anything. -1 if incompatible.
inline Index broadcast_dim(Index a, Index b) {
  if (a == b) return a;
  if (a == 1) return b;
  if (b == 1) return a;
  return -1;
}

// A zero matrix of t's shape where the contributions to t add up (no storage when t needs none).
inline Matrix zero_contribution(const TensorImpl& t) {
  return t.requires_grad ? Matrix::Zero(t.value.rows(), t.value.cols()) : Matrix();
}

}  // namespace detail

// z = f(x, y) elementwise with broadcasting (same shape, or either side 1 x n, m x 1 or 1 x 1);
// the broadcast operand's grad is the sum over the repeated dimension.
template <class F>
Tensor binary_op(const Tensor& x, const Tensor& y, F f, const char* name) {
  const Matrix& a = x.value();
  const Matrix& b = y.value();
  const Index rows = detail::broadcast_dim(a.rows(), b.rows());
  const Index cols = detail::broadcast_dim(a.cols(), b.cols());
  if (rows < 0 || cols < 0)
    throw std::invalid_argument(detail::shapes_message(
        name, x, y, "shapes must match or broadcast (1 x n row, m x 1 column or 1 x 1)"));
  Matrix out(rows, cols);
  const detail::BroadcastView read_a(a), read_b(b);
  for (Index i = 0; i < rows; ++i)
    for (Index j = 0; j < cols; ++j) out(i, j) = f(a.data()[read_a.at(i, j)], b.data()[read_b.at(i, j)]);
  return detail::make_result(std::move(out), {&x, &y}, [f](detail::TensorImpl& self) {
    using Jet = ceres::Jet<float, 2>;
    detail::TensorImpl& ta = *self.inputs[0];
    detail::TensorImpl& tb = *self.inputs[1];
    const detail::BroadcastView va(ta.value), vb(tb.value);
    // Each input's contribution in its own shape: a broadcast input's element sums its repeats,
    // in row-major order of the output.
    Matrix ga = detail::zero_contribution(ta), gb = detail::zero_contribution(tb);
    for (Index i = 0; i < self.grad.rows(); ++i) {
      for (Index j = 0; j < self.grad.cols(); ++j) {
        const Index ia = va.at(i, j), ib = vb.at(i, j);
        const Jet d = f(Jet(ta.value.data()[ia], 0), Jet(tb.value.data()[ib], 1));
        const float g = self.grad(i, j);
        if (ta.requires_grad) ga.data()[ia] += g * d.v[0];
        if (tb.requires_grad) gb.data()[ib] += g * d.v[1];
      }
    }
    if (ta.requires_grad) detail::accumulate_grad(ta, ga);
    if (tb.requires_grad) detail::accumulate_grad(tb, gb);
  });
}

}  // namespace sdnav::core
