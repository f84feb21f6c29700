// State dicts: a module's parameters and an optimiser's state as named entries of a TensorFile,
// the way LibTorch's state_dict() names them, so a checkpoint is a plain safetensors file whose
// tensors say what they are:
//   module     "<prefix><dotted parameter name>"   e.g. "agent.actor.global.0.weight"
//   optimiser  metadata "<prefix>step", tensors "<prefix>slot.<i>" (Adam: m then v, per parameter)
// Checkpoints and model files (nets/model_file.h) store parameters this one way, in PyTorch's
// shapes: a weight [out, in], a bias [out] (core keeps a bias 1 x out in memory). Loading needs a
// module or optimiser of the same shape: every entry must be present with the parameter's shape
// (a bias stored [1, out], as early checkpoints held it, included), else the error names it and
// nothing is loaded.
#pragma once

#include <string>
#include <vector>

#include "core/module.h"
#include "core/optim.h"
#include "core/safetensors.h"

namespace sdnav::core {

// The file shape of parameter `name`: [out] for a bias (a "*.bias" of one row), else [rows, cols].
std::vector<int64_t> parameter_file_shape(const std::string& name, const Matrix& value);

void save_state_dict(const Module& module, TensorFile& file, const std::string& prefix);
void load_state_dict(Module& module, const TensorFile& file, const std::string& prefix);

void save_state_dict(const Optimizer& optimizer, TensorFile& file, const std::string& prefix);
void load_state_dict(Optimizer& optimizer, const TensorFile& file, const std::string& prefix);

}  // namespace sdnav::core
