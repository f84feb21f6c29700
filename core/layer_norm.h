// LayerNorm: each row normalised to zero mean and unit variance over its columns, then scaled and
// shifted by a learnable gain and bias, as torch.nn.LayerNorm(features, eps) with
// elementwise_affine: y = (x - mean) / sqrt(var + eps) * weight + bias, var the biased variance.
// Parameters "weight" (ones) and "bias" (zeros), stored [features] like PyTorch's.
#pragma once

#include <memory>

#include "core/module.h"

namespace sdnav::core {

class LayerNorm : public Cloneable<LayerNorm, UnaryModule> {
 public:
  static constexpr float kDefaultEps = 1e-5f;  // torch.nn.LayerNorm's default
  explicit LayerNorm(Index features, float eps = kDefaultEps);
  // The same shape with every parameter zero, for a loader or clone() to fill.
  static std::shared_ptr<LayerNorm> zeros(Index features, float eps = kDefaultEps);

  Tensor forward(const Tensor& x) override;
  std::shared_ptr<Module> empty_like() const override { return zeros(features(), eps_); }

  Index features() const { return weight_.cols(); }
  float eps() const { return eps_; }

 private:
  LayerNorm(Index features, float eps, float gain);
  Tensor weight_;
  Tensor bias_;
  float eps_;
};

}  // namespace sdnav::core
