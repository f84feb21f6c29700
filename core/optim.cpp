#include "core/optim.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sdnav::core {

Optimizer::Optimizer(std::vector<Tensor> params) : params_(std::move(params)) {
  for (size_t i = 0; i < params_.size(); ++i)
    if (!params_[i].defined() || !params_[i].requires_grad() || !params_[i].is_leaf())
      throw std::invalid_argument("Optimizer: parameter " + std::to_string(i) +
                                  " must be a defined requires-grad leaf tensor");
}

Optimizer::~Optimizer() = default;

void Optimizer::zero_grad() {
  for (Tensor& p : params_)
    if (p.grad().size() != 0) p.mutable_grad().setZero();
}

void Optimizer::check_slots(const char* op, const OptimizerState& state, size_t slots_per_param) const {
  const size_t expected = slots_per_param * params_.size();
  if (state.step < 0) throw std::invalid_argument(std::string(op) + ": step must be >= 0, got " + std::to_string(state.step));
  if (state.slots.size() != expected)
    throw std::invalid_argument(std::string(op) + ": expected " + std::to_string(expected) + " slots, got " +
                                std::to_string(state.slots.size()));
  for (size_t i = 0; i < expected; ++i) {
    const Tensor& p = params_[i % params_.size()];
    const Matrix& slot = state.slots[i];
    if (slot.rows() != p.rows() || slot.cols() != p.cols())
      throw std::invalid_argument(std::string(op) + ": slot " + std::to_string(i) + " is " +
                                  std::to_string(slot.rows()) + "x" + std::to_string(slot.cols()) +
                                  ", its parameter is " + p.shape_string());
  }
}

namespace {

// The double a user would have typed for this float: the shortest decimal that rounds to it
// (0.9f -> 0.9, not 0.89999997615814209). torch receives hyperparameters as Python doubles and
// computes 1 - beta1 ** step and lr / bias_correction in double, so we do it with these values.
double as_typed(float x) {
  char text[32];
  const auto printed = std::to_chars(text, text + sizeof text, x);
  double value = 0.0;
  std::from_chars(text, printed.ptr, value);
  return value;
}

}  // namespace

Adam::Adam(std::vector<Tensor> params, AdamOptions options) : Optimizer(std::move(params)), options_(options) {
  if (!(options_.lr >= 0.0f) || !(options_.eps >= 0.0f) || !(options_.beta1 >= 0.0f && options_.beta1 < 1.0f) ||
      !(options_.beta2 >= 0.0f && options_.beta2 < 1.0f) || !(options_.weight_decay >= 0.0f))
    throw std::invalid_argument("Adam: needs lr >= 0, eps >= 0, betas in [0, 1), weight_decay >= 0");
  for (const Tensor& p : params_) {
    m_.push_back(Matrix::Zero(p.rows(), p.cols()));
    v_.push_back(Matrix::Zero(p.rows(), p.cols()));
  }
}

void Adam::step() {
  ++step_;
  // torch computes the scalars in double (Python floats) and casts them to float at each kernel.
  const double beta1 = as_typed(options_.beta1), beta2 = as_typed(options_.beta2);
  const double bias_correction1 = 1.0 - std::pow(beta1, static_cast<double>(step_));
  const double bias_correction2 = 1.0 - std::pow(beta2, static_cast<double>(step_));
  const float step_size = static_cast<float>(as_typed(options_.lr) / bias_correction1);
  const float bias_correction2_sqrt = static_cast<float>(std::sqrt(bias_correction2));
  const float b1 = options_.beta1, one_minus_b1 = static_cast<float>(1.0 - beta1);
  const float b2 = options_.beta2, one_minus_b2 = static_cast<float>(1.0 - beta2);
  const float eps = options_.eps, decay = options_.weight_decay;
  for (size_t i = 0; i < params_.size(); ++i) {
    Tensor& p = params_[i];
    if (p.grad().size() == 0) continue;
    float* __restrict param = p.mutable_value().data();
    float* __restrict m = m_[i].data();
    float* __restrict v = v_[i].data();
    const float* __restrict raw_grad = p.grad().data();
    const Index n = p.mutable_value().size();
    // Element by element, each line one torch kernel: grad.add(param, alpha=wd);
    // exp_avg.mul_(b1).add_(grad, alpha=1-b1); exp_avg_sq.mul_(b2).addcmul_(grad, grad, value=1-b2);
    // denom = sqrt(exp_avg_sq) / bc2_sqrt + eps; param.addcdiv_(exp_avg, denom, value=-step_size).
    // The pointers do not alias and sqrt need not set errno (core/CMakeLists.txt), so the compiler
    // vectorises the loop; sqrt and division are correctly rounded in vector registers too, so the
    // bits are those of the scalar loop.
    auto update = [&](auto grad_of) {
      for (Index k = 0; k < n; ++k) {
        const float g = grad_of(k);
        m[k] = m[k] * b1 + one_minus_b1 * g;
        v[k] = v[k] * b2 + one_minus_b2 * g * g;
        const float denom = std::sqrt(v[k]) / bias_correction2_sqrt + eps;
        param[k] = param[k] + -step_size * m[k] / denom;
      }
    };
    if (decay != 0.0f) {
      update([&](Index k) { return raw_grad[k] + decay * param[k]; });
    } else {
      update([&](Index k) { return raw_grad[k]; });
    }
  }
}

OptimizerState Adam::state() const {
  OptimizerState s;
  s.step = step_;
  s.slots = m_;
  s.slots.insert(s.slots.end(), v_.begin(), v_.end());
  return s;
}

void Adam::load_state(const OptimizerState& state) {
  check_slots("Adam::load_state", state, 2);
  const size_t n = params_.size();
  step_ = state.step;
  m_.assign(state.slots.begin(), state.slots.begin() + static_cast<std::ptrdiff_t>(n));
  v_.assign(state.slots.begin() + static_cast<std::ptrdiff_t>(n), state.slots.end());
}

SGD::SGD(std::vector<Tensor> params, SGDOptions options) : Optimizer(std::move(params)), options_(options) {
  if (!(options_.lr >= 0.0f) || !(options_.momentum >= 0.0f) || !(options_.weight_decay >= 0.0f))
    throw std::invalid_argument("SGD: needs lr, momentum and weight_decay >= 0");
  if (options_.momentum != 0.0f)
    for (const Tensor& p : params_) momentum_.push_back(Matrix::Zero(p.rows(), p.cols()));
}

void SGD::step() {
  const bool first = step_ == 0;
  ++step_;
  for (size_t i = 0; i < params_.size(); ++i) {
    Tensor& p = params_[i];
    if (p.grad().size() == 0) continue;
    Matrix g = p.grad();
    if (options_.weight_decay != 0.0f) g += options_.weight_decay * p.value();
    if (options_.momentum != 0.0f) {
      Matrix& buffer = momentum_[i];
      if (first)
        buffer = g;
      else
        buffer = buffer * options_.momentum + g;
      g = buffer;
    }
    p.mutable_value() += -options_.lr * g;
  }
}

OptimizerState SGD::state() const { return OptimizerState{step_, momentum_}; }

void SGD::load_state(const OptimizerState& state) {
  check_slots("SGD::load_state", state, options_.momentum != 0.0f ? 1 : 0);
  step_ = state.step;
  momentum_ = state.slots;
}

}  // namespace sdnav::core
