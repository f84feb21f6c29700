#include "core/state_reader.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/base/json_file.h"

namespace sdnav::core {

void StateReader::refuse(const std::string& key, const std::string& rule) const {
  const std::string& text = this->text(key);
  throw std::runtime_error("checkpoint entry '" + prefix_ + key + "' must be " + rule + ", got '" +
                           text.substr(0, 40) + (text.size() > 40 ? "...'" : "'"));
}

template <class Int>
void StateReader::read_count(const std::string& key, Int& value) const {
  const std::string& t = text(key);
  Int parsed{};
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), parsed);
  if (t.empty() || error != std::errc() || end != t.data() + t.size() || parsed < 0)
    refuse(key, "a whole number in [0, " + std::to_string(std::numeric_limits<Int>::max()) + "]");
  value = parsed;
}

void StateReader::read(const std::string& key, int64_t& value) const { read_count(key, value); }
void StateReader::read(const std::string& key, int& value) const { read_count(key, value); }

nlohmann::json StateReader::json(const std::string& key) const {
  try {
    return base::parse_json_strict(text(key));
  } catch (const base::JsonError& e) {
    refuse(key, std::string("JSON (") + e.what() + ")");
  }
}

void StateReader::read(const std::string& key, double& value) const {
  nlohmann::json j;
  try {
    j = base::parse_json_strict(text(key));
  } catch (const base::JsonError&) {
    refuse(key, "a finite number");
  }
  if (!j.is_number() || !std::isfinite(j.get<double>())) refuse(key, "a finite number");
  value = j.get<double>();
}

void StateReader::read(const std::string& key, std::vector<double>& value) const {
  const std::string rule = "a JSON list of finite numbers";
  nlohmann::json j;
  try {
    j = base::parse_json_strict(text(key));
  } catch (const base::JsonError&) {
    refuse(key, rule);
  }
  if (!j.is_array()) refuse(key, rule);
  std::vector<double> list;
  list.reserve(j.size());
  for (const nlohmann::json& v : j) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) refuse(key, rule);
    list.push_back(v.get<double>());
  }
  value = std::move(list);
}

}  // namespace sdnav::core
