// matmul and linear (optionally fused with its activation). The GEMMs are written so that Eigen
// evaluates them straight into the destination (noalias), transposes as views, never as copies.
// Each forward calls prepare_runtime() first (core/runtime.h: pinned GEMM blocking).
#include <stdexcept>

#include "core/elementwise.h"
#include "core/runtime.h"
#include "core/ops.h"

namespace sdnav::core {

using detail::TensorImpl;

Tensor matmul(const Tensor& a, const Tensor& b) {
  if (a.cols() != b.rows())
    throw std::invalid_argument(detail::shapes_message("matmul", a, b, "needs a.cols == b.rows"));
  prepare_runtime();
  Matrix out(a.rows(), b.cols());
  out.noalias() = a.value() * b.value();
  return detail::make_result(std::move(out), {&a, &b}, [](TensorImpl& self) {
    TensorImpl& ta = *self.inputs[0];
    TensorImpl& tb = *self.inputs[1];
    if (ta.requires_grad) detail::accumulate_grad(ta, self.grad * tb.value.transpose());
    if (tb.requires_grad) detail::accumulate_grad(tb, ta.value.transpose() * self.grad);
  });
}

namespace {

void check_linear_shapes(const char* op, const Tensor& x, const Tensor& weight, const Tensor& bias) {
  if (x.cols() != weight.cols())
    throw std::invalid_argument(detail::shapes_message(op, x, weight, "needs x.cols == weight.cols (weight is out x in)"));
  if (bias.defined() && (bias.rows() != 1 || bias.cols() != weight.rows()))
    throw std::invalid_argument(detail::shapes_message(op, weight, bias, "needs bias 1 x weight.rows"));
}

// The backward of y = x W^T + b given dL/dy (dL/d(pre-activation) when fused).
void linear_backward(const Matrix& grad_out, TensorImpl& x, TensorImpl& weight, TensorImpl* bias) {
  if (x.requires_grad) detail::accumulate_grad(x, grad_out * weight.value);
  if (weight.requires_grad) detail::accumulate_grad(weight, grad_out.transpose() * x.value);
  if (bias && bias->requires_grad) detail::accumulate_grad(*bias, grad_out.colwise().sum());
}

// y = f(x W^T + b). The node keeps the pre-activation (TensorImpl::saved) so that f' comes from the
// same Jet-evaluated functor as the unfused op; backward turns the output grad into the
// pre-activation grad in place (the output grad is not needed afterwards).
template <class F>
Tensor linear_activation(const char* op, const Tensor& x, const Tensor& weight, const Tensor& bias, F f) {
  check_linear_shapes(op, x, weight, bias);
  prepare_runtime();
  Matrix pre(x.rows(), weight.rows());
  pre.noalias() = x.value() * weight.value().transpose();
  if (bias.defined()) pre.rowwise() += bias.value().row(0);
  const bool has_bias = bias.defined();
  const bool record = has_bias ? detail::needs_graph({&x, &weight, &bias}) : detail::needs_graph({&x, &weight});
  if (!record) {  // no backward: activate in place, keep nothing
    for (Index i = 0; i < pre.size(); ++i) pre.data()[i] = f(pre.data()[i]);
    return Tensor(std::move(pre));
  }
  Matrix out(pre.rows(), pre.cols());
  for (Index i = 0; i < pre.size(); ++i) out.data()[i] = f(pre.data()[i]);
  Tensor result = has_bias ? detail::make_result(std::move(out), {&x, &weight, &bias}, nullptr)
                           : detail::make_result(std::move(out), {&x, &weight}, nullptr);
  const auto& impl = result.impl();
  impl->saved = std::move(pre);
  impl->backward = [f](TensorImpl& self) {
    using Jet = ceres::Jet<float, 1>;
    float* g = self.grad.data();
    const float* p = self.saved.data();
    for (Index i = 0; i < self.grad.size(); ++i) g[i] *= f(Jet(p[i], 0)).v[0];
    linear_backward(self.grad, *self.inputs[0], *self.inputs[1],
                    self.inputs.size() > 2 ? self.inputs[2].get() : nullptr);
  };
  return result;
}

}  // namespace

Tensor linear(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  check_linear_shapes("linear", x, weight, bias);
  prepare_runtime();
  Matrix out(x.rows(), weight.rows());
  out.noalias() = x.value() * weight.value().transpose();
  if (bias.defined()) out.rowwise() += bias.value().row(0);
  auto backward = [](TensorImpl& self) {
    linear_backward(self.grad, *self.inputs[0], *self.inputs[1],
                    self.inputs.size() > 2 ? self.inputs[2].get() : nullptr);
  };
  if (bias.defined()) return detail::make_result(std::move(out), {&x, &weight, &bias}, backward);
  return detail::make_result(std::move(out), {&x, &weight}, backward);
}

Tensor linear_relu(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  return linear_activation("linear_relu", x, weight, bias, fn::Relu{});
}

Tensor linear_tanh(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  return linear_activation("linear_tanh", x, weight, bias, fn::Tanh{});
}

}  // namespace sdnav::core
