// libFuzzer target over the whole model loader: container rules, then nets::model_from_tensor_file
// (metadata keys, the network spec, tensors against the architecture), then one forward pass of
// whatever was accepted. Refusing with core::FormatError is the only allowed failure.
#include <cstdint>
#include <string_view>

#include "core/no_grad.h"
#include "core/safetensors.h"
#include "core/tensor.h"
#include "envs/env_config.h"
#include "nets/policies/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sdnav;
  try {
    const core::TensorFile file = core::parse_safetensors(std::string_view(reinterpret_cast<const char*>(data), size));
    const nets::LoadedModel model = nets::model_from_tensor_file(file);
    core::NoGradGuard no_grad;
    std::vector<core::Tensor> inputs;
    for (const auto& [name, width] : model.network->spec().inputs) {
      inputs.emplace_back(core::Matrix::Constant(2, width, 0.5f));
    }
    const core::Tensor out = model.network->forward(inputs);
    if (out.cols() != model.network->spec().output_size() || out.rows() != 2) __builtin_trap();
  } catch (const core::FormatError&) {
  }
  return 0;
}
