// The series of the results: one key per policy (an algorithm's name as --algo names it, with
// "+<memory kind>" for a model with a memory, a controller's name as --policy does), its name in
// figures and tables, its colour, and the one order in which every figure, table and the
// reproduce index lists them: the registered algorithms (nets/agent/algorithm.h), then the
// registered controllers (nets/controllers/controller_registry.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sdnav::tools {

struct KnownSeries {
  std::string key;           // "sddpg", "apf", ...
  std::string display_name;  // "SDDPG-NAV", "APF", ...
  std::uint32_t rgb;         // 0xRRGGBB (tools/plot/palette.h draws it)
};

// Every known series in canonical order.
const std::vector<KnownSeries>& known_series();
// The entry of `key`, or nullptr.
const KnownSeries* find_series(std::string_view key);

// "SDDPG-NAV", "TD3", "SDDPG-NAV + local map" (sddpg+local_map), ...; an unknown key is its own name.
std::string display_name(std::string_view key);

// The known keys in their canonical order.
std::vector<std::string> known_series_keys();

// Known keys first in canonical order, then the others as given.
std::vector<std::string> canonical_order(const std::vector<std::string>& keys);

// The series of a run or baseline name: "sddpg_seed3" -> "sddpg".
std::string series_of(const std::string& name);

}  // namespace sdnav::tools
