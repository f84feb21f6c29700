#include "tools/results/series.h"

#include <algorithm>
#include <array>
#include <tuple>

#include "core/base/names.h"
#include "nets/agent_config.h"
#include "nets/controller_registry.h"

namespace sdnav::tools {
namespace {

// Each algorithm's display name and colour (Tableau-10 without its red and green, which mark
// start and goal): one row per word of nets::kAlgorithmNames, in their order.
constexpr std::array<std::tuple<nets::Algorithm, std::string_view, std::uint32_t>, 4> kAlgorithmSeries{{
    {nets::Algorithm::sddpg, "SDDPG-NAV", 0x1F77B4},                  // blue
    {nets::Algorithm::ddpg, "DDPG", 0xFF7F0E},                        // orange
    {nets::Algorithm::td3, "TD3", 0x9467BD},                          // purple
    {nets::Algorithm::sddpg_twin, "SDDPG-NAV + twin critics", 0xE377C2},  // pink
}};
static_assert(kAlgorithmSeries.size() == nets::kAlgorithmNames.size(), "one series row per algorithm word");

std::vector<KnownSeries> make_known_series() {
  std::vector<KnownSeries> out;
  for (const auto& [algorithm, name, rgb] : kAlgorithmSeries)
    out.push_back({std::string(nets::to_string(algorithm)), std::string(name), rgb});
  for (const std::string& controller : nets::controller_names()) {
    const nets::Controller& c = *nets::find_controller(controller);
    out.push_back({c.name, c.display_name, c.colour});
  }
  return out;
}

}  // namespace

// Made on first use: after every controller a program registers at start-up.
const std::vector<KnownSeries>& known_series() {
  static const std::vector<KnownSeries> series = make_known_series();
  return series;
}

const KnownSeries* find_series(std::string_view key) {
  for (const KnownSeries& s : known_series())
    if (s.key == key) return &s;
  return nullptr;
}

std::string display_name(std::string_view key) {
  const KnownSeries* s = find_series(key);
  return s ? s->display_name : std::string(key);
}

std::vector<std::string> known_series_keys() {
  std::vector<std::string> keys;
  for (const KnownSeries& s : known_series()) keys.push_back(s.key);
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
