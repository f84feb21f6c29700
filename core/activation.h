// Parameter-free activation modules for Sequential. Each forwards to the op of the same name.
#pragma once

#include <memory>

#include "core/module.h"
#include "core/ops.h"

namespace sdnav::core {

class ReLU : public UnaryModule {
 public:
  Tensor forward(const Tensor& x) override { return relu(x); }
  std::shared_ptr<Module> clone() const override { return std::make_shared<ReLU>(); }
};

class Tanh : public UnaryModule {
 public:
  Tensor forward(const Tensor& x) override { return core::tanh(x); }
  std::shared_ptr<Module> clone() const override { return std::make_shared<Tanh>(); }
};

class Sigmoid : public UnaryModule {
 public:
  Tensor forward(const Tensor& x) override { return sigmoid(x); }
  std::shared_ptr<Module> clone() const override { return std::make_shared<Sigmoid>(); }
};

class Identity : public UnaryModule {
 public:
  Tensor forward(const Tensor& x) override { return x; }
  std::shared_ptr<Module> clone() const override { return std::make_shared<Identity>(); }
};

}  // namespace sdnav::core
