// sdnav figures: every figure and table of the paper from a reproduce folder, with an index; or,
// with --flights, saved flights (as `sdnav eval --trajectories` writes them) as top views in one PNG.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/folder_lock.h"
#include "tools/cli/commands.h"
#include "tools/cli/flags.h"
#include "tools/plot/figure.h"
#include "tools/reproduce/flights.h"
#include "tools/reproduce/paper_outputs.h"
#include "tools/reproduce/wall_outputs.h"

namespace sdnav::cli {
namespace {

// Sizes for print go up to 4x; below 0.5 the text is unreadable.
constexpr base::SettingRange kScaleRange = base::SettingRange::closed(0.5, 4);
constexpr base::SettingRange kSmoothingRange = base::SettingRange::at_least(1).whole_numbers();

// The most flights one --flights figure draws (4 rows of 3).
constexpr std::size_t kMostFlights = 12;

struct FiguresArgs {
  std::string runs;
  std::string out;
  double scale = 1.0;
  int smoothing = 20;
  std::vector<std::string> flights;  // mission folders
  std::vector<std::string> labels;   // one panel title per flight
  std::string series = "uav";        // the palette key the paths are drawn in
  std::string title;
};

void draw_flights(const FiguresArgs& a) {
  if (a.flights.size() > kMostFlights)
    throw UsageError("--flights takes at most " + std::to_string(kMostFlights) + " folders, got " + std::to_string(a.flights.size()));
  if (!a.labels.empty() && a.labels.size() != a.flights.size())
    throw UsageError("--labels needs one label per --flights folder (" + std::to_string(a.flights.size()) + "), got " +
                     std::to_string(a.labels.size()));
  const int cols = static_cast<int>(std::min<std::size_t>(3, a.flights.size()));
  const int rows = static_cast<int>((a.flights.size() + cols - 1) / cols);
  tools::plot::PanelGrid g{a.title, rows, cols, {}, true};
  for (std::size_t i = 0; i < a.flights.size(); ++i) {
    const auto flight = tools::read_flight(a.flights[i], a.series);
    if (!flight) throw std::runtime_error("flight folder " + a.flights[i] + " lacks scene.json or trajectory.csv");
    g.panels.push_back(tools::top_view(a.labels.empty() ? a.flights[i] : a.labels[i], {*flight}));
  }
  tools::plot::RenderOptions o;
  o.scale = a.scale;
  tools::plot::save_png(g, a.out, o);
  std::printf("%s\n", a.out.c_str());
}

void run(const FiguresArgs& a) {
  if (!a.flights.empty()) return draw_flights(a);  // one PNG, written atomically: no folder to own
  if (a.runs.empty()) throw UsageError("sdnav figures needs --runs DIR (a reproduce folder) or --flights DIR...");
  std::filesystem::create_directories(a.out);
  const base::FolderLock owner(a.out, "figures");  // --runs is only read: no lock there
  tools::OutputOptions o;
  o.render.scale = a.scale;
  o.smoothing_window = a.smoothing;
  auto entries = tools::write_paper_outputs(a.runs, a.out, o);
  for (tools::IndexEntry& e : tools::write_best_model_outputs(a.runs, a.out)) entries.push_back(std::move(e));
  for (tools::IndexEntry& e : tools::write_wall_outputs(a.runs, a.out, o)) entries.push_back(std::move(e));
  tools::write_index(a.out, entries, "# Figures and tables\n\nDrawn by `sdnav figures --runs " + a.runs + "`.\n\n");
  for (const auto& e : entries)
    if (e.file.empty()) std::fprintf(stderr, "skipped: %s (%s)\n", e.caption.c_str(), e.note.c_str());
  std::printf("%s/README.md\n", a.out.c_str());
}

}  // namespace

void add_figures_command(CLI::App& app) {
  auto a = std::make_shared<FiguresArgs>();
  CLI::App* cmd = app.add_subcommand("figures", "Draw the paper's figures (PNG) and tables (Markdown, CSV) from a reproduce folder");
  CLI::Option* runs =
      cmd->add_option("--runs", a->runs, "folder with runs/, eval/, trajectories/, sweeps/ (as sdnav reproduce writes)");
  cmd->add_option("--out", a->out, "output folder (figures/, tables/, README.md); with --flights the PNG file")->required();
  CLI::Option* flights = cmd->add_option("--flights", a->flights,
                                         "instead of --runs: saved flights (folders with scene.json + trajectory.csv, as "
                                         "sdnav eval --trajectories writes) drawn as top views into --out FILE.png")
                             ->excludes(runs);
  cmd->add_option("--labels", a->labels, "with --flights: a title per flight (default: its folder)")->needs(flights);
  cmd->add_option("--series", a->series, "with --flights: the palette key of the paths, e.g. apf (default uav)")->needs(flights);
  cmd->add_option("--title", a->title, "with --flights: the figure's title")->needs(flights);
  add_number(*cmd, "--scale", a->scale, kScaleRange, "multiplies every size (2 or 3 for print)");
  add_number(*cmd, "--smoothing", a->smoothing, kSmoothingRange, "Fig. 5 moving-average window in episodes");
  cmd->callback([a] { run(*a); });
}

}  // namespace sdnav::cli
