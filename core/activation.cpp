#include "core/activation.h"

namespace sdnav::core {

std::shared_ptr<UnaryModule> make_activation(Activation activation) {
  switch (activation) {
    case Activation::relu: return std::make_shared<ReLU>();
    case Activation::tanh: return std::make_shared<Tanh>();
    case Activation::sigmoid: return std::make_shared<Sigmoid>();
    case Activation::identity: break;
  }
  return std::make_shared<Identity>();
}

}  // namespace sdnav::core
