// Reads one JSON object of settings strictly: a present key must have the right type, and a key
// that nobody asked for is an error (a misspelt setting must not be silently ignored).
#pragma once

#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace sdnav::nets {

class SettingsReader {
 public:
  SettingsReader(const nlohmann::json& object, std::string section) : object_(object), section_(std::move(section)) {
    if (!object_.is_object()) throw std::runtime_error(section_ + ": expected a JSON object, got " + object_.dump());
  }

  // Leaves `value` alone when the key is absent.
  template <class T>
  void read(const std::string& key, T& value) {
    known_.insert(key);
    auto it = object_.find(key);
    if (it == object_.end()) return;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      // nlohmann would truncate 2.5 to 2 and wrap -1 to 2^64 - 1 without a word.
      const bool negative = it->is_number_integer() && it->template get<int64_t>() < 0;
      if (it->is_number_float() || (std::is_unsigned_v<T> && negative))
        throw std::runtime_error("config key " + section_ + "." + key + " must be a whole number" +
                                 (std::is_unsigned_v<T> ? " >= 0" : "") + ", got " + it->dump());
      // ... and would wrap a number that does not fit T.
      using Limits = std::numeric_limits<T>;
      const bool fits = it->is_number_unsigned() ? it->template get<uint64_t>() <= uint64_t(Limits::max())
                        : !it->is_number_integer() || std::is_unsigned_v<T> ||
                              (it->template get<int64_t>() >= int64_t(Limits::lowest()) &&
                               it->template get<int64_t>() <= int64_t(Limits::max()));
      if (!fits)
        throw std::runtime_error("config key " + section_ + "." + key + " must be a whole number in [" +
                                 std::to_string(Limits::lowest()) + ", " + std::to_string(Limits::max()) + "], got " +
                                 it->dump());
    }
    try {
      value = it->template get<T>();
    } catch (const nlohmann::json::exception&) {
      throw std::runtime_error("config key " + section_ + "." + key + " has the wrong type: " + it->dump());
    }
  }

  // The sub-object under `key`, for nested settings (empty object when absent).
  const nlohmann::json& child(const std::string& key) {
    known_.insert(key);
    static const nlohmann::json empty = nlohmann::json::object();
    auto it = object_.find(key);
    return it == object_.end() ? empty : *it;
  }

  void finish() const {
    for (const auto& [key, value] : object_.items())
      if (!known_.count(key)) throw std::runtime_error("unknown config key " + section_ + "." + key);
  }

 private:
  const nlohmann::json& object_;
  std::string section_;
  std::set<std::string> known_;
};

// A value outside its allowed range: one message shape for every setting.
inline void require_setting(bool ok, const std::string& key, const std::string& rule, const std::string& value) {
  if (!ok) throw std::runtime_error("config key " + key + " = " + value + " is out of range: " + rule);
}

}  // namespace sdnav::nets
