// The series of the results: one key per policy ("sddpg", "ddpg", "td3" as --algo names them,
// "straight", "apf", "wallfollow" as --policy does), its name in figures and tables, and the one order in which
// every figure, table and the reproduce index lists them. Colours are tools/plot/palette.h's.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sdnav::tools {

// "SDDPG-NAV", "TD3", ...; an unknown key is its own name.
std::string display_name(std::string_view key);

// The known keys in their canonical order.
const std::vector<std::string>& known_series_keys();

// Known keys first in canonical order, then the others as given.
std::vector<std::string> canonical_order(const std::vector<std::string>& keys);

// The series of a run or baseline name: "sddpg_seed3" -> "sddpg".
std::string series_of(const std::string& name);

}  // namespace sdnav::tools
