#include "core/loss.h"

#include <stdexcept>
#include <string>

#include "core/elementwise.h"
#include "core/ops.h"

namespace sdnav::core {

namespace {

// Losses do not broadcast: a (B x 1) prediction against a (1 x B) target would silently become B x B.
void check_same_shape(const char* op, const Tensor& prediction, const Tensor& target) {
  if (prediction.rows() != target.rows() || prediction.cols() != target.cols())
    throw std::invalid_argument(detail::shapes_message(op, prediction, target, "prediction and target need the same shape"));
}

}  // namespace

Tensor mse_loss(const Tensor& prediction, const Tensor& target) {
  check_same_shape("mse_loss", prediction, target);
  return mean(square(prediction - target));
}

Tensor smooth_l1_loss(const Tensor& prediction, const Tensor& target, float beta) {
  check_same_shape("smooth_l1_loss", prediction, target);
  if (!(beta >= 0.0f))
    throw std::invalid_argument("smooth_l1_loss: beta must be >= 0, got " + std::to_string(beta));
  return mean(unary_op(prediction - target, fn::SmoothL1{beta}));
}

}  // namespace sdnav::core
