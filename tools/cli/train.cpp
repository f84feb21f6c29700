// sdnav train: one training run (Algorithm 1) into a run directory.
#include <algorithm>
#include <cstdio>
#include <string>

#include "core/base/progress_line.h"
#include "nets/training/trainer.h"
#include "tools/eval/missions.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_config_flags.h"

namespace sdnav::cli {
namespace {

struct TrainArgs {
  RunConfigFlags run;
  std::string out_dir;
  bool resume = false;
  bool overwrite = false;
  bool quiet = false;
};

// A line per this share of the run in a log file (base::ProgressLine), beside one every few seconds.
constexpr int kMilestonesPerRun = 20;

std::string progress_text(const nets::EpisodeRecord& r, const nets::TrainProgress& p) {
  char text[200];
  std::snprintf(text, sizeof text, "episode %d/%d  return %9.1f  mean100 %9.1f  success100 %5.1f%%  %7.0f steps/s  ETA %6.0f s",
                p.episodes_done, p.episodes_total, r.episode_return, p.mean_return_100, 100.0 * p.success_rate_100,
                p.steps_per_second, p.eta_seconds);
  return text;
}

// train.validate_every's missions: the evaluation protocol's flights, on the validation seed.
nets::ValidationScore validate(nets::Policy& policy, const nets::TrainSettings& t, const envs::EnvConfig& world) {
  tools::EvalProtocol protocol;
  protocol.scenes = t.validation_scenes;
  protocol.missions = t.validation_missions;
  protocol.seed = t.validation_seed;
  const tools::EvalSummary s = tools::run_missions(policy, world, protocol).summary;
  return {s.success.rate, s.collision.rate, s.stray.rate};
}

void run(const TrainArgs& args) {
  catch_stop_signals();  // before the first episode: a signal during start-up also stops cleanly
  const auto start = args.resume      ? nets::Trainer::Start::resume
                     : args.overwrite ? nets::Trainer::Start::overwrite
                                      : nets::Trainer::Start::fresh;
  nets::Trainer trainer(args.run.resolve(), args.out_dir, start, validate);
  if (args.resume && trainer.episodes_done() > 0)
    std::fprintf(stderr, "resuming %s after episode %d\n", args.out_dir.c_str(), trainer.episodes_done());
  base::ProgressLine line;  // ends its line before an error's, when training throws
  const int first = trainer.episodes_done() + 1;
  const auto show = [&](const nets::EpisodeRecord& r, const nets::TrainProgress& p) {
    const int step = std::max(1, p.episodes_total / kMilestonesPerRun);
    line.show(progress_text(r, p), r.episode == first || r.episode % step == 0 || r.episode == p.episodes_total);
  };
  // The episode under way when a signal arrives is finished (a fraction of a second to a few
  // seconds), so the checkpoint sits on an episode boundary and the resumed curve is exact.
  const bool finished =
      trainer.run(args.quiet ? nets::Trainer::ProgressFn{} : show, [] { return stop_signal() != 0; });
  line.finish();
  if (!finished)
    throw Interrupted(stop_signal(), std::string("stopped by ") + signal_name(stop_signal()) + " after episode " +
                                         std::to_string(trainer.episodes_done()) + "; checkpoint in " + args.out_dir +
                                         "/checkpoints, continue with --resume");
  std::printf("%s/model.safetensors\n", args.out_dir.c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a policy (SDDPG-NAV, DDPG or TD3) into a run directory");
  args->run.add_to(*cmd);
  cmd->add_option("--out", args->out_dir, "run directory (episodes.csv, config.json, model.safetensors, checkpoints/)")
      ->required();
  CLI::Option* resume = cmd->add_flag("--resume", args->resume, "continue from the newest valid checkpoint in --out");
  cmd->add_flag("--overwrite", args->overwrite,
                "start over in an --out that holds a run, removing its episodes, checkpoints and model (without "
                "it, or --resume, such a folder is refused)")
      ->excludes(resume);
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->callback([args] { run(*args); });
}

}  // namespace sdnav::cli
