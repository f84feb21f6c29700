#include "core/module.h"

#include <algorithm>
#include <stdexcept>

namespace sdnav::core {

Module::~Module() = default;

void Module::check_new_name(const std::string& name) const {
  if (name.empty() || name.find('.') != std::string::npos)
    throw std::invalid_argument("Module: a parameter or module name must be non-empty and contain no '.', got \"" +
                                name + "\"");
  for (const auto& [existing, _] : parameters_)
    if (existing == name) throw std::invalid_argument("Module: duplicate name \"" + name + "\"");
  for (const auto& [existing, _] : children_)
    if (existing == name) throw std::invalid_argument("Module: duplicate name \"" + name + "\"");
}

Tensor& Module::register_parameter(const std::string& name, Matrix init, FileShape shape) {
  check_new_name(name);
  if (shape == FileShape::vector) {
    if (init.rows() != 1)
      throw std::invalid_argument("Module: vector parameter \"" + name + "\" must have one row, got " +
                                  std::to_string(init.rows()));
    vector_parameters_.push_back(name);
  }
  parameters_.emplace_back(name, Tensor(std::move(init), true));
  return parameters_.back().second;
}

void Module::add_child(const std::string& name, std::shared_ptr<Module> module) {
  check_new_name(name);
  if (!module) throw std::invalid_argument("Module: register_module(\"" + name + "\") got a null module");
  children_.emplace_back(name, std::move(module));
}

void Module::collect(const std::string& prefix, std::vector<std::pair<std::string, Tensor>>& out) const {
  for (const auto& [name, tensor] : parameters_) out.emplace_back(prefix + name, tensor);
  for (const auto& [name, child] : children_) child->collect(prefix + name + ".", out);
}

std::vector<std::pair<std::string, Tensor>> Module::named_parameters() const {
  std::vector<std::pair<std::string, Tensor>> out;
  collect("", out);
  return out;
}

std::vector<int64_t> Module::file_shape(const std::string& dotted_name) const {
  const size_t dot = dotted_name.find('.');
  if (dot != std::string::npos) {
    const std::string head = dotted_name.substr(0, dot);
    for (const auto& [name, child] : children_)
      if (name == head) return child->file_shape(dotted_name.substr(dot + 1));
  }
  for (const auto& [name, tensor] : parameters_) {
    if (name != dotted_name) continue;
    const bool vector = std::find(vector_parameters_.begin(), vector_parameters_.end(), name) != vector_parameters_.end();
    if (vector) return {tensor.cols()};
    return {tensor.rows(), tensor.cols()};
  }
  throw std::invalid_argument("Module: no parameter \"" + dotted_name + "\"");
}

std::vector<Tensor> Module::parameters() const {
  std::vector<Tensor> out;
  for (auto& [_, tensor] : named_parameters()) out.push_back(tensor);
  return out;
}

void Module::zero_grad() {
  for (Tensor& p : parameters())
    if (p.grad().size() != 0) p.mutable_grad().setZero();
}

void Module::set_requires_grad(bool on) {
  for (Tensor& p : parameters()) p.set_requires_grad(on);
}

FrozenParameters::FrozenParameters(const Module& module) {
  for (Tensor& p : module.parameters()) {
    previous_.emplace_back(p, p.requires_grad());
    p.set_requires_grad(false);
  }
}

FrozenParameters::~FrozenParameters() {
  for (auto& [p, on] : previous_) p.set_requires_grad(on);
}

std::shared_ptr<Module> Module::clone() const {
  std::shared_ptr<Module> copy = empty_like();
  copy_parameters(*this, *copy);
  return copy;
}

namespace {

// Pairs up the parameters of two modules, checking that they describe the same architecture.
std::vector<std::pair<Tensor, Tensor>> matching_parameters(const char* op, const Module& source, const Module& target) {
  const auto from = source.named_parameters();
  const auto to = target.named_parameters();
  if (from.size() != to.size())
    throw std::invalid_argument(std::string(op) + ": source has " + std::to_string(from.size()) +
                                " parameters, target has " + std::to_string(to.size()));
  std::vector<std::pair<Tensor, Tensor>> pairs;
  for (size_t i = 0; i < from.size(); ++i) {
    const auto& [name_from, t_from] = from[i];
    const auto& [name_to, t_to] = to[i];
    if (name_from != name_to || t_from.rows() != t_to.rows() || t_from.cols() != t_to.cols())
      throw std::invalid_argument(std::string(op) + ": parameter " + std::to_string(i) + " differs: source \"" +
                                  name_from + "\" " + t_from.shape_string() + ", target \"" + name_to + "\" " +
                                  t_to.shape_string());
    pairs.emplace_back(t_from, t_to);
  }
  return pairs;
}

}  // namespace

void copy_parameters(const Module& source, Module& target) {
  for (auto& [from, to] : matching_parameters("copy_parameters", source, target)) to.mutable_value() = from.value();
}

void soft_update(const Module& source, Module& target, float tau) {
  if (!(tau >= 0.0f && tau <= 1.0f))
    throw std::invalid_argument("soft_update: tau must be in [0, 1], got " + std::to_string(tau));
  const float keep = 1.0f - tau;
  // Same arithmetic order as torch's target.mul_(1 - tau).add_(source, alpha=tau).
  for (auto& [from, to] : matching_parameters("soft_update", source, target))
    to.mutable_value() = to.value() * keep + from.value() * tau;
}

}  // namespace sdnav::core
