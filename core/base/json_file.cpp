#include "core/base/json_file.h"

#include <utility>
#include <vector>

#include "core/base/files.h"

namespace sdnav::base {
namespace {

using nlohmann::json;
using Rule = JsonError::Rule;

// Builds the document from nlohmann's SAX events (one pass, no callback), refusing on the way
// what nlohmann's DOM parser would take silently (a key twice) or at great cost (deep nesting,
// millions of values). A key is inserted into the object being built, which finds a duplicate in
// the same map lookup; pointers into the document stay valid while it grows (std::map nodes; an array is
// appended to only while none of its elements is open).
class StrictBuilder : public nlohmann::json_sax<json> {
 public:
  explicit StrictBuilder(const JsonLimits& limits) : limits_(limits) {}

  json take() { return std::move(root_); }

  bool null() override { return put(nullptr); }
  bool boolean(bool v) override { return put(v); }
  bool number_integer(number_integer_t v) override { return put(v); }
  bool number_unsigned(number_unsigned_t v) override { return put(v); }
  bool number_float(number_float_t v, const string_t&) override { return put(v); }
  bool string(string_t& v) override { return put(std::move(v)); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(static_cast<binary_t::container_type&>(v)))); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& key) override {
    open_.back().key = key;
    const auto [member, added] = open_.back().value->get_ref<json::object_t&>().emplace(std::move(key), nullptr);
    if (!added)
      throw JsonError(Rule::duplicate_key, "key \"" + where() + "\" appears twice in one object", member->first);
    slot_ = &member->second;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    throw JsonError(Rule::syntax, e.what());
  }

 private:
  struct Open {
    json* value;      // the object or array being filled
    std::string key;  // an object's key being read ("" for an array)
  };

  // Stores a value where the text puts it; returns where it went.
  template <class V>
  json* store(V&& v) {
    if (++values_ > limits_.max_values)
      throw JsonError(Rule::too_many_values, "holds more than " + std::to_string(limits_.max_values) +
                                                 " values (the limit is reached in " + where() + ")");
    if (open_.empty()) {
      root_ = json(std::forward<V>(v));
      return &root_;
    }
    json& parent = *open_.back().value;
    if (parent.is_array()) {
      parent.emplace_back(std::forward<V>(v));
      return &parent.back();
    }
    *slot_ = json(std::forward<V>(v));
    return slot_;
  }
  template <class V>
  bool put(V&& v) {
    store(std::forward<V>(v));
    return true;
  }
  bool open(json container) {
    json* at = store(std::move(container));
    if (static_cast<int>(open_.size()) >= limits_.max_depth)
      throw JsonError(Rule::too_deep, "nests deeper than " + std::to_string(limits_.max_depth) + " levels");
    open_.push_back({at, ""});
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }
  // The dotted path of keys down to the value being read, e.g. "obstacle_sets.obstacles.x".
  std::string where() const {
    std::string path;
    for (const Open& o : open_)
      if (!o.key.empty()) path += (path.empty() ? "" : ".") + o.key;
    return path.empty() ? "the top level" : path;
  }

  const JsonLimits& limits_;
  json root_;
  std::vector<Open> open_;
  json* slot_ = nullptr;  // the member the last key made, which the next value fills
  std::size_t values_ = 0;
};

}  // namespace

json parse_json_strict(std::string_view text, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw JsonError(Rule::too_large, std::to_string(text.size()) + " bytes, more than the " +
                                         std::to_string(limits.max_bytes) + " a JSON document may be");
  StrictBuilder builder(limits);
  json::sax_parse(text.begin(), text.end(), &builder);
  return builder.take();
}

json read_json_file(const std::string& path, const JsonLimits& limits) {
  const std::string text = read_file_bytes(path, limits.max_bytes);
  try {
    return parse_json_strict(text, limits);
  } catch (const JsonError& e) {
    throw std::runtime_error("'" + path + "' is not valid JSON: " + e.what());
  }
}

}  // namespace sdnav::base
