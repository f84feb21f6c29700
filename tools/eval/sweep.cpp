// Generalisation sweeps: one evaluation per (policy, value).
#include "tools/eval/sweep.h"

#include <cmath>
#include <filesystem>
#include <utility>
#include <stdexcept>

#include "core/base/files.h"
#include "core/base/json_file.h"
#include "core/base/names.h"
#include "core/base/number_text.h"
#include "core/base/record_table.h"

namespace sdnav::tools {

namespace {

constexpr base::NameTable<SweepKind, 3> kSweepKindNames{
    {{"density", SweepKind::density}, {"area", SweepKind::area}, {"refresh", SweepKind::refresh}}};

}  // namespace

std::string_view to_string(SweepKind kind) { return base::name_of(kSweepKindNames, kind); }

SweepKind sweep_kind_from_string(std::string_view text) {
  if (const auto kind = base::mode_named(kSweepKindNames, text)) return *kind;
  throw std::runtime_error("sweep must be " + base::joined_names(kSweepKindNames, "|", "|") + ", got '" +
                           std::string(text) + "'");
}

std::string sweep_axis_label(SweepKind kind) {
  switch (kind) {
    case SweepKind::density: return "Obstacle density x_d";
    case SweepKind::area: return "Area factor x_a";
    case SweepKind::refresh: return "Refresh interval x_f (steps)";
  }
  return "?";
}

std::vector<double> default_sweep_values(SweepKind kind) {
  switch (kind) {
    case SweepKind::density: return {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
    case SweepKind::area: return {1, 2, 4, 6, 8};
    case SweepKind::refresh: return {10, 20, 30, 40, 50};
  }
  return {};
}

envs::EnvConfig apply_sweep_value(envs::EnvConfig base, SweepKind kind, double x) {
  switch (kind) {
    case SweepKind::density: base.density = x; break;
    case SweepKind::area: base.area_factor = x; break;
    case SweepKind::refresh:
      if (x < 1 || x != std::floor(x))
        throw std::runtime_error("refresh interval sweep values must be whole steps >= 1, got " + std::to_string(x));
      base.refresh_interval = static_cast<int>(x);
      break;
  }
  base.validate();
  return base;
}

SweepResult run_sweep(const std::vector<nets::Policy*>& policies, const envs::EnvConfig& base, const std::string& base_env,
                      SweepKind kind, const std::vector<double>& values, const EvalProtocol& protocol,
                      const MissionProgress& progress) {
  if (policies.empty()) throw std::runtime_error("a sweep needs at least one policy");
  if (values.empty()) throw std::runtime_error("a sweep needs at least one value");
  SweepResult out{kind, base_env, values, {}};
  const int per_eval = protocol.scenes * protocol.missions;
  const int total = per_eval * static_cast<int>(policies.size() * values.size());
  int done = 0;
  for (nets::Policy* policy : policies) {
    for (double x : values) {
      EvalProtocol p = protocol;
      p.trajectories_dir.clear();  // a sweep keeps numbers, not flights
      const MissionProgress inner = [&](int d, int) { if (progress) progress(done + d, total); };
      SweepEntry e{x, run_missions(*policy, apply_sweep_value(base, kind, x), p, inner)};
      e.result.env_name = base_env;
      done += per_eval;
      out.entries.push_back(std::move(e));
    }
  }
  return out;
}

nlohmann::json to_json(const SweepResult& sweep) {
  nlohmann::json entries = nlohmann::json::array();
  for (const SweepEntry& e : sweep.entries) entries.push_back({{"x", e.x}, {"result", to_json(e.result)}});
  return {{"sweep", std::string(to_string(sweep.kind))},
          {"base_env", sweep.base_env},
          {"values", sweep.values},
          {"entries", entries}};
}

SweepResult sweep_from_json(const nlohmann::json& j) {
  try {
    SweepResult s;
    s.kind = sweep_kind_from_string(j.at("sweep").get<std::string>());
    s.base_env = j.at("base_env").get<std::string>();
    s.values = j.at("values").get<std::vector<double>>();
    for (const auto& e : j.at("entries")) s.entries.push_back({e.at("x").get<double>(), eval_result_from_json(e.at("result"))});
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("sweep JSON: ") + e.what());
  }
}

namespace {

// The sweep CSV's columns (written for spreadsheets and plots, never read back), 17 digits each.
base::RecordTable<SweepEntry> make_csv_table() {
  using E = SweepEntry;
  const auto digits = [](std::string name, auto value) {
    return base::Column<E>{std::move(name), [value](const E& e) { return base::digits17_text(value(e.result.summary)); }, {}};
  };
  std::vector<base::Column<E>> columns = {
      {"series", [](const E& e) { return e.result.series; }, {}},
      {"policy", [](const E& e) { return e.result.policy.value("path", e.result.policy.value("name", e.result.series)); }, {}},
      {"x", [](const E& e) { return base::digits17_text(e.x); }, {}},
      {"missions", [](const E& e) { return std::to_string(e.result.summary.missions); }, {}}};
  for (const auto& proportion : {std::pair{"success", &EvalSummary::success}, {"collision", &EvalSummary::collision},
                                 {"stray", &EvalSummary::stray}}) {
    const std::string name = proportion.first;
    const auto rate = proportion.second;
    columns.push_back(digits(name, [rate](const EvalSummary& m) { return (m.*rate).rate; }));
    columns.push_back(digits(name + "_lo", [rate](const EvalSummary& m) { return (m.*rate).ci.lo; }));
    columns.push_back(digits(name + "_hi", [rate](const EvalSummary& m) { return (m.*rate).ci.hi; }));
  }
  columns.push_back(digits("mean_path_length", [](const EvalSummary& m) { return m.mean_path_length; }));
  // No interval without two successful flights: an empty cell.
  columns.push_back({"path_length_lo", [](const E& e) {
                       const auto& ci = e.result.summary.path_length_ci;
                       return ci ? base::digits17_text(ci->lo) : std::string();
                     }, {}});
  columns.push_back({"path_length_hi", [](const E& e) {
                       const auto& ci = e.result.summary.path_length_ci;
                       return ci ? base::digits17_text(ci->hi) : std::string();
                     }, {}});
  columns.push_back(digits("mean_straight_distance", [](const EvalSummary& m) { return m.mean_straight_distance; }));
  return base::RecordTable<SweepEntry>(std::move(columns));
}

}  // namespace

std::string sweep_csv(const SweepResult& sweep) {
  static const base::RecordTable<SweepEntry> table = make_csv_table();
  return table.text(sweep.entries);
}

void write_sweep_files(const std::string& json_path, const SweepResult& sweep) {
  base::write_file_atomic(json_path, to_json(sweep).dump(1) + "\n");
  base::write_file_atomic(std::filesystem::path(json_path).replace_extension(".csv").string(), sweep_csv(sweep));
}

SweepResult read_sweep_json(const std::string& path) {
  // Our own output, as large as the protocol made it (a result row per mission): no size limit.
  return base::read_json_file_as(path, sweep_from_json, {.max_bytes = SIZE_MAX, .max_values = SIZE_MAX});
}

}  // namespace sdnav::tools
