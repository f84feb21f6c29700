// Sequential: a chain of UnaryModules, children named "0", "1", ... like torch.nn.Sequential.
#pragma once

#include <memory>
#include <vector>

#include "core/activation.h"
#include "core/linear.h"
#include "core/module.h"

namespace sdnav::core {

class Sequential : public UnaryModule {
 public:
  Sequential() = default;
  void push_back(std::shared_ptr<UnaryModule> module);

  // Runs the chain. A Linear directly followed by ReLU or Tanh runs as one fused op
  // (linear_relu / linear_tanh): the same numbers, one graph node and one pass fewer.
  Tensor forward(const Tensor& x) override;
  std::shared_ptr<Module> clone() const override;

  size_t size() const { return modules_.size(); }
  const std::shared_ptr<UnaryModule>& operator[](size_t i) const { return modules_.at(i); }

 private:
  std::vector<std::shared_ptr<UnaryModule>> modules_;
};

}  // namespace sdnav::core
