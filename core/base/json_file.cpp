#include "core/base/json_file.h"

#include <set>
#include <stdexcept>
#include <vector>

#include "core/base/files.h"

namespace sdnav::base {
namespace {

using nlohmann::json;

// A first pass over the text that builds nothing: it refuses what nlohmann's DOM parser would
// take silently (a key twice) or at great cost (deep nesting, millions of values), before that
// parser runs. (nlohmann's own parse callback cannot do this job: its end_object walks the whole
// parent container each time, quadratic in a list of a million objects.)
class StrictChecker : public nlohmann::json_sax<json> {
 public:
  explicit StrictChecker(const JsonLimits& limits) : limits_(limits) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    const bool ok = value();
    open();
    keys_.emplace_back();
    last_key_.emplace_back();
    return ok;
  }
  bool key(string_t& key) override {
    last_key_.back() = key;
    if (!keys_.back().insert(key).second) throw std::runtime_error("key \"" + where() + "\" appears twice in one object");
    return true;
  }
  bool end_object() override {
    keys_.pop_back();
    last_key_.pop_back();
    --depth_;
    return true;
  }
  bool start_array(std::size_t) override {
    const bool ok = value();
    open();
    return ok;
  }
  bool end_array() override {
    --depth_;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    throw std::runtime_error(e.what());
  }

 private:
  void open() {
    if (++depth_ > limits_.max_depth)
      throw std::runtime_error("nests deeper than " + std::to_string(limits_.max_depth) + " levels");
  }
  bool value() {
    if (++values_ > limits_.max_values)
      throw std::runtime_error("holds more than " + std::to_string(limits_.max_values) + " values (the limit is reached in " +
                               where() + ")");
    return true;
  }
  // The dotted path of keys down to the value being read, e.g. "obstacle_sets.obstacles.x".
  std::string where() const {
    std::string path;
    for (const std::string& k : last_key_)
      if (!k.empty()) path += (path.empty() ? "" : ".") + k;
    return path.empty() ? "the top level" : path;
  }

  const JsonLimits& limits_;
  std::vector<std::set<std::string>> keys_;  // one entry per open object: its keys so far
  std::vector<std::string> last_key_;        // one entry per open object: the key being read
  int depth_ = 0;
  std::size_t values_ = 0;
};

}  // namespace

json parse_json_strict(std::string_view text, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw std::runtime_error(std::to_string(text.size()) + " bytes, more than the " + std::to_string(limits.max_bytes) +
                             " a JSON document may be");
  StrictChecker checker(limits);
  json::sax_parse(text.begin(), text.end(), &checker);
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    throw std::runtime_error(e.what());
  }
}

json read_json_file(const std::string& path, const JsonLimits& limits) {
  const std::string text = read_file_bytes(path, limits.max_bytes);
  try {
    return parse_json_strict(text, limits);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("'" + path + "' is not valid JSON: " + e.what());
  }
}

}  // namespace sdnav::base
