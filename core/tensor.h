// Tensor: a shared handle to a row-major float matrix (rows = batch), its gradient and, when the
// value was computed by a recorded op, the grad node (inputs + backward closure).
// Copies of a Tensor share everything, like torch::Tensor. Ops live in core/ops.h.
#pragma once

#include "core/eigen.h"
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sdnav::core {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Index = Eigen::Index;

namespace detail {

struct TensorImpl;

// A backward closure reads the output's grad (self.grad) and adds its contribution to the grads of
// self.inputs. It receives the output node rather than capturing it, so no node owns itself.
using BackwardFn = std::function<void(TensorImpl& self)>;

struct TensorImpl {
  Matrix value;
  Matrix grad;   // 0 x 0 until the first accumulation
  Matrix saved;  // an intermediate an op keeps for its backward (fused pre-activation), else empty
  bool requires_grad = false;
  std::vector<std::shared_ptr<TensorImpl>> inputs;  // empty for leaves and freed graphs
  BackwardFn backward;                              // empty for leaves and freed graphs
  uint64_t visit_mark = 0;                          // topological sort bookkeeping

  bool is_leaf() const { return !backward; }
};

}  // namespace detail

class Tensor {
 public:
  Tensor() = default;  // undefined: defined() is false
  explicit Tensor(Matrix value, bool requires_grad = false);

  const Matrix& value() const;
  Matrix& mutable_value();  // in-place edits are not recorded (parameter updates, data loading)
  const Matrix& grad() const;  // 0 x 0 if no gradient has reached this tensor yet
  Matrix& mutable_grad();      // allocates zeros of value's shape on first use

  bool requires_grad() const;
  bool defined() const { return impl_ != nullptr; }
  bool is_leaf() const;
  Index rows() const;
  Index cols() const;
  std::string shape_string() const;  // "128x19"
  float item() const;                // 1x1 only, else throws std::invalid_argument

  // Reverse-mode sweep from this 1x1 tensor: seeds d(self)/d(self) = 1, orders the graph once
  // (depth-first topological sort), runs each node's closure in reverse order, accumulates (+=) into
  // leaf grads, then frees the graph and every non-leaf grad.
  void backward();

  // Leaves only (else std::logic_error): whether later ops record gradients flowing into this
  // tensor. Freezing a network's parameters while another loss backpropagates through it skips
  // the weight-gradient GEMMs whose results would be discarded anyway.
  void set_requires_grad(bool on);
  // A new leaf holding a copy of the value, outside any graph.
  Tensor detach() const;
  // Drops this handle's grad (leaf or not); the next accumulation starts from zero again.
  void reset_grad();

  // Engine internals (the ops_*.cpp files, optimisers): the shared node.
  const std::shared_ptr<detail::TensorImpl>& impl() const { return impl_; }
  static Tensor from_impl(std::shared_ptr<detail::TensorImpl> impl);

 private:
  detail::TensorImpl& checked() const;
  std::shared_ptr<detail::TensorImpl> impl_;
};

}  // namespace sdnav::core
