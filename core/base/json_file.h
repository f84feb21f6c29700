// JSON documents read strictly, for every JSON file the project reads (scene files, configs,
// evaluation and sweep results). nlohmann alone keeps the last of two equal keys without a word,
// nests as deep as the stack allows, and reads a file of any size into memory; here each of those
// is an error naming the problem, so an edited or damaged file is refused instead of half-read.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sdnav::base {

struct JsonLimits {
  std::size_t max_bytes = std::size_t{64} << 20;  // a scene at its obstacle limit is ~40 MB
  int max_depth = 16;                              // our files nest 5 levels at most
  // Every number, string, list and object counts one: the parsed document takes ~50 bytes per value.
  std::size_t max_values = 8'000'000;               // the largest scene file a world makes holds ~4 M
};

// Throws std::runtime_error with the reason alone ("key \"goal\" appears twice in one object",
// "nests deeper than 16 levels", "holds more than N values", nlohmann's parse message), for the
// caller to prefix with the file.
nlohmann::json parse_json_strict(std::string_view text, const JsonLimits& limits = {});

// The file at `path`, parsed strictly: "'<path>' is not valid JSON: <reason>" on any failure,
// "'<path>' is N bytes, more than the M a JSON file may be" before reading a file too large.
nlohmann::json read_json_file(const std::string& path, const JsonLimits& limits = {});

// The file parsed strictly, then turned into a value by `convert` (a from_json); an error of the
// conversion is prefixed with the path, so every file's message names it.
template <class Convert>
auto read_json_file_as(const std::string& path, Convert convert, const JsonLimits& limits = {}) {
  const nlohmann::json j = read_json_file(path, limits);
  try {
    return convert(j);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace sdnav::base
