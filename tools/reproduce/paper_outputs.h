// Every figure and table of the paper from a reproduce folder (tools/reproduce/layout.h), plus the
// index DIR/README.md that links them. A figure whose inputs are missing is skipped and listed as
// such in the index, so a partial folder still draws what it can.
//   fig5_convergence.png   Fig. 5  episode reward vs episode, mean +/- std over seeds
//   fig6_trajectories.png  Fig. 6  the three algorithms' flights in one ENV-I task: top + 3-D view
//   fig7_metrics.png       Fig. 7  four metrics in the training world (ENV-I), baselines included
//   fig8_environments.png  Fig. 8  flights in ENV-I..IV
//   fig9_density.png       Fig. 9  four metrics vs obstacle density
//   fig10_area.png         Fig. 10 four metrics vs area factor
//   fig11_dynamic.png      Fig. 11 four snapshots of a dynamic (ENV-IV) flight
//   table3.md|csv          Table III (environments), table4.md|csv Table IV (refresh intervals)
//   seeds.md               per learned algorithm and environment: success rate across seeds
// and, when the folder holds best/eval/ (a budget that validates), write_best_model_outputs:
//   table3_best.md|csv     Table III of each run's best-kept model (best.safetensors)
//   seeds_best.md          their success rate across seeds
//   validation.md          per algorithm: the best and the last validation success, the best's episode
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "envs/scene.h"
#include "envs/trajectory.h"
#include "tools/eval/missions.h"
#include "tools/plot/figure.h"
#include "tools/plot/flight_view.h"
#include "tools/plot/paper_figures.h"
#include "tools/plot/scene.h"
#include "tools/results/metrics.h"
#include "tools/tables/tables.h"

namespace sdnav::tools {

struct IndexEntry {
  std::string caption;
  std::string file;  // relative to the output folder; empty: skipped
  std::string note;  // why it was skipped, or what it shows
};

struct OutputOptions {
  plot::RenderOptions render;
  int smoothing_window = 20;  // episodes, Fig. 5
};

// Draws everything the folder `root` allows into `out` (figures/ and tables/ under it).
std::vector<IndexEntry> write_paper_outputs(const std::filesystem::path& root, const std::filesystem::path& out,
                                            const OutputOptions& options = {});

// The best-kept models' tables into `out` (tables/ under it); none when `root` holds no best/eval/.
std::vector<IndexEntry> write_best_model_outputs(const std::filesystem::path& root, const std::filesystem::path& out);

// out/README.md: one line per entry, figures embedded, tables linked. `preamble` goes first.
void write_index(const std::filesystem::path& out, const std::vector<IndexEntry>& entries, const std::string& preamble);

// --- the conversions, exposed for tests ---
MetricPoint metric_point(const EvalSummary& summary);
using plot::path_view;  // tools/plot/flight_view.h
using plot::scene_view;
// One pooled point per series and block (a world, a sweep's x); only series present in every block.
std::vector<AlgorithmMetrics> metrics_over(const std::vector<std::map<std::string, std::vector<EvalResult>>>& blocks);
// The seed table (mean +/- std, IQM [bootstrap 95 %]) of success rates per env and algorithm.
std::string seed_table_markdown(const std::filesystem::path& root);
// Per algorithm of root/runs: the mean best and last validation success, the best's episodes.
std::string validation_table_markdown(const std::filesystem::path& root);

}  // namespace sdnav::tools
