#include "core/state_dict.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/state_reader.h"

namespace sdnav::core {
namespace {

void add_matrix(TensorFile& file, const std::string& name, std::vector<int64_t> shape, const Matrix& m) {
  file.tensors.push_back({name, std::move(shape), std::vector<float>(m.data(), m.data() + m.size())});
}

// The tensor `name`: it must have one of the `shapes` (row-major, as stored).
const TensorRecord& checked_tensor(const TensorFile& file, const std::string& name,
                                   const std::vector<std::vector<int64_t>>& shapes) {
  const TensorRecord& r = file.at(name);
  if (std::find(shapes.begin(), shapes.end(), r.shape) == shapes.end() || static_cast<int64_t>(r.data.size()) != r.numel())
    throw std::runtime_error("checkpoint tensor " + r.name + " has the wrong size");
  return r;
}

void copy_into(const TensorRecord& r, Matrix& target) { std::copy(r.data.begin(), r.data.end(), target.data()); }

std::vector<int64_t> matrix_shape(const Matrix& m) { return {m.rows(), m.cols()}; }

}  // namespace

void save_state_dict(const Module& module, TensorFile& file, const std::string& prefix) {
  for (const auto& [name, t] : module.named_parameters())
    add_matrix(file, prefix + name, module.file_shape(name), t.value());
}

// Every entry is checked before the first is copied: a file that does not fit changes nothing.
void load_state_dict(Module& module, const TensorFile& file, const std::string& prefix) {
  std::vector<std::pair<const TensorRecord*, Tensor>> reads;
  for (auto& [name, t] : module.named_parameters())
    reads.emplace_back(&checked_tensor(file, prefix + name, {module.file_shape(name)}), t);
  for (auto& [record, t] : reads) copy_into(*record, t.mutable_value());
}

void save_state_dict(const Optimizer& optimizer, TensorFile& file, const std::string& prefix) {
  const OptimizerState s = optimizer.state();
  file.metadata[prefix + "step"] = std::to_string(s.step);
  for (size_t i = 0; i < s.slots.size(); ++i) add_matrix(file, prefix + "slot." + std::to_string(i), matrix_shape(s.slots[i]), s.slots[i]);
}

void load_state_dict(Optimizer& optimizer, const TensorFile& file, const std::string& prefix) {
  OptimizerState s = optimizer.state();  // the right number and shapes of slots
  StateReader(file, prefix).read("step", s.step);
  for (size_t i = 0; i < s.slots.size(); ++i)
    copy_into(checked_tensor(file, prefix + "slot." + std::to_string(i), {matrix_shape(s.slots[i])}), s.slots[i]);
  optimizer.load_state(s);
}

}  // namespace sdnav::core
