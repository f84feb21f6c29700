#include "core/sequential.h"

#include <stdexcept>
#include <string>

#include "core/ops.h"

namespace sdnav::core {

void Sequential::push_back(std::shared_ptr<UnaryModule> module) {
  register_module(std::to_string(modules_.size()), module);
  modules_.push_back(std::move(module));
}

Tensor Sequential::forward(const Tensor& x) {
  Tensor h = x;
  for (size_t i = 0; i < modules_.size(); ++i) {
    const auto* layer = dynamic_cast<const Linear*>(modules_[i].get());
    const UnaryModule* next = i + 1 < modules_.size() ? modules_[i + 1].get() : nullptr;
    if (layer && next && dynamic_cast<const ReLU*>(next)) {
      h = linear_relu(h, layer->weight(), layer->bias());
      ++i;
    } else if (layer && next && dynamic_cast<const Tanh*>(next)) {
      h = linear_tanh(h, layer->weight(), layer->bias());
      ++i;
    } else {
      h = modules_[i]->forward(h);
    }
  }
  return h;
}

std::shared_ptr<Module> Sequential::clone() const {
  auto copy = std::make_shared<Sequential>();
  for (const auto& module : modules_) {
    auto child = std::dynamic_pointer_cast<UnaryModule>(module->clone());
    if (!child) throw std::logic_error("Sequential::clone: a child's clone() is not a UnaryModule");
    copy->push_back(std::move(child));
  }
  copy->train(is_training());
  return copy;
}

}  // namespace sdnav::core
