// JSON documents read strictly, for every JSON text the project reads: scene files, configs,
// evaluation and sweep results, model-file headers and metadata, checkpoint entries. nlohmann
// alone keeps the last of two equal keys without a word, nests as deep as the stack allows, and
// reads a file of any size into memory; here each of those is an error naming the problem, so an
// edited or damaged file is refused instead of half-read. The document is built in one pass over
// the text, in time linear in its size (nlohmann's parse callback, by contrast, walks the parent
// container at every closing brace: quadratic in an object of many entries).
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

// Why a text was refused, for callers that word some rules their own way (a safetensors header
// calls a duplicate key a "duplicate name").
class JsonError : public std::runtime_error {
 public:
  enum class Rule { syntax, duplicate_key, too_deep, too_many_values, too_large };
  JsonError(Rule rule, const std::string& message, std::string key = "")
      : std::runtime_error(message), rule_(rule), key_(std::move(key)) {}
  Rule rule() const { return rule_; }
  // The key that appears twice (Rule::duplicate_key), as written in the text.
  const std::string& key() const { return key_; }

 private:
  Rule rule_;
  std::string key_;
};

// Throws JsonError with the reason alone ("key \"goal\" appears twice in one object", "nests
// deeper than 16 levels", "holds more than N values", nlohmann's syntax message), for the caller
// to prefix with the file.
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
