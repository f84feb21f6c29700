#include "core/sequential.h"

#include <string>

#include "core/ops.h"

namespace sdnav::core {

void Sequential::append_child(std::shared_ptr<UnaryModule> module) {
  register_module(std::to_string(modules_.size()), module);
  modules_.push_back(std::move(module));
}

void Sequential::push_back(std::shared_ptr<UnaryModule> module) {
  append_child(module);
  steps_.push_back({std::move(module), nullptr});
}

void Sequential::push_back(std::shared_ptr<Linear> layer, const Activation& activation) {
  auto activation_module = std::make_shared<ActivationModule>(activation);
  if (!activation.after_linear) {
    push_back(std::static_pointer_cast<UnaryModule>(layer));
    push_back(std::move(activation_module));
    return;
  }
  append_child(layer);
  append_child(std::move(activation_module));
  steps_.push_back({nullptr, std::move(layer), &activation});
}

Tensor Sequential::forward(const Tensor& x) {
  Tensor h = x;
  for (const Step& step : steps_)
    h = step.layer ? step.activation->after_linear(h, step.layer->weight(), step.layer->bias()) : step.module->forward(h);
  return h;
}

std::shared_ptr<Module> Sequential::empty_like() const {
  auto copy = std::make_shared<Sequential>();
  for (const Step& step : steps_) {
    if (step.layer)
      copy->push_back(std::static_pointer_cast<Linear>(step.layer->empty_like()), *step.activation);
    else
      copy->push_back(std::static_pointer_cast<UnaryModule>(step.module->empty_like()));
  }
  return copy;
}

}  // namespace sdnav::core
