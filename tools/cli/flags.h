// The command line's conventions, one place for every sdnav command:
// - a numeric flag is either absent (std::optional: the default or the config's value stands) or a
//   value within the range of the setting it sets (base::SettingRange, the range the config's
//   validate() uses), checked while the command line is parsed, before any work starts;
// - `sdnav <command> --help` ends with the table of the command's numeric flags and their ranges;
// - a usage error (a bad flag value, flags that conflict, an unknown option) exits with status 2 and
//   one line; a runtime error (a bad file, a failed job) with status 1 (main.cpp, README "Exit status").
#pragma once

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

#include "core/base/number_text.h"
#include "core/base/setting_range.h"

namespace sdnav::cli {

inline constexpr int kExitRuntimeError = 1;
inline constexpr int kExitUsage = 2;

// Thrown by a command for a command line that cannot be right (flags that contradict each other or
// the file they name): main() prints it as one line and exits kExitUsage.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "" when `text` is a value of T within `range`, else "must be <range>, got <text>" (with the
// largest value of T when the number is too big for it).
template <class T>
std::string number_problem(const std::string& text, const base::SettingRange& range) {
  const std::string refused = "must be " + range.text() + ", got " + text.substr(0, 40);
  const char* end = text.data() + text.size();
  double x = 0;
  if (auto [p, ec] = std::from_chars(text.data(), end, x); ec != std::errc() || p != end || !std::isfinite(x))
    return refused;  // not a number, or beyond every double ("1e999")
  if constexpr (std::is_integral_v<T>) {
    T whole{};
    const auto [p, ec] = std::from_chars(text.data(), end, whole);
    if (ec == std::errc::result_out_of_range && x > 0)
      return refused + " (at most " + std::to_string(std::numeric_limits<T>::max()) + ")";
    if (ec != std::errc() || p != end) return refused;  // 2.5, 1e3, -1 for an unsigned setting
    x = static_cast<double>(whole);
  }
  return range.contains(x) ? "" : refused;
}

// Appends one row to the --help table of `cmd`'s numeric flags.
void add_range_row(CLI::App& cmd, const std::string& flag, const base::SettingRange& range, const std::string& absent);

// A flag that overrides a setting: absent leaves `value` empty (the setting as the config has it);
// given, it must lie in `range`. `setting` names what it overrides, for the --help table.
template <class T>
CLI::Option* add_number(CLI::App& cmd, const std::string& flag, std::optional<T>& value, const base::SettingRange& range,
                        const std::string& description, const std::string& setting) {
  if (range.whole != std::is_integral_v<T>) throw std::logic_error(flag + ": the range and the type disagree on whole numbers");
  add_range_row(cmd, flag, range, "absent: " + setting);
  return cmd.add_option(flag, value, description)
      ->check(CLI::Validator([range](std::string& text) { return number_problem<T>(text, range); }, ""));
}

// A flag with a default of its own (`value` as it is when the flag is added).
template <class T>
CLI::Option* add_number(CLI::App& cmd, const std::string& flag, T& value, const base::SettingRange& range,
                        const std::string& description) {
  if (range.whole != std::is_integral_v<T>) throw std::logic_error(flag + ": the range and the type disagree on whole numbers");
  add_range_row(cmd, flag, range, "default " + (range.whole ? std::to_string(value) : base::short_text(value)));
  return cmd.add_option(flag, value, description)
      ->check(CLI::Validator([range](std::string& text) { return number_problem<T>(text, range); }, ""));
}

// A validator whose refusal is the message of the exception `check` throws for a bad value, so a
// name is checked by the code that knows the names.
CLI::Validator checked_by(std::function<void(const std::string&)> check);
// Checks a world preset name (envs::kEnvPresets) with envs::EnvConfig::preset's own rule.
CLI::Validator env_preset_name();
// The preset names for --help: "ENV-I | ENV-II | ... | WALLS-DYNAMIC".
std::string env_preset_choices();
// The registered algorithms for --help: "sddpg | ddpg | td3 | sddpg-twin" (nets/agent/algorithm.h).
std::string algorithm_choices_text();
// Checks a non-learning controller's name (nets/controllers/controller_registry.h) with nets::make_baseline_policy's rule.
CLI::Validator baseline_policy_name();
// Checks a recipe's name (paper | sdnav-1 | ... | sdnav-6) with nets::recipe_from_string's rule.
CLI::Validator recipe_name();

}  // namespace sdnav::cli
