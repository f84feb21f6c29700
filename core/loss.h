// Regression losses, each reduced by the mean over all elements (PyTorch's default reduction).
#pragma once

#include "core/tensor.h"

namespace sdnav::core {

// mean((prediction - target)^2); shapes must match exactly.
Tensor mse_loss(const Tensor& prediction, const Tensor& target);

// PyTorch's smooth_l1_loss (the paper's eq. 9 at beta = 1): per element d = prediction - target,
// 0.5 d^2 / beta where |d| < beta, else |d| - 0.5 beta; beta = 0 is the L1 loss. Shapes must match.
Tensor smooth_l1_loss(const Tensor& prediction, const Tensor& target, float beta = 1.0f);

}  // namespace sdnav::core
