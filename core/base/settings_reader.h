// Reads one JSON object of settings strictly, for every config of the project (the world's, the
// agent's, the run's, the baselines'): a present key must have exactly the right type (nlohmann
// alone would read 2.5 as 2, -1 as 2^64 - 1, true as 1, and a list of 13 angles as 12), and a key
// that nobody asked for is an error, so a misspelt setting is never silently ignored.
//
// Every message has one shape, naming the key by its dotted path:
//   config key <section>.<key> must be <rule>, got <value>
//   unknown config key <section>.<key>
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/names.h"

namespace sdnav::base {

// A value outside its allowed range: "config key <key> must be <rule>, got <value>".
[[noreturn]] inline void setting_error(std::string_view key, std::string_view rule, std::string_view value) {
  throw std::runtime_error("config key " + std::string(key) + " must be " + std::string(rule) + ", got " +
                           std::string(value));
}
inline void require_setting(bool ok, std::string_view key, std::string_view rule, std::string_view value) {
  if (!ok) setting_error(key, rule, value);
}

// The words naming a setting's two or more allowed texts: "\"shaped\" or \"sparse\"".
template <class Mode, std::size_t N>
std::string choice_rule(const NameTable<Mode, N>& names) {
  return joined_names(names, ", ", " or ", "\"");
}

namespace settings_detail {

template <class T> struct is_list : std::false_type {};
template <class U> struct is_list<std::vector<U>> : std::true_type {};
template <class U, std::size_t N> struct is_list<std::array<U, N>> : std::true_type {};

// What a value of type T must be, as a noun phrase, for one value or for the elements of a list.
template <class T>
std::string kind(bool plural) {
  if constexpr (std::is_same_v<T, bool>) return plural ? "true or false values" : "true or false";
  else if constexpr (std::is_integral_v<T>)
    return std::string(plural ? "whole numbers" : "a whole number") + (std::is_unsigned_v<T> ? " >= 0" : "");
  else if constexpr (std::is_floating_point_v<T>) return plural ? "numbers" : "a number";
  else if constexpr (std::is_same_v<T, std::string>) return plural ? "strings" : "a string";
  else static_assert(!sizeof(T), "no strict reading for this setting type");
}

// Converts `v` into `out`; on a mismatch returns what the value must be and leaves `out` alone.
template <class T>
std::optional<std::string> convert(const nlohmann::json& v, T& out) {
  if constexpr (is_list<T>::value) {
    using U = typename T::value_type;
    T list{};
    constexpr bool fixed = !std::is_same_v<T, std::vector<U>>;
    std::string rule = "a list of ";
    if constexpr (fixed) rule.append(std::to_string(std::tuple_size_v<T>)).append(" ");
    rule.append(kind<U>(true));
    if (!v.is_array()) return rule;
    if constexpr (fixed) {
      if (v.size() != list.size()) return rule;
    } else {
      list.resize(v.size());
    }
    for (std::size_t i = 0; i < list.size(); ++i)
      if (convert(v[i], list[i])) return rule;
    out = std::move(list);
    return std::nullopt;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) return kind<T>(false);
    out = v.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!v.is_number_integer()) return kind<T>(false);  // also false for 2.0: a fraction was meant
    using Limits = std::numeric_limits<T>;
    const bool negative = !v.is_number_unsigned() && v.get<int64_t>() < 0;
    if (std::is_unsigned_v<T> && negative) return kind<T>(false);
    const bool fits = negative ? v.get<int64_t>() >= int64_t(Limits::lowest())
                               : v.get<uint64_t>() <= uint64_t(Limits::max());
    if (!fits)
      return "a whole number in [" + std::to_string(Limits::lowest()) + ", " + std::to_string(Limits::max()) + "]";
    out = v.get<T>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) return kind<T>(false);
    out = v.get<T>();
  } else {
    if (!v.is_string()) return kind<T>(false);
    out = v.get<std::string>();
  }
  return std::nullopt;
}

}  // namespace settings_detail

class SettingsReader {
 public:
  // `section`: the dotted path of `object` in its file ("agent", "agent.ou", "env").
  SettingsReader(const nlohmann::json& object, std::string section) : object_(object), section_(std::move(section)) {
    if (!object_.is_object()) setting_error(section_, "a JSON object", object_.dump());
  }

  // Leaves `value` alone when the key is absent.
  template <class T>
  void read(const std::string& key, T& value) {
    const nlohmann::json* v = find(key);
    if (!v) return;
    if (const auto rule = settings_detail::convert(*v, value)) setting_error(path(key), *rule, v->dump());
  }

  // A setting that is one of a few words, read into its enum: `names` lists every word with its value.
  template <class Mode, std::size_t N>
  void read_choice(const std::string& key, Mode& value, const NameTable<Mode, N>& names) {
    const nlohmann::json* v = find(key);
    if (!v) return;
    if (v->is_string())
      for (const auto& [name, mode] : names)
        if (v->get<std::string>() == name) {
          value = mode;
          return;
        }
    setting_error(path(key), choice_rule(names), v->dump());
  }

  // The sub-object under `key`, for nested settings (empty object when absent).
  const nlohmann::json& child(const std::string& key) {
    static const nlohmann::json empty = nlohmann::json::object();
    const nlohmann::json* v = find(key);
    return v ? *v : empty;
  }

  // Throws on the first key that no read() or child() asked for.
  void finish() const {
    for (const auto& [key, value] : object_.items())
      if (!known_.count(key)) throw std::runtime_error("unknown config key " + path(key));
  }

 private:
  const nlohmann::json* find(const std::string& key) {
    known_.insert(key);
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  std::string path(const std::string& key) const { return section_ + "." + key; }

  const nlohmann::json& object_;
  std::string section_;
  std::set<std::string> known_;
};

}  // namespace sdnav::base
