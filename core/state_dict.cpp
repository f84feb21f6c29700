#include "core/state_dict.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace sdnav::core {
namespace {

void add_matrix(TensorFile& file, const std::string& name, const Matrix& m) {
  file.tensors.push_back({name, {m.rows(), m.cols()}, std::vector<float>(m.data(), m.data() + m.size())});
}

// Copies the tensor `name` into `target`, whose size it must have.
void read_matrix(const TensorFile& file, const std::string& name, Matrix& target) {
  const TensorRecord& r = file.at(name);
  if (r.numel() != target.size()) throw std::runtime_error("checkpoint tensor " + r.name + " has the wrong size");
  std::copy(r.data.begin(), r.data.end(), target.data());
}

}  // namespace

void save_state_dict(const Module& module, TensorFile& file, const std::string& prefix) {
  for (const auto& [name, t] : module.named_parameters()) add_matrix(file, prefix + name, t.value());
}

void load_state_dict(Module& module, const TensorFile& file, const std::string& prefix) {
  for (auto& [name, t] : module.named_parameters()) read_matrix(file, prefix + name, t.mutable_value());
}

void save_state_dict(const Optimizer& optimizer, TensorFile& file, const std::string& prefix) {
  const OptimizerState s = optimizer.state();
  file.metadata[prefix + "step"] = std::to_string(s.step);
  for (size_t i = 0; i < s.slots.size(); ++i) add_matrix(file, prefix + "slot." + std::to_string(i), s.slots[i]);
}

void load_state_dict(Optimizer& optimizer, const TensorFile& file, const std::string& prefix) {
  OptimizerState s = optimizer.state();  // the right number and shapes of slots
  s.step = std::stoll(file.meta(prefix + "step"));
  for (size_t i = 0; i < s.slots.size(); ++i) read_matrix(file, prefix + "slot." + std::to_string(i), s.slots[i]);
  optimizer.load_state(s);
}

}  // namespace sdnav::core
