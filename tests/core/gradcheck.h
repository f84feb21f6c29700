// Jacobian check shared by the op tests: backward() against central differences.
//
// The engine computes in float; the check weighs every output element by a fixed random weight
// (so a transposed or mis-broadcast gradient cannot cancel out), sums in double, and compares the
// analytic gradient of that scalar with (L(x + h) - L(x - h)) / 2h for every input element.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "core/base/rng.h"
#include "core/no_grad.h"
#include "core/ops.h"

namespace sdnav::core::testing {

inline Matrix random_matrix(Index rows, Index cols, base::Rng& rng, double lo = -1.0, double hi = 1.0) {
  Matrix m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(lo, hi));
  return m;
}

using OpUnderTest = std::function<Tensor(const std::vector<Tensor>&)>;

inline double weighted_sum(const Matrix& out, const Matrix& weights) {
  double total = 0.0;
  for (Index i = 0; i < out.size(); ++i) total += static_cast<double>(out.data()[i]) * weights.data()[i];
  return total;
}

// Checks d(sum(op(inputs) .* W))/d(input) for every input; inputs are requires-grad leaves.
inline void expect_gradients_match(const OpUnderTest& op, std::vector<Matrix> values, double step = 1e-2,
                                   double tolerance = 2e-3) {
  base::Rng rng(99);
  std::vector<Tensor> inputs;
  for (auto& v : values) inputs.emplace_back(v, true);
  Tensor out = op(inputs);
  const Matrix weights = random_matrix(out.rows(), out.cols(), rng, 0.5, 1.5);
  sum(out * Tensor(weights)).backward();

  for (size_t k = 0; k < inputs.size(); ++k) {
    ASSERT_EQ(inputs[k].grad().rows(), values[k].rows()) << "input " << k << " got no gradient";
    for (Index i = 0; i < values[k].size(); ++i) {
      auto loss_at = [&](float delta) {
        std::vector<Tensor> shifted;
        for (size_t j = 0; j < values.size(); ++j) {
          Matrix v = values[j];
          if (j == k) v.data()[i] += delta;
          shifted.emplace_back(v, false);
        }
        NoGradGuard no_grad;
        return weighted_sum(op(shifted).value(), weights);
      };
      const float h = static_cast<float>(step);
      const double numeric = (loss_at(h) - loss_at(-h)) / (2.0 * step);
      const double analytic = inputs[k].grad().data()[i];
      EXPECT_NEAR(analytic, numeric, tolerance * std::max(1.0, std::abs(numeric)))
          << "input " << k << " element " << i;
    }
  }
}

}  // namespace sdnav::core::testing
