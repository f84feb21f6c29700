// The safetensors container: named F32 tensors plus a string->string metadata map in one file.
//
// Layout (https://github.com/huggingface/safetensors): an 8-byte little-endian header length N,
// N bytes of UTF-8 JSON `{name: {"dtype", "shape", "data_offsets"}, "__metadata__": {...}}`, then
// one contiguous little-endian buffer that the tensors' [begin, end) offsets tile exactly.
// Files must stay readable by numpy alone (docs/model-format.md), so this layer adds nothing but
// one metadata entry: a checksum of the data buffer.
//
// This file knows nothing of networks; nets/policies/model_file.h gives the metadata its meaning.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sdnav::core {

// A file that breaks one of the container's rules. The message names the rule and the value.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TensorRecord {
  std::string name;
  std::vector<int64_t> shape;  // row-major; [] is a scalar with one element
  std::vector<float> data;     // numel(shape) values

  int64_t numel() const;
};

struct TensorFile {
  std::map<std::string, std::string> metadata;
  std::vector<TensorRecord> tensors;  // after parsing: in buffer (offset) order

  const TensorRecord* find(const std::string& name) const;   // nullptr when absent
  const TensorRecord& at(const std::string& name) const;     // FormatError "missing tensor"
  const std::string& meta(const std::string& key) const;     // FormatError "missing metadata key"
};

struct SafetensorsOptions {
  // NaN and infinities are rejected by default, on write and on read: a model file holding them is
  // a diverged run, and loading it would only move the failure somewhere harder to explain.
  // Debugging dumps of a diverged training may opt in.
  bool allow_non_finite = false;
};

// The metadata key of the integrity check, and its value's prefix: "fnv1a64:<16 hex digits>" over
// the data buffer (the bytes after the header). Written on every save, verified when present.
inline constexpr std::string_view kChecksumKey = "data_checksum";
inline constexpr std::string_view kChecksumPrefix = "fnv1a64:";
// The largest header accepted, as in the reference reader.
inline constexpr uint64_t kMaxHeaderBytes = 100'000'000;

uint64_t fnv1a64(std::string_view bytes);

// Bytes of a valid file. Sets the checksum entry; throws FormatError for a record the reader would
// reject (duplicate or empty name, shape/data mismatch, negative dimension, non-finite value).
std::string serialize_safetensors(const TensorFile& file, const SafetensorsOptions& options = {});

// Every rule of docs/model-format.md ("Validation"); throws FormatError naming the broken one.
// Never reads outside `bytes`, whatever they hold.
TensorFile parse_safetensors(std::string_view bytes, const SafetensorsOptions& options = {});

// Written with base::write_file_atomic (core/base/files.h): a crash leaves the old file or the new one.
void write_safetensors_atomic(const std::string& path, const TensorFile& file,
                              const SafetensorsOptions& options = {});
// Errors are prefixed with the path.
TensorFile read_safetensors(const std::string& path, const SafetensorsOptions& options = {});

}  // namespace sdnav::core
