// The two helpers every op uses: make_result (record a node, or not under NoGradGuard / when no
// input needs a gradient) and accumulate_grad, the one place a gradient reaches an input.
// Included by op implementations only; users include core/ops.h.
#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <utility>

#include "core/no_grad.h"
#include "core/tensor.h"

namespace sdnav::core::detail {

// True when an op on these inputs must record a node.
inline bool needs_graph(std::span<const Tensor* const> inputs) {
  if (!grad_mode_enabled()) return false;
  for (const Tensor* t : inputs)
    if (t->requires_grad()) return true;
  return false;
}

// Wraps a computed value as the op's output. `backward` runs only if the graph is recorded; it
// finds the op's inputs in self.inputs, in the order given here (any number: concat's parts, a
// linear layer's two or three operands).
inline Tensor make_result(Matrix value, std::span<const Tensor* const> inputs, BackwardFn backward) {
  auto impl = std::make_shared<TensorImpl>();
  impl->value = std::move(value);
  if (needs_graph(inputs)) {
    impl->requires_grad = true;
    impl->inputs.reserve(inputs.size());
    for (const Tensor* t : inputs) impl->inputs.push_back(t->impl());
    impl->backward = std::move(backward);
  }
  return Tensor::from_impl(std::move(impl));
}
inline Tensor make_result(Matrix value, std::initializer_list<const Tensor*> inputs, BackwardFn backward) {
  return make_result(std::move(value), std::span<const Tensor* const>(inputs.begin(), inputs.size()), std::move(backward));
}

// Every backward closure hands each input its contribution, in the input's shape, to this function
// (Flashlight's addGrad): grad = contribution on the first visit (no zero fill, no extra pass),
// grad += contribution after. `contribution` may be any Eigen expression, products included
// (evaluated straight into the grad, without aliasing).
template <class Expr>
void accumulate_grad(TensorImpl& t, const Expr& contribution) {
  if (t.grad.size() == 0)
    t.grad.noalias() = contribution;
  else
    t.grad.noalias() += contribution;
}

// "op: shapes 3x4 and 5x6 ..." messages for std::invalid_argument.
inline std::string shapes_message(const std::string& op, const Tensor& a, const Tensor& b, const std::string& rule) {
  return op + ": " + rule + ", got " + a.shape_string() + " and " + b.shape_string();
}

}  // namespace sdnav::core::detail
