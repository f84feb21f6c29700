// Shape ops (concat, column slice) and reductions (sum, mean; all or along an axis).
#include <stdexcept>
#include <string>

#include "core/autograd.h"
#include "core/ops.h"

namespace sdnav::core {

using detail::TensorImpl;

Tensor concat(const std::vector<Tensor>& parts) {
  if (parts.empty()) throw std::invalid_argument("concat: needs at least one part, got none");
  const Index rows = parts.front().rows();
  Index cols = 0;
  for (const Tensor& p : parts) {
    if (p.rows() != rows)
      throw std::invalid_argument(detail::shapes_message("concat", parts.front(), p, "parts need equal row counts"));
    cols += p.cols();
  }
  Matrix out(rows, cols);
  Index offset = 0;
  for (const Tensor& p : parts) {
    out.middleCols(offset, p.cols()) = p.value();
    offset += p.cols();
  }
  std::vector<const Tensor*> inputs;
  for (const Tensor& p : parts) inputs.push_back(&p);
  return detail::make_result(std::move(out), inputs, [](TensorImpl& self) {
    Index at = 0;
    for (auto& input : self.inputs) {
      const Index width = input->value.cols();
      if (input->requires_grad) detail::accumulate_grad(*input, self.grad.middleCols(at, width));
      at += width;
    }
  });
}

Tensor slice_cols(const Tensor& x, Index begin, Index end) {
  if (begin < 0 || end > x.cols() || begin > end)
    throw std::invalid_argument("slice_cols: needs 0 <= begin <= end <= cols, got [" + std::to_string(begin) + ", " +
                                std::to_string(end) + ") of " + x.shape_string());
  Matrix out = x.value().middleCols(begin, end - begin);
  return detail::make_result(std::move(out), {&x}, [begin](TensorImpl& self) {
    TensorImpl& input = *self.inputs[0];
    Matrix contribution = Matrix::Zero(input.value.rows(), input.value.cols());
    contribution.middleCols(begin, self.grad.cols()) = self.grad;
    detail::accumulate_grad(input, contribution);
  });
}

namespace {

Tensor sum_all(const Tensor& x, float scale) {
  Matrix out(1, 1);
  out(0, 0) = x.value().sum() * scale;
  return detail::make_result(std::move(out), {&x}, [scale](TensorImpl& self) {
    TensorImpl& input = *self.inputs[0];
    detail::accumulate_grad(input, Matrix::Constant(input.value.rows(), input.value.cols(), self.grad(0, 0) * scale));
  });
}

Tensor sum_axis(const char* op, const Tensor& x, int axis, bool average) {
  if (axis != 0 && axis != 1)
    throw std::invalid_argument(std::string(op) + ": axis must be 0 (over rows) or 1 (over columns), got " +
                                std::to_string(axis));
  const Index n = axis == 0 ? x.rows() : x.cols();
  const float scale = average ? 1.0f / static_cast<float>(n) : 1.0f;
  Matrix out = axis == 0 ? Matrix(x.value().colwise().sum() * scale) : Matrix(x.value().rowwise().sum() * scale);
  return detail::make_result(std::move(out), {&x}, [axis, scale](TensorImpl& self) {
    TensorImpl& input = *self.inputs[0];
    if (axis == 0)
      detail::accumulate_grad(input, (self.grad.row(0) * scale).replicate(input.value.rows(), 1));
    else
      detail::accumulate_grad(input, (self.grad.col(0) * scale).replicate(1, input.value.cols()));
  });
}

}  // namespace

Tensor sum(const Tensor& x) { return sum_all(x, 1.0f); }

Tensor mean(const Tensor& x) {
  if (x.value().size() == 0) throw std::invalid_argument("mean: needs a non-empty tensor, got " + x.shape_string());
  return sum_all(x, 1.0f / static_cast<float>(x.value().size()));
}

Tensor sum(const Tensor& x, int axis) { return sum_axis("sum", x, axis, false); }
Tensor mean(const Tensor& x, int axis) { return sum_axis("mean", x, axis, true); }

}  // namespace sdnav::core
