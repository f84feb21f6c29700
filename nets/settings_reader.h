// Reads one JSON object of settings strictly: a present key must have the right type, and a key
// that nobody asked for is an error (a misspelt setting must not be silently ignored).
#pragma once

#include <set>
#include <stdexcept>
#include <string>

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
