// The allowed values of one numeric setting, stated once where the config lists its settings
// (core/base/settings.h). The config's validate() checks a value with it, and the command line
// checks the flag that overrides the setting with the same range, refuses a bad value with the
// same words and lists the range in `sdnav <command> --help` (tools/cli/flags.h).
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "core/base/number_text.h"

namespace sdnav::base {

struct SettingRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;  // open: the bound itself is not allowed
  bool whole = false;                       // whole numbers only
  std::string_view unit;                    // after the bounds: "m", "m/step", "per m"
  std::string_view note;                    // what a special value means, e.g. "0 = static"
  std::string_view words;                   // the whole rule, when a bound has a name: "in [0, pi] rad"

  // This range with one field changed; defined before the modifiers below use it, since clang
  // cannot evaluate a member template in a constant expression before its definition.
  template <class T>
  constexpr SettingRange with(T SettingRange::*field, T value) const {
    SettingRange r = *this;
    r.*field = value;
    return r;
  }

  // Any finite number: the default.
  static constexpr SettingRange finite() { return {}; }
  static constexpr SettingRange exactly(double v) { return bounded(v, false, v, false); }
  static constexpr SettingRange at_least(double lo) { return bounded(lo, false, kNone, false); }
  static constexpr SettingRange above(double lo) { return bounded(lo, true, kNone, false); }
  static constexpr SettingRange closed(double lo, double hi) { return bounded(lo, false, hi, false); }
  static constexpr SettingRange left_open(double lo, double hi) { return bounded(lo, true, hi, false); }  // (lo, hi]
  constexpr SettingRange whole_numbers() const { return with(&SettingRange::whole, true); }
  constexpr SettingRange in_units(std::string_view what) const { return with(&SettingRange::unit, what); }
  constexpr SettingRange noting(std::string_view what) const { return with(&SettingRange::note, what); }
  // The rule in words of its own, for a bound better read by its name than by its digits.
  constexpr SettingRange spelled(std::string_view rule) const { return with(&SettingRange::words, rule); }

  bool contains(double v) const {
    if (!std::isfinite(v) || (whole && v != std::floor(v))) return false;
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }

  // "in [0, 1]", "> 0 m", "a whole number >= 0 (0 = static)", "12", "finite".
  std::string text() const {
    if (!words.empty()) return std::string(words);
    // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "literal" + std::string here.
    std::string s = whole ? "a whole number " : "";
    if (min == max) {
      s += short_text(min);
    } else if (std::isfinite(max)) {
      s.append("in ").append(min_open ? "(" : "[").append(short_text(min));
      s.append(", ").append(short_text(max)).append(max_open ? ")" : "]");
    } else if (std::isfinite(min)) {
      s.append(min_open ? "> " : ">= ").append(short_text(min));
    } else {
      s += "finite";
    }
    if (!unit.empty()) s.append(" ").append(unit);
    if (!note.empty()) s.append(" (").append(note).append(")");
    return s;
  }

  // One wording for a config key and for the flag that overrides it:
  // "<name> must be <text()>, got <value>".
  std::string violation(std::string_view name, std::string_view value) const {
    return std::string(name) + " must be " + text() + ", got " + std::string(value);
  }

  static constexpr double kNone = std::numeric_limits<double>::infinity();
  static constexpr SettingRange bounded(double lo, bool lo_open, double hi, bool hi_open) {
    SettingRange r;
    r.min = lo;
    r.min_open = lo_open;
    r.max = hi;
    r.max_open = hi_open;
    return r;
  }
};

// Every seed (of a training run, an evaluation, a world) is an unsigned 64-bit number.
inline constexpr SettingRange kSeedRange = SettingRange::at_least(0).whole_numbers();

}  // namespace sdnav::base
