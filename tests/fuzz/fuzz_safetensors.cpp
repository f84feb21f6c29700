// libFuzzer target over core::parse_safetensors (built by tests/fuzz/CMakeLists.txt with clang,
// -fsanitize=fuzzer,address,undefined). Any input may be rejected with FormatError; anything else
// — a crash, a sanitizer report, another exception type, or an accepted file that does not
// survive a write/read round trip unchanged — is a finding.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "core/safetensors.h"

namespace {

using sdnav::core::FormatError;
using sdnav::core::SafetensorsOptions;
using sdnav::core::TensorFile;

bool same(const TensorFile& a, const TensorFile& b) {
  if (a.metadata != b.metadata || a.tensors.size() != b.tensors.size()) return false;
  for (size_t i = 0; i < a.tensors.size(); ++i) {
    const auto& x = a.tensors[i];
    const auto& y = b.tensors[i];
    if (x.name != y.name || x.shape != y.shape || x.data.size() != y.data.size()) return false;
    if (!x.data.empty() && std::memcmp(x.data.data(), y.data.data(), x.data.size() * sizeof(float)) != 0) return false;
  }
  return true;
}

// Accepted files must round-trip bit for bit (the rewrite adds or refreshes the checksum entry,
// so compare after one rewrite).
void check_round_trip(const TensorFile& parsed, const SafetensorsOptions& options) {
  const TensorFile once = sdnav::core::parse_safetensors(sdnav::core::serialize_safetensors(parsed, options), options);
  const TensorFile twice = sdnav::core::parse_safetensors(sdnav::core::serialize_safetensors(once, options), options);
  if (!same(once, twice)) std::abort();
  for (const auto& t : parsed.tensors) {
    const auto* u = once.find(t.name);
    if (u == nullptr || u->shape != t.shape ||
        (!t.data.empty() && std::memcmp(u->data.data(), t.data.data(), t.data.size() * sizeof(float)) != 0)) {
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (const bool lenient : {false, true}) {
    SafetensorsOptions options;
    options.allow_non_finite = lenient;
    try {
      check_round_trip(sdnav::core::parse_safetensors(bytes, options), options);
    } catch (const FormatError&) {
      // The documented way to refuse a file.
    }
  }
  return 0;
}
