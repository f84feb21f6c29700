// libFuzzer target over the settings reader, the way `sdnav train --config` and `eval --config`
// read a config file: the strict JSON reader, then nets::RunConfig::from_json, which reads every
// section (env, agent, train) with base::SettingsReader and validates the result. Refusing with
// std::runtime_error is the only allowed failure; an accepted config must survive a round trip.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "core/base/json_file.h"
#include "nets/training/run_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sdnav;
  nets::RunConfig config;
  try {
    config = nets::RunConfig::from_json(base::parse_json_strict(std::string_view(reinterpret_cast<const char*>(data), size)));
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (nets::RunConfig::from_json(config.to_json()).to_json() != config.to_json()) __builtin_trap();
  return 0;
}
