// State dicts: a module's parameters and an optimiser's state as named entries of a TensorFile,
// the way LibTorch's state_dict() names them, so a checkpoint is a plain safetensors file whose
// tensors say what they are:
//   module     "<prefix><dotted parameter name>"   e.g. "agent.actor.global.0.weight"
//   optimiser  metadata "<prefix>step", tensors "<prefix>slot.<i>" (Adam: m then v, per parameter)
// Checkpoints and model files (nets/policies/model_file.h) store parameters this one way, in PyTorch's
// shapes, as each module registered them (Module::FileShape): a weight [out, in], a bias or a
// LayerNorm gain [out] (core keeps them 1 x out in memory). Loading needs a module or optimiser of
// the same shape: every entry must be present with the parameter's shape, else the error names it
// and nothing is loaded.
#pragma once

#include <string>
#include <vector>

#include "core/module.h"
#include "core/optim.h"
#include "core/safetensors.h"

namespace sdnav::core {

void save_state_dict(const Module& module, TensorFile& file, const std::string& prefix);
void load_state_dict(Module& module, const TensorFile& file, const std::string& prefix);

void save_state_dict(const Optimizer& optimizer, TensorFile& file, const std::string& prefix);
void load_state_dict(Optimizer& optimizer, const TensorFile& file, const std::string& prefix);

}  // namespace sdnav::core
