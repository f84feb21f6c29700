// State dicts: a module's parameters and an optimiser's state as named entries of a TensorFile,
// the way LibTorch's state_dict() names them, so a checkpoint is a plain safetensors file whose
// tensors say what they are:
//   module     "<prefix><dotted parameter name>"   e.g. "agent.actor.global.0.weight"
//   optimiser  metadata "<prefix>step", tensors "<prefix>slot.<i>" (Adam: m then v, per parameter)
// Loading needs a module or optimiser of the same shape: every entry must be present with the
// parameter's number of elements, else the error names it.
#pragma once

#include <string>

#include "core/module.h"
#include "core/optim.h"
#include "core/safetensors.h"

namespace sdnav::core {

void save_state_dict(const Module& module, TensorFile& file, const std::string& prefix);
void load_state_dict(Module& module, const TensorFile& file, const std::string& prefix);

void save_state_dict(const Optimizer& optimizer, TensorFile& file, const std::string& prefix);
void load_state_dict(Optimizer& optimizer, const TensorFile& file, const std::string& prefix);

}  // namespace sdnav::core
