#include "core/gru.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/ops.h"

namespace sdnav::core {
namespace {

void check_sizes(Index in, Index hidden) {
  if (in <= 0 || hidden <= 0)
    throw std::invalid_argument("GruCell: in and hidden sizes must be > 0, got in " + std::to_string(in) +
                                " and hidden " + std::to_string(hidden));
}

// U(-bound, bound) drawn from rng, or zeros without one.
Matrix uniform_matrix(Index rows, Index cols, double bound, base::Rng* rng) {
  Matrix m = Matrix::Zero(rows, cols);
  if (rng)
    for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng->uniform(-bound, bound));
  return m;
}

}  // namespace

GruCell::GruCell(Index in, Index hidden, base::Rng& rng) : GruCell(in, hidden, &rng) {}

GruCell::GruCell(Index in, Index hidden, base::Rng* rng) {
  check_sizes(in, hidden);
  const double bound = 1.0 / std::sqrt(static_cast<double>(hidden));
  weight_ih_ = register_parameter("weight_ih", uniform_matrix(3 * hidden, in, bound, rng));
  weight_hh_ = register_parameter("weight_hh", uniform_matrix(3 * hidden, hidden, bound, rng));
  bias_ih_ = register_parameter("bias_ih", uniform_matrix(1, 3 * hidden, bound, rng), FileShape::vector);
  bias_hh_ = register_parameter("bias_hh", uniform_matrix(1, 3 * hidden, bound, rng), FileShape::vector);
}

std::shared_ptr<GruCell> GruCell::zeros(Index in, Index hidden) {
  return std::shared_ptr<GruCell>(new GruCell(in, hidden, nullptr));
}

Tensor GruCell::forward(const Tensor& x, const Tensor& h) const {
  const Index hidden = hidden_size();
  if (x.cols() != in_features() || h.cols() != hidden || x.rows() != h.rows())
    throw std::invalid_argument("GruCell: expected x of " + std::to_string(in_features()) + " and h of " +
                                std::to_string(hidden) + " columns in as many rows, got " + x.shape_string() +
                                " and " + h.shape_string());
  // Two GEMMs for the three gates, then the gates' column blocks: r, z, n.
  const Tensor gi = linear(x, weight_ih_, bias_ih_), gh = linear(h, weight_hh_, bias_hh_);
  const auto gate = [hidden](const Tensor& g, Index k) { return slice_cols(g, k * hidden, (k + 1) * hidden); };
  const Tensor r = sigmoid(gate(gi, 0) + gate(gh, 0));
  const Tensor z = sigmoid(gate(gi, 1) + gate(gh, 1));
  const Tensor n = tanh(gate(gi, 2) + r * gate(gh, 2));
  return (1.0f - z) * n + z * h;
}

}  // namespace sdnav::core
