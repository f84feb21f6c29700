// One list of a config's settings drives its JSON, its strict reading and its range checks.
//
// A config lists its settings once, in the order of its file, in a generic lambda
//   const auto visit_settings = [](auto& c, auto& v) { ... };
// that calls, for every key,
//   v(key, field)             a flag, a word or a list: its type is the whole rule
//   v(key, field, range)      a number (or a list of numbers) that must lie in `range`
//   v(key, field, names)      one of a few words, held as an enum (a base::NameTable)
//   v.section(key, body)      a nested object; body(v') visits its settings
// The three visitors below (and the helpers at the end, which run them) make that list the config's
// to_json, from_json and the range half of validate(), so a new setting is one line there (its
// rules between settings, if any, are written out in validate() after the ranges). A flag that
// overrides a setting names the same range
// (tools/cli/flags.h), so the config file, the command line and `--help` say the same words.
//
// A value out of range is refused as "config key <section>.<key> must be <range>, got <value>",
// the value written as the shortest text that reads back to it (a whole number as such).
#pragma once

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/base/names.h"
#include "core/base/setting_range.h"
#include "core/base/settings_reader.h"

namespace sdnav::base {

// A setting's value as the range error quotes it: "-3", "0.30000000000000004", "1000000", "nan".
template <class Number>
std::string setting_value_text(Number v) {
  if constexpr (std::is_integral_v<Number>) {
    return std::to_string(v);
  } else {
    if (std::isnan(v)) return "nan";
    char buf[64];
    const auto end = std::to_chars(buf, buf + sizeof buf, static_cast<double>(v)).ptr;
    return std::string(buf, end);
  }
}

// to_json: every setting under its key, a mode as its word.
class SettingsWriter {
 public:
  nlohmann::json take() { return std::move(out_); }

  template <class T>
  void operator()(const char* key, const T& field) {
    out_[key] = field;
  }
  template <class T>
  void operator()(const char* key, const T& field, const SettingRange&) {
    out_[key] = field;
  }
  template <class Mode, std::size_t N>
  void operator()(const char* key, const Mode& field, const NameTable<Mode, N>& names) {
    out_[key] = std::string(name_of(names, field));
  }
  template <class Body>
  void section(const char* key, Body&& body) {
    SettingsWriter inner;
    body(inner);
    out_[key] = inner.take();
  }

 private:
  nlohmann::json out_ = nlohmann::json::object();
};

// from_json: each key present overrides its field, strictly (core/base/settings_reader.h); an
// unknown key is refused by finish(). `section` is the object's dotted path ("agent").
class SettingsLoader {
 public:
  SettingsLoader(const nlohmann::json& object, std::string section) : in_(object, section), section_(std::move(section)) {}

  template <class T>
  void operator()(const char* key, T& field) {
    in_.read(key, field);
  }
  template <class T>
  void operator()(const char* key, T& field, const SettingRange&) {
    in_.read(key, field);
  }
  template <class Mode, std::size_t N>
  void operator()(const char* key, Mode& field, const NameTable<Mode, N>& names) {
    in_.read_choice(key, field, names);
  }
  template <class Body>
  void section(const char* key, Body&& body) {
    SettingsLoader inner(in_.child(key), section_ + "." + key);
    body(inner);
    inner.finish();
  }
  void finish() const { in_.finish(); }

 private:
  SettingsReader in_;
  std::string section_;
};

// validate(): every number against its range. `section` is the dotted path of the settings.
class SettingsRangeCheck {
 public:
  explicit SettingsRangeCheck(std::string section) : section_(std::move(section)) {}

  template <class T>
  void operator()(const char*, const T&) {}  // its type is its rule, and reading enforced it
  template <class T>
  void operator()(const char* key, const T& field, const SettingRange& range) {
    if constexpr (settings_detail::is_list<T>::value) {
      for (const auto& element : field) check(key, element, range);
    } else {
      check(key, field, range);
    }
  }
  template <class Mode, std::size_t N>
  void operator()(const char*, const Mode&, const NameTable<Mode, N>&) {}
  template <class Body>
  void section(const char* key, Body&& body) {
    SettingsRangeCheck inner(section_ + "." + key);
    body(inner);
  }

 private:
  template <class Number>
  void check(const char* key, Number value, const SettingRange& range) const {
    if (!range.contains(static_cast<double>(value)))
      throw std::runtime_error(range.violation("config key " + section_ + "." + key, setting_value_text(value)));
  }

  std::string section_;
};

// The three uses of a config's list of settings `visit` (a generic lambda (config, visitor)).
template <class Config, class Visit>
nlohmann::json settings_to_json(const Config& config, Visit&& visit) {
  SettingsWriter writer;
  visit(config, writer);
  return writer.take();
}
// Keys present in `object` override `config`'s fields; an unknown key or a wrong type throws.
template <class Config, class Visit>
void load_settings(const nlohmann::json& object, const std::string& section, Config& config, Visit&& visit) {
  SettingsLoader loader(object, section);
  visit(config, loader);
  loader.finish();
}
template <class Config, class Visit>
void check_setting_ranges(const std::string& section, const Config& config, Visit&& visit) {
  SettingsRangeCheck check(section);
  visit(config, check);
}

}  // namespace sdnav::base
