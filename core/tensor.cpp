#include "core/tensor.h"

#include <atomic>
#include <stdexcept>
#include <utility>

#include "core/autograd.h"

namespace sdnav::core {

using detail::TensorImpl;

Tensor::Tensor(Matrix value, bool requires_grad) : impl_(std::make_shared<TensorImpl>()) {
  impl_->value = std::move(value);
  impl_->requires_grad = requires_grad;
}

Tensor Tensor::from_impl(std::shared_ptr<TensorImpl> impl) {
  Tensor t;
  t.impl_ = std::move(impl);
  return t;
}

TensorImpl& Tensor::checked() const {
  if (!impl_) throw std::logic_error("Tensor: use of an undefined tensor (default-constructed)");
  return *impl_;
}

const Matrix& Tensor::value() const { return checked().value; }
Matrix& Tensor::mutable_value() { return checked().value; }
const Matrix& Tensor::grad() const { return checked().grad; }

Matrix& Tensor::mutable_grad() {
  TensorImpl& t = checked();
  if (t.grad.size() == 0 && t.value.size() != 0) t.grad.setZero(t.value.rows(), t.value.cols());
  return t.grad;
}

bool Tensor::requires_grad() const { return impl_ && impl_->requires_grad; }
bool Tensor::is_leaf() const { return checked().is_leaf(); }
Index Tensor::rows() const { return checked().value.rows(); }
Index Tensor::cols() const { return checked().value.cols(); }

std::string Tensor::shape_string() const {
  if (!impl_) return "undefined";
  return std::to_string(rows()) + "x" + std::to_string(cols());
}

float Tensor::item() const {
  const TensorImpl& t = checked();
  if (t.value.rows() != 1 || t.value.cols() != 1)
    throw std::invalid_argument("Tensor::item: needs a 1x1 tensor, got " + shape_string());
  return t.value(0, 0);
}

void Tensor::set_requires_grad(bool on) {
  TensorImpl& t = checked();
  if (!t.is_leaf()) throw std::logic_error("Tensor::set_requires_grad: only leaves can change it, this tensor is an op's output");
  t.requires_grad = on;
}

Tensor Tensor::detach() const { return Tensor(checked().value, false); }

void Tensor::reset_grad() { checked().grad.resize(0, 0); }

namespace {

// Each sweep gets a fresh mark, so nodes need no clearing between sweeps.
std::atomic<uint64_t> next_visit_mark{1};

// Post-order depth-first walk over recorded nodes: every node appears after all of its inputs.
std::vector<TensorImpl*> topological_order(TensorImpl* root) {
  const uint64_t mark = next_visit_mark.fetch_add(1);
  std::vector<TensorImpl*> order;
  std::vector<std::pair<TensorImpl*, size_t>> stack;  // node, index of the next input to visit
  root->visit_mark = mark;
  stack.emplace_back(root, 0);
  while (!stack.empty()) {
    auto& [node, next_input] = stack.back();
    if (next_input < node->inputs.size()) {
      TensorImpl* input = node->inputs[next_input++].get();
      if (input->visit_mark != mark && input->requires_grad && !input->is_leaf()) {
        input->visit_mark = mark;
        stack.emplace_back(input, 0);
      }
    } else {
      order.push_back(node);
      stack.pop_back();
    }
  }
  return order;
}

}  // namespace

void Tensor::backward() {
  TensorImpl& root = checked();
  if (root.value.rows() != 1 || root.value.cols() != 1)
    throw std::invalid_argument("Tensor::backward: needs a 1x1 (scalar) tensor, got " + shape_string());
  if (!root.requires_grad)
    throw std::invalid_argument("Tensor::backward: the tensor does not require grad (no graph recorded, or already freed by an earlier backward)");
  if (root.is_leaf()) {
    detail::accumulate_grad(root, Matrix::Ones(1, 1));
    return;
  }
  std::vector<TensorImpl*> order = topological_order(&root);
  root.grad.setOnes(1, 1);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    TensorImpl* node = *it;
    if (node->grad.size() != 0) node->backward(*node);
  }
  // Free the graph: closures, edges and intermediate grads. Inputs are released after the walk so
  // no node is destroyed while it is still listed in `order`.
  std::vector<std::shared_ptr<TensorImpl>> released;
  for (TensorImpl* node : order) {
    node->backward = nullptr;
    node->grad.resize(0, 0);
    node->saved.resize(0, 0);
    node->requires_grad = false;  // its value is now a constant: a second backward() throws
    for (auto& input : node->inputs) released.push_back(std::move(input));
    node->inputs.clear();
  }
}

}  // namespace sdnav::core
