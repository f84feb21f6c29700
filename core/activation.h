// The activations a network spec names, in one table (core/activation.cpp): a row is the word of
// network specs and model files, the op, and, where there is one, the fused op Sequential runs for
// a Linear followed by the activation. A new activation is one functor in core/elementwise.h and
// one row of the table. The rows live as long as the program: modules and Sequential keep
// pointers to them, so an Activation is passed as a reference to its row (activation_named).
#pragma once

#include <memory>
#include <string_view>

#include "core/module.h"

namespace sdnav::core {

struct Activation {
  using Op = Tensor (*)(const Tensor& x);
  using FusedLinear = Tensor (*)(const Tensor& x, const Tensor& weight, const Tensor& bias);

  std::string_view name;
  Op apply;
  FusedLinear after_linear;  // linear + this activation as one op; nullptr: two steps
};

// The row of `name`, or nullptr.
const Activation* find_activation(std::string_view name);
// The row of `name`; std::invalid_argument naming every word when there is none.
const Activation& activation_named(std::string_view name);

// A parameter-free module applying one activation: the element type Sequential pushes after a
// Linear.
class ActivationModule : public Cloneable<ActivationModule, UnaryModule> {
 public:
  explicit ActivationModule(const Activation& activation) : activation_(&activation) {}
  Tensor forward(const Tensor& x) override { return activation_->apply(x); }
  std::shared_ptr<Module> empty_like() const override;
  const Activation& activation() const { return *activation_; }

 private:
  const Activation* activation_;
};

// LibTorch's names for the two activations a hand-built Sequential uses most.
class ReLU : public ActivationModule {
 public:
  ReLU() : ActivationModule(activation_named("relu")) {}
};
class Tanh : public ActivationModule {
 public:
  Tanh() : ActivationModule(activation_named("tanh")) {}
};

}  // namespace sdnav::core
