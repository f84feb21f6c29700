// Optimisers with torch.optim's exact update rules and a state a checkpoint can save and restore.
#pragma once

#include <cstdint>
#include <vector>

#include "core/tensor.h"

namespace sdnav::core {

struct AdamOptions {
  float lr = 1e-3f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float eps = 1e-8f;
  float weight_decay = 0.0f;  // L2 added to the gradient (torch.optim.Adam, not AdamW)
};

struct SGDOptions {
  float lr;
  float momentum = 0.0f;
  float weight_decay = 0.0f;
};

// Everything an optimiser needs to continue identically after a restart: the step count and its
// per-parameter slots (Adam: every first moment m in parameter order, then every second moment v;
// SGD with momentum: the momentum buffers; SGD without: none).
struct OptimizerState {
  int64_t step = 0;
  std::vector<Matrix> slots;
};

class Optimizer {
 public:
  explicit Optimizer(std::vector<Tensor> params);
  virtual ~Optimizer();
  virtual void step() = 0;
  void zero_grad();  // sets every allocated parameter grad to zero (keeps the storage)
  virtual OptimizerState state() const = 0;
  // Validates the slot count and every shape, and throws std::invalid_argument before changing anything.
  virtual void load_state(const OptimizerState& state) = 0;
  const std::vector<Tensor>& params() const { return params_; }

 protected:
  void check_slots(const char* op, const OptimizerState& state, size_t slots_per_param) const;
  std::vector<Tensor> params_;
};

// torch.optim.Adam (amsgrad off, maximize off), the same arithmetic order as torch 1.13's
// single-tensor loop. A parameter whose grad was never allocated is skipped, as torch skips
// parameters whose .grad is None.
class Adam : public Optimizer {
 public:
  Adam(std::vector<Tensor> params, AdamOptions options);
  void step() override;
  OptimizerState state() const override;
  void load_state(const OptimizerState& state) override;
  const AdamOptions& options() const { return options_; }
  // A new learning rate from the next step on (torch: param_group["lr"] = lr, as a scheduler does).
  void set_lr(float lr) { options_.lr = lr; }

 private:
  AdamOptions options_;
  int64_t step_ = 0;
  std::vector<Matrix> m_, v_;
};

// torch.optim.SGD (dampening 0, no Nesterov): the first momentum buffer is the gradient itself.
class SGD : public Optimizer {
 public:
  SGD(std::vector<Tensor> params, SGDOptions options);
  void step() override;
  OptimizerState state() const override;
  void load_state(const OptimizerState& state) override;

 private:
  SGDOptions options_;
  int64_t step_ = 0;
  std::vector<Matrix> momentum_;
};

}  // namespace sdnav::core
