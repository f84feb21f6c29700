#include "tools/reproduce/wall_outputs.h"

#include "core/base/files.h"
#include "tools/reproduce/flights.h"
#include "tools/reproduce/layout.h"

namespace sdnav::tools {

namespace fs = std::filesystem;

namespace {

std::vector<IndexEntry> wall_table(const fs::path& root, const fs::path& out) {
  std::vector<std::string> labels;
  std::vector<std::map<std::string, std::vector<EvalResult>>> blocks;
  for (const auto& env : kWallEnvironments) {
    auto r = load_env_results(root, env);
    if (!r.empty()) labels.push_back(env), blocks.push_back(std::move(r));
  }
  if (blocks.empty()) return {};
  const tables::ComparisonTable t = tables::metric_table("World", labels, metrics_over(blocks));
  base::write_file_atomic((out / "tables/walls.md").string(), tables::markdown_metric_rows(t));
  base::write_file_atomic((out / "tables/walls.csv").string(), tables::csv_metric_rows(t));
  const std::string caption = "The walls worlds (beyond the paper): every policy's rates and path length";
  return {{caption + " (Markdown)", "tables/walls.md",
           "the models trained in ENV-I, flown as they are, and those of --walls-models, trained in the walls worlds"},
          {caption + " (CSV)", "tables/walls.csv", ""}};
}

std::vector<IndexEntry> wall_figure(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  plot::PanelGrid g{"The walls worlds: one task each, every policy", 2, 2, {}, true};
  std::string shown;
  for (const auto& env : kWallEnvironments) {
    const int mission = shown_wall_mission(root, env);
    if (mission < 0) continue;
    const std::string title = env + ", mission " + std::to_string(mission);
    g.panels.push_back(top_view(title, load_flights(root, env, false, mission)));
    shown += (shown.empty() ? "" : ", ") + title;
  }
  if (g.panels.empty()) return {};
  const plot::TopView& first = std::get<plot::TopView>(g.panels.front());
  plot::ObliqueView view_3d;
  view_3d.title = first.title + ": projected 3-D view";
  view_3d.scene = first.scene;
  view_3d.paths = first.paths;
  view_3d.z_scale = 1.0;  // walls taller than the ceiling, exaggerated, would hide the flights behind them
  g.panels.push_back(view_3d);
  plot::save_png(g, out / "figures/walls_flights.png", o.render);
  return {{"The walls worlds: one task each, flown by every policy", "figures/walls_flights.png",
           "scene 0 of each walls world's evaluation (" + shown + "): of the first " + std::to_string(kWallFlightMissions) +
               " missions, the first in which apf did not arrive, chosen by apf's flight alone (its rate is in the "
               "table); the learned policies are the seed-0 models trained in ENV-I; a dynamic world is drawn with "
               "its first obstacle set"}};
}

}  // namespace

int shown_wall_mission(const fs::path& root, const std::string& env) {
  int recorded = -1;
  for (int m = 0; m < kWallFlightMissions; ++m) {
    const auto f = load_flight(root, env, "apf", m);
    if (!f) break;
    if (recorded < 0) recorded = 0;
    if (!f->rows.empty() && f->rows.back().event != envs::Outcome::success) return m;
  }
  return recorded;
}

std::vector<IndexEntry> write_wall_outputs(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  fs::create_directories(out / "figures");
  fs::create_directories(out / "tables");
  std::vector<IndexEntry> entries = wall_table(root, out);
  for (IndexEntry& e : wall_figure(root, out, o)) entries.push_back(std::move(e));
  return entries;
}

}  // namespace sdnav::tools
