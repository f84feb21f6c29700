#include "core/layer_norm.h"

#include <stdexcept>
#include <string>

#include "core/ops.h"

namespace sdnav::core {

LayerNorm::LayerNorm(Index features, float eps, float gain) : eps_(eps) {
  if (features <= 0) throw std::invalid_argument("LayerNorm: features must be > 0, got " + std::to_string(features));
  if (!(eps > 0)) throw std::invalid_argument("LayerNorm: eps must be > 0, got " + std::to_string(eps));
  weight_ = register_parameter("weight", Matrix::Constant(1, features, gain), FileShape::vector);
  bias_ = register_parameter("bias", Matrix::Zero(1, features), FileShape::vector);
}

LayerNorm::LayerNorm(Index features, float eps) : LayerNorm(features, eps, 1.0f) {}

std::shared_ptr<LayerNorm> LayerNorm::zeros(Index features, float eps) {
  return std::shared_ptr<LayerNorm>(new LayerNorm(features, eps, 0.0f));
}

// Written with the graph's own ops, so its gradient is theirs (one gradient path): the row mean and
// variance broadcast as a column, the gain and bias as a row.
Tensor LayerNorm::forward(const Tensor& x) {
  if (x.cols() != features())
    throw std::invalid_argument("LayerNorm: input has " + std::to_string(x.cols()) + " columns, expected " +
                                std::to_string(features()));
  const Tensor centred = x - mean(x, 1);
  const Tensor inverse_std = rsqrt(mean(square(centred), 1) + eps_);
  return centred * inverse_std * weight_ + bias_;
}

}  // namespace sdnav::core
