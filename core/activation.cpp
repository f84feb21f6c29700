#include "core/activation.h"

#include <array>
#include <stdexcept>
#include <string>

#include "core/elementwise.h"
#include "core/ops.h"

namespace sdnav::core {
namespace {

template <class F>
Tensor elementwise(const Tensor& x) {
  return unary_op(x, F{});
}

Tensor identity(const Tensor& x) { return x; }

// In the order messages list the words. ReLU and tanh, the activations of the hidden and output
// layers, run fused after their Linear (one node and one pass fewer, the same numbers).
constexpr std::array kActivations = {
    Activation{"relu", elementwise<fn::Relu>, linear_relu},
    Activation{"tanh", elementwise<fn::Tanh>, linear_tanh},
    Activation{"sigmoid", elementwise<fn::Sigmoid>, nullptr},
    Activation{"identity", identity, nullptr},
};

}  // namespace

const Activation* find_activation(std::string_view name) {
  for (const Activation& a : kActivations)
    if (a.name == name) return &a;
  return nullptr;
}

const Activation& activation_named(std::string_view name) {
  if (const Activation* a = find_activation(name)) return *a;
  std::string words;
  for (const Activation& a : kActivations) words.append(words.empty() ? "" : ", ").append(a.name);
  throw std::invalid_argument("unknown activation \"" + std::string(name) + "\" (one of " + words + ")");
}

std::shared_ptr<Module> ActivationModule::empty_like() const {
  return std::make_shared<ActivationModule>(*activation_);
}

}  // namespace sdnav::core
