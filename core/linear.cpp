#include "core/linear.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/ops.h"

namespace sdnav::core {

namespace {

Matrix uniform_matrix(Index rows, Index cols, double bound, base::Rng& rng) {
  Matrix m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-bound, bound));
  return m;
}

void check_features(Index in, Index out) {
  if (in <= 0 || out <= 0)
    throw std::invalid_argument("Linear: in and out features must be > 0, got in " + std::to_string(in) + " and out " +
                                std::to_string(out));
}

}  // namespace

Linear::Linear(Index in, Index out, base::Rng& rng) {
  check_features(in, out);
  const double bound = 1.0 / std::sqrt(static_cast<double>(in));
  weight_ = register_parameter("weight", uniform_matrix(out, in, bound, rng));
  bias_ = register_parameter("bias", uniform_matrix(1, out, bound, rng), FileShape::vector);
}

Linear::Linear(Index in, Index out) {
  check_features(in, out);
  weight_ = register_parameter("weight", Matrix::Zero(out, in));
  bias_ = register_parameter("bias", Matrix::Zero(1, out), FileShape::vector);
}

std::shared_ptr<Linear> Linear::zeros(Index in, Index out) { return std::shared_ptr<Linear>(new Linear(in, out)); }

Tensor Linear::forward(const Tensor& x) { return linear(x, weight_, bias_); }


}  // namespace sdnav::core
