#include "core/safetensors.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/base/files.h"
#include "core/base/json_file.h"

namespace sdnav::core {

// The buffer is copied to and from floats with memcpy: that is little-endian only on a
// little-endian machine, which is every target this project builds for.
static_assert(std::endian::native == std::endian::little,
              "safetensors.cpp assumes a little-endian host");

namespace {

using nlohmann::json;

constexpr std::string_view kMetadataKey = "__metadata__";
constexpr uint64_t kF32Bytes = 4;
// Root object -> tensor entry -> shape array: nothing legitimate nests deeper, and refusing
// deeper input early keeps a hostile header from costing stack or time.
constexpr int kMaxHeaderDepth = 3;
// Values (numbers, strings, lists, objects) of a header: a tensor's entry holds 8, so this admits
// a quarter of a million tensors (a model has a few dozen) while bounding what a hostile header of
// tiny values may make the parser allocate (~50 bytes a value).
constexpr size_t kMaxHeaderValues = 2'000'000;

[[noreturn]] void fail(const std::string& message) { throw FormatError(message); }

std::string named(std::string_view s) {
  // Names come from untrusted files: show at most 64 bytes so one error stays one line.
  std::string shown(s.substr(0, 64));
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  }
  return "'" + shown + (s.size() > 64 ? "...'" : "'");
}

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string out = "[";
  for (size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
  return out + "]";
}

std::string hex64(uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

uint64_t read_u64_le(const char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

void append_u64_le(std::string& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// Offset of the first byte that breaks UTF-8 (overlong forms, surrogates and code points past
// U+10FFFF included), or npos.
size_t first_invalid_utf8(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    size_t len = 0;
    uint32_t cp = 0, min = 0;
    if (b < 0x80) { ++i; continue; }
    if ((b & 0xe0) == 0xc0) { len = 2; cp = b & 0x1f; min = 0x80; }
    else if ((b & 0xf0) == 0xe0) { len = 3; cp = b & 0x0f; min = 0x800; }
    else if ((b & 0xf8) == 0xf0) { len = 4; cp = b & 0x07; min = 0x10000; }
    else return i;
    if (s.size() - i < len) return i;
    for (size_t k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c & 0xc0) != 0x80) return i;
      cp = (cp << 6) | (c & 0x3f);
    }
    if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return i;
    i += len;
  }
  return std::string_view::npos;
}

// The project's strict reader (core/base/json_file.h): one pass, linear in the header's size,
// refusing a name twice and over-deep nesting, with the container's own words for both.
json parse_header_json(std::string_view header) {
  if (header.empty() || header.front() != '{') {
    fail(header.empty() ? std::string("header is not JSON starting with '{': header is empty")
                        : "header is not JSON starting with '{': first byte is 0x" +
                              hex64(static_cast<unsigned char>(header.front())).substr(14));
  }
  if (const size_t bad = first_invalid_utf8(header); bad != std::string_view::npos) {
    fail("header is not valid UTF-8: bad byte at header offset " + std::to_string(bad));
  }
  try {
    return base::parse_json_strict(header, {.max_bytes = kMaxHeaderBytes, .max_depth = kMaxHeaderDepth,
                                            .max_values = kMaxHeaderValues});
  } catch (const base::JsonError& e) {
    switch (e.rule()) {
      case base::JsonError::Rule::duplicate_key: fail("duplicate name " + named(e.key()) + " in header");
      case base::JsonError::Rule::too_deep: fail("header nests deeper than " + std::to_string(kMaxHeaderDepth) + " levels");
      default: fail(std::string("header is not valid JSON: ") + e.what());
    }
  }
}

std::map<std::string, std::string> parse_metadata(const json& root) {
  const auto it = root.find(kMetadataKey);
  if (it == root.end()) fail("metadata missing: header has no \"__metadata__\" entry");
  if (!it->is_object()) {
    fail(std::string("metadata malformed: \"__metadata__\" must be an object, got ") + it->type_name());
  }
  std::map<std::string, std::string> metadata;
  for (const auto& [key, value] : it->items()) {
    if (!value.is_string()) {
      fail("metadata malformed: value of " + named(key) + " must be a string, got " + value.type_name());
    }
    metadata.emplace(key, value.get<std::string>());
  }
  return metadata;
}

// Every dtype of the safetensors specification. Named but not F32 is "unsupported"; anything
// else is "unknown" (a typo or a corrupted byte, not a file from a newer writer).
void check_dtype(const std::string& tensor, const json& dtype) {
  static const std::set<std::string> known = {
      "BOOL", "U8",  "I8",  "F8_E5M2", "F8_E4M3", "F8_E8M0", "I16", "U16", "F16",
      "BF16", "I32", "U32", "F32",     "F64",     "I64",     "U64", "F4",  "F6_E2M3",
      "F6_E3M2", "C64"};
  if (!dtype.is_string()) fail("tensor " + named(tensor) + ": dtype must be a string, got " + dtype.type_name());
  const auto& name = dtype.get_ref<const std::string&>();
  if (name == "F32") return;
  if (known.count(name)) fail("unsupported dtype " + named(name) + " of tensor " + named(tensor) + " (only F32 is read)");
  fail("unknown dtype " + named(name) + " of tensor " + named(tensor));
}

// A JSON integer in [0, INT64_MAX]; `what` names the field for the message.
int64_t non_negative_integer(const std::string& tensor, const std::string& what, const json& v) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      fail("tensor " + named(tensor) + ": " + what + " " + std::to_string(u) + " overflows int64");
    }
    return static_cast<int64_t>(u);
  }
  if (v.is_number_integer()) {
    const auto s = v.get<int64_t>();
    if (s < 0) fail("tensor " + named(tensor) + ": negative " + what + " " + std::to_string(s));
    return s;
  }
  fail("tensor " + named(tensor) + ": " + what + " must be an integer, got " + v.dump());
}

// numel with every product checked: a shape whose byte size does not fit in int64 is refused
// before anything is allocated for it.
int64_t checked_numel(const std::string& tensor, const std::vector<int64_t>& shape) {
  int64_t numel = 1;
  for (const int64_t d : shape) {
    if (d < 0) fail("tensor " + named(tensor) + ": negative dimension " + std::to_string(d) + " in shape " + shape_text(shape));
    if (d != 0 && numel > std::numeric_limits<int64_t>::max() / static_cast<int64_t>(kF32Bytes) / d) {
      fail("tensor " + named(tensor) + ": shape " + shape_text(shape) + " overflows (byte size exceeds int64)");
    }
    numel *= d;
  }
  return numel;
}

struct Entry {
  std::string name;
  std::vector<int64_t> shape;
  uint64_t begin = 0;
  uint64_t end = 0;
};

Entry parse_entry(const std::string& name, const json& info) {
  if (name.empty()) fail("empty tensor name in header");
  if (!info.is_object()) fail("tensor " + named(name) + ": entry must be an object, got " + info.type_name());
  for (const auto& [field, value] : info.items()) {
    if (field != "dtype" && field != "shape" && field != "data_offsets") {
      fail("tensor " + named(name) + ": unknown field " + named(field));
    }
  }
  for (const char* field : {"dtype", "shape", "data_offsets"}) {
    if (!info.contains(field)) fail("tensor " + named(name) + ": missing field '" + field + "'");
  }
  check_dtype(name, info["dtype"]);
  Entry entry{name, {}, 0, 0};
  const json& shape = info["shape"];
  if (!shape.is_array()) fail("tensor " + named(name) + ": shape must be an array, got " + shape.type_name());
  for (const json& d : shape) entry.shape.push_back(non_negative_integer(name, "dimension", d));
  const int64_t numel = checked_numel(name, entry.shape);
  const json& offsets = info["data_offsets"];
  if (!offsets.is_array() || offsets.size() != 2) {
    fail("tensor " + named(name) + ": data_offsets must be [begin, end], got " + offsets.dump().substr(0, 64));
  }
  entry.begin = static_cast<uint64_t>(non_negative_integer(name, "data offset", offsets[0]));
  entry.end = static_cast<uint64_t>(non_negative_integer(name, "data offset", offsets[1]));
  if (entry.begin > entry.end) {
    fail("offsets unsorted: tensor " + named(name) + " has data_offsets [" + std::to_string(entry.begin) +
         ", " + std::to_string(entry.end) + "] with begin > end");
  }
  const uint64_t needed = static_cast<uint64_t>(numel) * kF32Bytes;
  if (entry.end - entry.begin != needed) {
    fail("span mismatch: tensor " + named(name) + " spans " + std::to_string(entry.end - entry.begin) +
         " bytes but shape " + shape_text(entry.shape) + " of F32 needs " + std::to_string(needed));
  }
  return entry;
}

// The spans, sorted by offset, must tile [0, buffer_size) exactly: no hole, no overlap.
void check_tiling(std::vector<Entry>& entries, uint64_t buffer_size) {
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  uint64_t cursor = 0;
  std::string previous = "(start of buffer)";
  for (const Entry& e : entries) {
    if (e.begin > cursor) {
      fail("hole in buffer: bytes [" + std::to_string(cursor) + ", " + std::to_string(e.begin) +
           ") before tensor " + named(e.name) + " belong to no tensor");
    }
    if (e.begin < cursor) {
      fail("overlapping offsets: tensor " + named(e.name) + " begins at " + std::to_string(e.begin) +
           ", inside tensor " + named(previous) + " which ends at " + std::to_string(cursor));
    }
    cursor = e.end;
    previous = e.name;
  }
  if (cursor != buffer_size) {
    fail("offsets do not cover the buffer exactly: tensors end at byte " + std::to_string(cursor) +
         " but the buffer holds " + std::to_string(buffer_size) + " bytes");
  }
}

void verify_checksum(const std::map<std::string, std::string>& metadata, std::string_view buffer) {
  const auto it = metadata.find(std::string(kChecksumKey));
  if (it == metadata.end()) return;
  const std::string& value = it->second;
  const bool well_formed =
      value.size() == kChecksumPrefix.size() + 16 && value.compare(0, kChecksumPrefix.size(), kChecksumPrefix) == 0 &&
      std::all_of(value.begin() + kChecksumPrefix.size(), value.end(),
                  [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
  if (!well_formed) {
    fail("metadata malformed: " + std::string(kChecksumKey) + " must be \"fnv1a64:<16 lowercase hex digits>\", got " + named(value));
  }
  const std::string actual = std::string(kChecksumPrefix) + hex64(fnv1a64(buffer));
  if (actual != value) fail("checksum mismatch: metadata says " + value + ", data buffer hashes to " + actual);
}

void check_finite(const TensorRecord& t) {
  for (size_t i = 0; i < t.data.size(); ++i) {
    if (!std::isfinite(t.data[i])) {
      fail("non-finite value " + std::to_string(t.data[i]) + " at element " + std::to_string(i) +
           " of tensor " + named(t.name));
    }
  }
}

void check_record_for_writing(const TensorRecord& t, std::set<std::string>& seen,
                              const SafetensorsOptions& options) {
  if (t.name.empty()) fail("empty tensor name");
  if (t.name == kMetadataKey) fail("tensor name " + named(t.name) + " is reserved");
  if (!seen.insert(t.name).second) fail("duplicate name " + named(t.name));
  const int64_t numel = checked_numel(t.name, t.shape);
  if (static_cast<uint64_t>(numel) != t.data.size()) {
    fail("tensor " + named(t.name) + ": shape " + shape_text(t.shape) + " holds " + std::to_string(numel) +
         " values but data has " + std::to_string(t.data.size()));
  }
  if (!options.allow_non_finite) check_finite(t);
}

}  // namespace

int64_t TensorRecord::numel() const {
  int64_t n = 1;
  for (const int64_t d : shape) n *= d;
  return n;
}

const TensorRecord* TensorFile::find(const std::string& name) const {
  for (const TensorRecord& t : tensors) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const TensorRecord& TensorFile::at(const std::string& name) const {
  if (const TensorRecord* t = find(name)) return *t;
  fail("missing tensor " + named(name));
}

const std::string& TensorFile::meta(const std::string& key) const {
  const auto it = metadata.find(key);
  if (it == metadata.end()) fail("missing metadata key " + named(key));
  return it->second;
}

uint64_t fnv1a64(std::string_view bytes) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string serialize_safetensors(const TensorFile& file, const SafetensorsOptions& options) {
  std::set<std::string> seen;
  std::string buffer;
  json header = json::object();
  for (const TensorRecord& t : file.tensors) {
    check_record_for_writing(t, seen, options);
    const uint64_t begin = buffer.size();
    buffer.append(reinterpret_cast<const char*>(t.data.data()), t.data.size() * sizeof(float));
    header[t.name] = {{"dtype", "F32"}, {"shape", t.shape}, {"data_offsets", {begin, buffer.size()}}};
  }
  json metadata = json::object();
  for (const auto& [key, value] : file.metadata) metadata[key] = value;
  metadata[std::string(kChecksumKey)] = std::string(kChecksumPrefix) + hex64(fnv1a64(buffer));
  header[std::string(kMetadataKey)] = std::move(metadata);
  std::string text;
  try {
    text = header.dump();
  } catch (const json::exception& e) {
    fail(std::string("cannot write header (names and metadata must be UTF-8): ") + e.what());
  }
  // Pad with spaces (valid JSON whitespace) so the buffer starts 8-byte aligned, as the
  // reference writer does; readers may then map the floats in place.
  text.append((8 - text.size() % 8) % 8, ' ');
  std::string out;
  out.reserve(8 + text.size() + buffer.size());
  append_u64_le(out, text.size());
  out += text;
  out += buffer;
  return out;
}

TensorFile parse_safetensors(std::string_view bytes, const SafetensorsOptions& options) {
  if (bytes.size() < 8) fail("file shorter than 8 bytes: " + std::to_string(bytes.size()) + " bytes");
  const uint64_t header_size = read_u64_le(bytes.data());
  if (header_size > kMaxHeaderBytes) {
    fail("header length " + std::to_string(header_size) + " exceeds the 100 MB limit");
  }
  if (header_size > bytes.size() - 8) {
    fail("header length " + std::to_string(header_size) + " runs past the end of the file (" +
         std::to_string(bytes.size()) + " bytes)");
  }
  const std::string_view buffer = bytes.substr(8 + header_size);
  const json root = parse_header_json(bytes.substr(8, header_size));

  TensorFile file;
  file.metadata = parse_metadata(root);
  std::vector<Entry> entries;
  entries.reserve(root.size());
  for (const auto& [name, info] : root.items()) {
    if (name != kMetadataKey) entries.push_back(parse_entry(name, info));
  }
  check_tiling(entries, buffer.size());
  verify_checksum(file.metadata, buffer);

  file.tensors.reserve(entries.size());
  for (Entry& e : entries) {
    TensorRecord t{std::move(e.name), std::move(e.shape), {}};
    t.data.resize((e.end - e.begin) / kF32Bytes);
    if (!t.data.empty()) std::memcpy(t.data.data(), buffer.data() + e.begin, e.end - e.begin);
    if (!options.allow_non_finite) check_finite(t);
    file.tensors.push_back(std::move(t));
  }
  return file;
}

void write_safetensors_atomic(const std::string& path, const TensorFile& file, const SafetensorsOptions& options) {
  base::write_file_atomic(path, serialize_safetensors(file, options));
}

TensorFile read_safetensors(const std::string& path, const SafetensorsOptions& options) {
  const std::string bytes = base::read_file_bytes(path);
  try {
    return parse_safetensors(bytes, options);
  } catch (const FormatError& e) {
    throw FormatError(path + ": " + e.what());
  }
}

}  // namespace sdnav::core
