#include "tools/results/series.h"

#include <algorithm>
#include <array>
#include <utility>

namespace sdnav::tools {
namespace {

constexpr std::array<std::pair<std::string_view, std::string_view>, 7> kKnownSeries{{{"sddpg", "SDDPG-NAV"},
                                                                                   {"ddpg", "DDPG"},
                                                                                   {"td3", "TD3"},
                                                                                   {"sddpg-twin", "SDDPG-NAV + twin critics"},
                                                                                   {"straight", "Straight"},
                                                                                   {"apf", "APF"},
                                                                                   {"wallfollow", "Wall-follower"}}};

}  // namespace

std::string display_name(std::string_view key) {
  for (const auto& [known, name] : kKnownSeries)
    if (known == key) return std::string(name);
  return std::string(key);
}

const std::vector<std::string>& known_series_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& [known, name] : kKnownSeries) k.emplace_back(known);
    return k;
  }();
  return keys;
}

std::vector<std::string> canonical_order(const std::vector<std::string>& keys) {
  std::vector<std::string> out;
  for (const auto& known : known_series_keys())
    if (std::find(keys.begin(), keys.end(), known) != keys.end()) out.push_back(known);
  for (const auto& k : keys)
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  return out;
}

std::string series_of(const std::string& name) {
  const auto at = name.rfind("_seed");
  return at == std::string::npos ? name : name.substr(0, at);
}

}  // namespace sdnav::tools
