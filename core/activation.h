// Parameter-free activation modules for Sequential, each forwarding to the op of the same name,
// and the Activation a network spec names (nets/network.h).
#pragma once

#include <memory>

#include "core/base/names.h"
#include "core/module.h"
#include "core/ops.h"

namespace sdnav::core {

enum class Activation { relu, tanh, sigmoid, identity };
inline constexpr base::NameTable<Activation, 4> kActivationNames{{{"relu", Activation::relu},
                                                                  {"tanh", Activation::tanh},
                                                                  {"sigmoid", Activation::sigmoid},
                                                                  {"identity", Activation::identity}}};

class ReLU : public Cloneable<ReLU, UnaryModule> {
 public:
  Tensor forward(const Tensor& x) override { return relu(x); }
  std::shared_ptr<Module> empty_like() const override { return std::make_shared<ReLU>(); }
};

class Tanh : public Cloneable<Tanh, UnaryModule> {
 public:
  Tensor forward(const Tensor& x) override { return core::tanh(x); }
  std::shared_ptr<Module> empty_like() const override { return std::make_shared<Tanh>(); }
};

class Sigmoid : public Cloneable<Sigmoid, UnaryModule> {
 public:
  Tensor forward(const Tensor& x) override { return sigmoid(x); }
  std::shared_ptr<Module> empty_like() const override { return std::make_shared<Sigmoid>(); }
};

class Identity : public Cloneable<Identity, UnaryModule> {
 public:
  Tensor forward(const Tensor& x) override { return x; }
  std::shared_ptr<Module> empty_like() const override { return std::make_shared<Identity>(); }
};

std::shared_ptr<UnaryModule> make_activation(Activation activation);

}  // namespace sdnav::core
