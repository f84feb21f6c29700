// matmul and linear (optionally fused with its activation). The GEMMs are written so that Eigen
// evaluates them straight into the destination (noalias), transposes as views, never as copies.
// Each forward calls prepare_runtime() first (core/runtime.h: pinned GEMM blocking).
#include <span>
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

// The operands of a linear layer as an op records them: x, weight and, when there is one, bias.
struct LinearOperands {
  const Tensor* all[3];
  std::span<const Tensor* const> inputs;
  LinearOperands(const Tensor& x, const Tensor& weight, const Tensor& bias)
      : all{&x, &weight, &bias}, inputs(all, bias.defined() ? 3 : 2) {}
};

void backward_through_linear(TensorImpl& self) {
  linear_backward(self.grad, *self.inputs[0], *self.inputs[1], self.inputs.size() > 2 ? self.inputs[2].get() : nullptr);
}

// x W^T + b.
Matrix linear_value(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  Matrix out(x.rows(), weight.rows());
  out.noalias() = x.value() * weight.value().transpose();
  if (bias.defined()) out.rowwise() += bias.value().row(0);
  return out;
}

// y = f(x W^T + b). The node keeps the pre-activation (TensorImpl::saved) so that f' comes from the
// same Jet-evaluated functor as the unfused op; backward turns the output grad into the
// pre-activation grad in place (the output grad is not needed afterwards).
template <class F>
Tensor linear_activation(const char* op, const Tensor& x, const Tensor& weight, const Tensor& bias, F f) {
  check_linear_shapes(op, x, weight, bias);
  prepare_runtime();
  Matrix pre = linear_value(x, weight, bias);
  const LinearOperands operands(x, weight, bias);
  if (!detail::needs_graph(operands.inputs)) {  // no backward: activate in place, keep nothing
    for (Index i = 0; i < pre.size(); ++i) pre.data()[i] = f(pre.data()[i]);
    return Tensor(std::move(pre));
  }
  Matrix out(pre.rows(), pre.cols());
  for (Index i = 0; i < pre.size(); ++i) out.data()[i] = f(pre.data()[i]);
  Tensor result = detail::make_result(std::move(out), operands.inputs, [f](TensorImpl& self) {
    using Jet = ceres::Jet<float, 1>;
    float* g = self.grad.data();
    const float* p = self.saved.data();
    for (Index i = 0; i < self.grad.size(); ++i) g[i] *= f(Jet(p[i], 0)).v[0];
    backward_through_linear(self);
  });
  result.impl()->saved = std::move(pre);
  return result;
}

}  // namespace

Tensor linear(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  check_linear_shapes("linear", x, weight, bias);
  prepare_runtime();
  return detail::make_result(linear_value(x, weight, bias), LinearOperands(x, weight, bias).inputs, backward_through_linear);
}

Tensor linear_relu(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  return linear_activation("linear_relu", x, weight, bias, fn::Relu{});
}

Tensor linear_tanh(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  return linear_activation("linear_tanh", x, weight, bias, fn::Tanh{});
}

}  // namespace sdnav::core
