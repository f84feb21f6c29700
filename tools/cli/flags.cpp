#include "tools/cli/flags.h"

#include <cstdio>

#include "envs/env_config.h"
#include "nets/agent/recipe.h"
#include "nets/controllers/controller_registry.h"
#include "nets/policies/policy.h"

namespace sdnav::cli {

void add_range_row(CLI::App& cmd, const std::string& flag, const base::SettingRange& range, const std::string& absent) {
  std::string table = cmd.get_footer();
  if (table.empty()) table = "Numeric flags and their ranges (a value outside its range: exit status 2, nothing done):";
  char row[256];
  std::snprintf(row, sizeof row, "\n  %-20s %-44s %s", flag.c_str(), range.text().c_str(), absent.c_str());
  cmd.footer(table + row);
}

CLI::Validator checked_by(std::function<void(const std::string&)> check) {
  return CLI::Validator(
      [check](std::string& text) {
        try {
          check(text);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      },
      "");
}

CLI::Validator env_preset_name() {
  return checked_by([](const std::string& name) { envs::EnvConfig::preset(name); });
}

std::string env_preset_choices() {
  std::string names;
  for (const std::string_view p : envs::kEnvPresets) names += (names.empty() ? "" : " | ") + std::string(p);
  return names;
}

std::string algorithm_choices_text() {
  std::string names;
  for (const std::string& a : nets::algorithm_words()) names += (names.empty() ? "" : " | ") + a;
  return names;
}

CLI::Validator baseline_policy_name() {
  return checked_by([](const std::string& name) { nets::make_baseline_policy(name, envs::EnvConfig::preset("ENV-I")); });
}

CLI::Validator recipe_name() {
  return checked_by([](const std::string& name) { nets::recipe_from_string(name); });
}

}  // namespace sdnav::cli
