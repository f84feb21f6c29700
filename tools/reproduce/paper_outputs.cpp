// The paper's figures and tables from a reproduce folder.
#include "tools/reproduce/paper_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "core/base/files.h"
#include "core/base/number_text.h"
#include "envs/scene_io.h"
#include "tools/reproduce/flights.h"
#include "tools/reproduce/layout.h"
#include "tools/plot/palette.h"

namespace sdnav::tools {

namespace fs = std::filesystem;

MetricPoint metric_point(const EvalSummary& s) {
  MetricPoint p;
  p.success = s.success;
  p.collision = s.collision;
  p.stray = s.stray;
  p.path_length = s.mean_path_length;
  p.path_length_ci = s.path_length_ci;
  return p;
}

namespace {

IndexEntry skipped(const std::string& caption, const std::string& why) { return {caption, "", why}; }

IndexEntry fig5(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  const std::string caption = "Fig. 5: training convergence (episode reward, mean +/- std over seeds)";
  const auto curves = load_training_curves(root);
  std::vector<plot::SeedCurves> algos;
  std::vector<std::string> keys;
  for (const auto& [k, runs] : curves) keys.push_back(k);
  for (const auto& k : canonical_order(keys)) {
    std::vector<std::vector<double>> runs;
    for (const auto& r : curves.at(k))
      if (!r.empty()) runs.push_back(r);
    if (!runs.empty()) algos.push_back({k, runs});
  }
  if (algos.empty()) return skipped(caption, "no runs/<algo>/seed_*/episodes.csv");
  const int window = std::max(1, o.smoothing_window);
  plot::save_png(plot::convergence_chart("Fig. 5: training convergence", algos, window), out / "figures/fig5_convergence.png",
                 o.render);
  return {caption, "figures/fig5_convergence.png", "smoothed by a " + std::to_string(window) + "-episode moving average"};
}

IndexEntry fig6(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  const std::string caption = "Fig. 6: the three algorithms in one ENV-I task (top view, projected 3-D view)";
  const auto flights = load_flights(root, "ENV-I", true);
  if (flights.empty()) return skipped(caption, "no ENV-I trajectories of seed 0");
  plot::PanelGrid g{"Fig. 6: trajectories in one ENV-I task", 1, 2, {}, true};
  g.panels.push_back(top_view("(a) top view", flights));
  plot::ObliqueView v;
  v.title = "(b) projected 3-D view";
  v.scene = scene_view(flights.front().scene);
  for (const Flight& f : flights) v.paths.push_back(path_view(f.series, f.rows, f.rows.size()));
  g.panels.push_back(v);
  plot::save_png(g, out / "figures/fig6_trajectories.png", o.render);
  return {caption, "figures/fig6_trajectories.png", "scene 0, mission 0 of the ENV-I evaluation, seed-0 models"};
}

IndexEntry fig8(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  const std::string caption = "Fig. 8: flights in ENV-I..IV (every policy, one task per world)";
  plot::PanelGrid g{"Fig. 8: trajectories in ENV-I..IV", 2, 2, {}, true};
  for (const auto& env : kPaperEnvironments) {
    const auto flights = load_flights(root, env, false);
    if (!flights.empty()) g.panels.push_back(top_view(env, flights));
  }
  if (g.panels.empty()) return skipped(caption, "no trajectories");
  plot::save_png(g, out / "figures/fig8_environments.png", o.render);
  return {caption, "figures/fig8_environments.png", "scene 0, mission 0 of each world's evaluation"};
}

// The obstacle sets a flight met: the first, and one per refresh before it ended.
size_t sets_met(const Flight& f) { return f.rows.empty() ? 1 : plot::set_in_force(f.scene, f.rows.back().step) + 1; }

// Fig. 11's task: of the recorded missions, the first in which the first learned algorithm's flight
// met three obstacle sets (two refreshes, as the paper's panels show), else the one where it met the
// most. Chosen by one flight, so the others are not picked for how they fared.
struct DynamicTask {
  int mission = -1;
  size_t sets = 0;
  std::string chosen_by;  // the series whose flight chose the mission
};

DynamicTask dynamic_task(const fs::path& root) {
  DynamicTask t;
  for (const auto& name : flight_names(true)) {
    for (int m = 0; m < kDynamicFlightMissions && t.sets < 3; ++m) {
      const auto f = load_flight(root, kDynamicFlights, name, m);
      if (!f) break;
      if (sets_met(*f) > t.sets) t = {m, sets_met(*f), f->series};
    }
    if (t.mission >= 0) break;
  }
  return t;
}

IndexEntry fig11(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  const std::string caption = "Fig. 11: one task in a dynamic scene, four moments per algorithm";
  const DynamicTask task = dynamic_task(root);
  if (task.mission < 0) return skipped(caption, "no trajectories/" + kDynamicFlights + "/*");
  std::vector<Flight> flights;
  for (const auto& name : flight_names(true))
    if (auto f = load_flight(root, kDynamicFlights, name, task.mission)) flights.push_back(std::move(*f));
  const std::string xf = std::to_string(kDynamicFlightRefresh);
  plot::PanelGrid g{"Fig. 11: obstacles re-drawn every " + xf + " steps (ENV-I, x_f = " + xf + ")",
                    static_cast<int>(flights.size()), 4, {}, true};
  for (const Flight& f : flights) {
    const size_t last = f.rows.empty() ? 0 : f.rows.size() - 1;
    for (int k = 0; k < 4; ++k) {
      const size_t row = static_cast<size_t>(std::lround(k * static_cast<double>(last) / 3.0));
      const int step = f.rows.empty() ? 0 : f.rows[row].step;
      plot::TopView v;
      v.title = display_name(f.series) + ", t = " + std::to_string(step) + " steps";
      v.scene = scene_view(f.scene, plot::set_in_force(f.scene, step));
      v.paths.push_back(path_view(f.series, f.rows, row));
      g.panels.push_back(v);
    }
  }
  plot::save_png(g, out / "figures/fig11_dynamic.png", o.render);
  const std::string why = task.sets >= 3 ? "the first in which " + display_name(task.chosen_by) + " met 3 obstacle sets"
                                         : "the one in which " + display_name(task.chosen_by) + " met the most obstacle sets (" +
                                               std::to_string(task.sets) + ")";
  return {caption, "figures/fig11_dynamic.png",
          "seed-0 models, scene 0 mission " + std::to_string(task.mission) + " of " + std::to_string(kDynamicFlightMissions) +
              " (" + why + "); each row its own flight, so its own re-drawn obstacles, shown as in force at each moment"};
}

IndexEntry fig7(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  const std::string caption = "Fig. 7: success, collision, stray rate and path length in the training world (ENV-I)";
  const auto results = load_env_results(root, "ENV-I");
  if (results.empty()) return skipped(caption, "no eval/ENV-I/*.json");
  plot::save_png(plot::metric_bars("Fig. 7: metrics in the training world", {"ENV-I"}, metrics_over({results})),
                 out / "figures/fig7_metrics.png", o.render);
  return {caption, "figures/fig7_metrics.png", "learned algorithms pool the missions of all seeds; Wilson 95 % intervals"};
}

void write_table(const fs::path& out, const std::string& stem, const std::string& md, const std::string& csv) {
  base::write_file_atomic((out / ("tables/" + stem + ".md")).string(), md);
  base::write_file_atomic((out / ("tables/" + stem + ".csv")).string(), csv);
}

// Table III from the eval results under `results` (a reproduce folder, or its best/ for the best-kept
// models), written as tables/<stem>.md and .csv.
std::vector<IndexEntry> table3(const fs::path& results, const fs::path& out, const std::string& stem,
                               const std::string& caption) {
  std::vector<std::string> labels;
  std::vector<std::map<std::string, std::vector<EvalResult>>> blocks;
  for (const auto& env : kPaperEnvironments) {
    auto r = load_env_results(results, env);
    if (!r.empty()) labels.push_back(env), blocks.push_back(std::move(r));
  }
  if (blocks.empty()) return {skipped(caption, "no eval/ENV-*/*.json")};
  const tables::ComparisonTable t = tables::metric_table("Environment", labels, metrics_over(blocks));
  write_table(out, stem, tables::markdown_metric_rows(t), tables::csv_metric_rows(t));
  return {{caption + " (Markdown)", "tables/" + stem + ".md", ""}, {caption + " (CSV)", "tables/" + stem + ".csv", ""}};
}

// The blocks of a sweep, one per x value, series present at every x.
std::vector<std::map<std::string, std::vector<EvalResult>>> sweep_blocks(const fs::path& root, SweepKind kind,
                                                                         std::vector<double>& xs) {
  const auto sweep = load_sweep(root, kind);
  xs.clear();
  for (const auto& [series, points] : sweep)
    for (const auto& [x, _] : points)
      if (std::find(xs.begin(), xs.end(), x) == xs.end()) xs.push_back(x);
  std::sort(xs.begin(), xs.end());
  std::vector<std::map<std::string, std::vector<EvalResult>>> blocks(xs.size());
  for (const auto& [series, points] : sweep)
    for (const auto& [x, results] : points)
      blocks[std::find(xs.begin(), xs.end(), x) - xs.begin()][series] = results;
  return blocks;
}

IndexEntry sweep_figure(const fs::path& root, const fs::path& out, const OutputOptions& o, SweepKind kind,
                        const std::string& figure, const std::string& stem) {
  const std::string caption = figure + ": four metrics vs " + sweep_axis_label(kind);
  std::vector<double> xs;
  const auto blocks = sweep_blocks(root, kind, xs);
  if (blocks.empty()) return skipped(caption, "no sweeps/" + std::string(to_string(kind)) + "/*.json");
  const std::string file = "figures/" + stem + ".png";
  plot::save_png(plot::metric_lines(figure + ": generalisation to " + std::string(to_string(kind)), sweep_axis_label(kind), xs,
                                    metrics_over(blocks)),
                 out / file, o.render);
  return {caption, file, "base world ENV-I; bands are Wilson 95 % intervals"};
}

std::vector<IndexEntry> table4(const fs::path& root, const fs::path& out) {
  const std::string caption = "Table IV: dynamic scenes (refresh interval x_f)";
  std::vector<double> xs;
  const auto blocks = sweep_blocks(root, SweepKind::refresh, xs);
  if (blocks.empty()) return {skipped(caption, "no sweeps/refresh/*.json")};
  std::vector<std::string> labels;
  for (double x : xs) labels.push_back(base::short_text(x));
  const tables::ComparisonTable t = tables::metric_table("Refresh interval", labels, metrics_over(blocks));
  write_table(out, "table4", tables::markdown_metric_columns(t), tables::csv_metric_columns(t));
  return {{caption + " (Markdown)", "tables/table4.md", ""}, {caption + " (CSV)", "tables/table4.csv", ""}};
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

// One pooled point per series and block; only series present in every block.
std::vector<AlgorithmMetrics> metrics_over(const std::vector<std::map<std::string, std::vector<EvalResult>>>& blocks) {
  std::vector<std::string> keys;
  for (const auto& [k, _] : blocks.front()) {
    bool everywhere = true;
    for (const auto& b : blocks) everywhere = everywhere && b.count(k);
    if (everywhere) keys.push_back(k);
  }
  std::vector<AlgorithmMetrics> out;
  for (const auto& k : canonical_order(keys)) {
    AlgorithmMetrics a{k, {}};
    for (const auto& b : blocks) a.points.push_back(metric_point(pooled_summary(b.at(k))));
    out.push_back(std::move(a));
  }
  return out;
}

std::string seed_table_markdown(const fs::path& root) {
  std::string md =
      "| Environment | Algorithm | Seeds | Success rate mean +/- std (%) | IQM (%) | IQM 95 % CI (bootstrap) |\n"
      "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& env : kPaperEnvironments) {
    const auto results = load_env_results(root, env);
    for (const auto& algo : kLearnedAlgorithms) {
      if (!results.count(algo)) continue;
      std::vector<double> rates;
      for (const auto& r : results.at(algo)) rates.push_back(r.summary.success.rate);
      const SeedSummary s = summarize_seeds(rates);
      md += "| " + env + " | " + display_name(algo) + " | " + std::to_string(s.n) + " | " +
            fmt("%.1f +/- %.1f", 100 * s.mean, 100 * s.std) + " | " + fmt("%.1f", 100 * s.iqm) + " | " +
            fmt("[%.1f, %.1f]", 100 * s.iqm_ci.lo, 100 * s.iqm_ci.hi) + " |\n";
    }
  }
  return md;
}

std::vector<IndexEntry> write_paper_outputs(const fs::path& root, const fs::path& out, const OutputOptions& o) {
  fs::create_directories(out / "figures");
  fs::create_directories(out / "tables");
  std::vector<IndexEntry> e;
  e.push_back(fig5(root, out, o));
  e.push_back(fig6(root, out, o));
  e.push_back(fig7(root, out, o));
  e.push_back(fig8(root, out, o));
  e.push_back(sweep_figure(root, out, o, SweepKind::density, "Fig. 9", "fig9_density"));
  e.push_back(sweep_figure(root, out, o, SweepKind::area, "Fig. 10", "fig10_area"));
  e.push_back(fig11(root, out, o));
  for (auto& t : table3(root, out, "table3", "Table III: the four worlds (final models)")) e.push_back(t);
  for (auto& t : table4(root, out)) e.push_back(t);
  base::write_file_atomic((out / "tables/seeds.md").string(), seed_table_markdown(root));
  e.push_back({"Success rate across training seeds (mean +/- std, IQM with bootstrap 95 % CI)", "tables/seeds.md", ""});
  return e;
}

std::string validation_table_markdown(const fs::path& root) {
  std::string md =
      "| Algorithm | Seeds | Best validation success, mean (%) | Episode of the best, median [min, max] | "
      "Last validation success, mean (%) |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& [algo, seeds] : load_validations(root)) {
    std::vector<double> best, last, episode;
    for (const auto& rows : seeds) {
      if (rows.empty()) continue;
      // The first best, as the trainer keeps it (a later tie does not replace it).
      const auto kept = std::max_element(rows.begin(), rows.end(),
                                         [](const auto& a, const auto& b) { return a.success < b.success; });
      best.push_back(kept->success), episode.push_back(kept->episode), last.push_back(rows.back().success);
    }
    if (best.empty()) continue;
    const auto mean = [](const std::vector<double>& xs) { return std::accumulate(xs.begin(), xs.end(), 0.0) / xs.size(); };
    std::vector<double> sorted = episode;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
    md += "| " + display_name(algo) + " | " + std::to_string(n) + " | " + fmt("%.1f", 100 * mean(best)) + " | " +
          fmt("%g [%g, %g]", median, sorted.front(), sorted.back()) + " | " + fmt("%.1f", 100 * mean(last)) + " |\n";
  }
  return md;
}

std::vector<IndexEntry> write_best_model_outputs(const fs::path& root, const fs::path& out) {
  const fs::path best = best_models_root(root);
  // Whether there is anything to draw, without reading the results twice: one result file is enough.
  const auto has_result = [&](const std::string& env) {
    const fs::path dir = eval_path(best, env, "any").parent_path();
    if (!fs::is_directory(dir)) return false;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") return true;
    return false;
  };
  if (std::none_of(kPaperEnvironments.begin(), kPaperEnvironments.end(), has_result)) return {};
  fs::create_directories(out / "tables");
  std::vector<IndexEntry> e =
      table3(best, out, "table3_best", "Table III of the best-kept models (each run's best validation, best.safetensors)");
  base::write_file_atomic((out / "tables/seeds_best.md").string(), seed_table_markdown(best));
  e.push_back({"Success rate of the best-kept models across training seeds", "tables/seeds_best.md", ""});
  base::write_file_atomic((out / "tables/validation.md").string(), validation_table_markdown(root));
  e.push_back({"Validation during training: the best and the last validation of each run", "tables/validation.md",
               "the greedy saved actor on the validation seed's missions in the training world (validation.csv)"});
  return e;
}

void write_index(const fs::path& out, const std::vector<IndexEntry>& entries, const std::string& preamble) {
  std::string md = preamble;
  for (const IndexEntry& e : entries) {
    if (e.file.empty()) {
      md += "- " + e.caption + ": not drawn (" + e.note + ")\n\n";
    } else if (fs::path(e.file).extension() == ".png") {
      md += "## " + e.caption + "\n\n![" + e.caption + "](" + e.file + ")\n\n" + (e.note.empty() ? "" : e.note + "\n\n");
    } else {
      md += "- [" + e.caption + "](" + e.file + ")" + (e.note.empty() ? "" : ": " + e.note) + "\n\n";
    }
  }
  base::write_file_atomic((out / "README.md").string(), md);
}

}  // namespace sdnav::tools
