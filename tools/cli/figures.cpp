// sdnav figures: every figure and table of the paper from a reproduce folder, with an index.
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/base/folder_lock.h"
#include "tools/cli/commands.h"
#include "tools/cli/flags.h"
#include "tools/reproduce/paper_outputs.h"

namespace sdnav::cli {
namespace {

// Sizes for print go up to 4x; below 0.5 the text is unreadable.
constexpr base::SettingRange kScaleRange = base::SettingRange::closed(0.5, 4);
constexpr base::SettingRange kSmoothingRange = base::SettingRange::at_least(1).whole_numbers();

struct FiguresArgs {
  std::string runs;
  std::string out;
  double scale = 1.0;
  int smoothing = 20;
};

void run(const FiguresArgs& a) {
  std::filesystem::create_directories(a.out);
  const base::FolderLock owner(a.out, "figures");  // --runs is only read: no lock there
  tools::OutputOptions o;
  o.render.scale = a.scale;
  o.smoothing_window = a.smoothing;
  const auto entries = tools::write_paper_outputs(a.runs, a.out, o);
  tools::write_index(a.out, entries, "# Figures and tables\n\nDrawn by `sdnav figures --runs " + a.runs + "`.\n\n");
  for (const auto& e : entries)
    if (e.file.empty()) std::fprintf(stderr, "skipped: %s (%s)\n", e.caption.c_str(), e.note.c_str());
  std::printf("%s/README.md\n", a.out.c_str());
}

}  // namespace

void add_figures_command(CLI::App& app) {
  auto a = std::make_shared<FiguresArgs>();
  CLI::App* cmd = app.add_subcommand("figures", "Draw the paper's figures (PNG) and tables (Markdown, CSV) from a reproduce folder");
  cmd->add_option("--runs", a->runs, "folder with runs/, eval/, trajectories/, sweeps/ (as sdnav reproduce writes)")->required();
  cmd->add_option("--out", a->out, "output folder (figures/, tables/, README.md)")->required();
  add_number(*cmd, "--scale", a->scale, kScaleRange, "multiplies every size (2 or 3 for print)");
  add_number(*cmd, "--smoothing", a->smoothing, kSmoothingRange, "Fig. 5 moving-average window in episodes");
  cmd->callback([a] { run(*a); });
}

}  // namespace sdnav::cli
