#include "tools/results/series.h"

#include <algorithm>
#include "nets/agent/algorithm.h"
#include "nets/controllers/controller_registry.h"

namespace sdnav::tools {
namespace {

std::vector<KnownSeries> make_known_series() {
  std::vector<KnownSeries> out;
  for (const std::string& algorithm : nets::algorithm_words()) {
    const nets::Algorithm& a = *nets::find_algorithm(algorithm);
    out.push_back({a.name, a.display_name, a.colour});
  }
  for (const std::string& controller : nets::controller_names()) {
    const nets::Controller& c = *nets::find_controller(controller);
    out.push_back({c.name, c.display_name, c.colour});
  }
  return out;
}

}  // namespace

// Made on first use: after every algorithm and controller a program registers at start-up.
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
  if (const KnownSeries* s = find_series(key)) return s->display_name;
  const auto plus = key.find('+');
  if (plus == std::string_view::npos) return std::string(key);
  std::string memory(key.substr(plus + 1));  // a model with a memory: "sddpg+local_map"
  std::replace(memory.begin(), memory.end(), '_', ' ');
  return display_name(key.substr(0, plus)) + " + " + memory;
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
