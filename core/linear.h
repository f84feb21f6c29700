// Linear: y = x W^T + b with PyTorch's layout and default initialisation.
#pragma once

#include <memory>

#include "core/base/rng.h"
#include "core/module.h"

namespace sdnav::core {

class Linear : public Cloneable<Linear, UnaryModule> {
 public:
  // weight (out x in, "weight") and bias (1 x out, "bias") drawn like torch.nn.Linear:
  // kaiming_uniform(a = sqrt 5) = U(-1/sqrt(in), 1/sqrt(in)) for the weight, then the bias from the
  // same interval; weight row-major first, then bias, as floats from rng.uniform(lo, hi).
  Linear(Index in, Index out, base::Rng& rng);
  // The same shape with every parameter zero, for a loader or clone() to fill.
  static std::shared_ptr<Linear> zeros(Index in, Index out);

  Tensor forward(const Tensor& x) override;
  std::shared_ptr<Module> empty_like() const override { return zeros(in_features(), out_features()); }

  const Tensor& weight() const { return weight_; }
  const Tensor& bias() const { return bias_; }
  Index in_features() const { return weight_.cols(); }
  Index out_features() const { return weight_.rows(); }

 private:
  Linear(Index in, Index out);  // zeros()
  Tensor weight_;
  Tensor bias_;
};

}  // namespace sdnav::core
