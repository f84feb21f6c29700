// Sequential: a chain of UnaryModules, children named "0", "1", ... like torch.nn.Sequential.
#pragma once

#include <memory>
#include <vector>

#include "core/activation.h"
#include "core/linear.h"
#include "core/module.h"

namespace sdnav::core {

class Sequential : public Cloneable<Sequential, UnaryModule> {
 public:
  Sequential() = default;
  void push_back(std::shared_ptr<UnaryModule> module);
  // A layer and its activation: two children, as nn.Sequential numbers them, and one step of the
  // chain when the activation has a fused op (Activation::after_linear: the same numbers, one
  // graph node and one pass fewer); any other activation runs after the layer.
  void push_back(std::shared_ptr<Linear> layer, const Activation& activation);

  Tensor forward(const Tensor& x) override;
  std::shared_ptr<Module> empty_like() const override;

  size_t size() const { return modules_.size(); }
  const std::shared_ptr<UnaryModule>& operator[](size_t i) const { return modules_.at(i); }

 private:
  struct Step {
    std::shared_ptr<UnaryModule> module;      // run alone, or
    std::shared_ptr<Linear> layer;            // run with its activation's fused op
    const Activation* activation = nullptr;
  };

  void append_child(std::shared_ptr<UnaryModule> module);

  std::vector<std::shared_ptr<UnaryModule>> modules_;  // the children, in order
  std::vector<Step> steps_;
};

}  // namespace sdnav::core
