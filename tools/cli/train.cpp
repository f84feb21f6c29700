// sdnav train: one training run (Algorithm 1) into a run directory.
#include <cstdio>
#include <string>

#include "nets/run_config.h"
#include "nets/trainer.h"
#include "tools/cli/commands.h"

namespace sdnav::cli {
namespace {

struct TrainArgs {
  std::string algorithm = "sddpg";
  std::string env;
  std::string config_path;
  std::string out_dir;
  int64_t seed = -1;
  int episodes = -1;
  int checkpoint_every = -1;
  bool resume = false;
  bool quiet = false;
};

// The config file (or the algorithm's built-in defaults), then the command line on top.
nets::RunConfig resolve_config(const TrainArgs& a) {
  nets::RunConfig c = a.config_path.empty() ? nets::RunConfig::defaults(a.algorithm) : nets::RunConfig::load(a.config_path);
  if (!a.config_path.empty() && c.agent.algorithm != a.algorithm)
    throw std::runtime_error("--algo " + a.algorithm + " but " + a.config_path + " configures " + c.agent.algorithm);
  if (!a.env.empty()) {
    c.env_preset = a.env;
    c.env = envs::EnvConfig::preset(a.env);
  }
  if (a.seed >= 0) c.train.seed = static_cast<uint64_t>(a.seed);
  if (a.episodes >= 0) c.train.episodes = a.episodes;
  if (a.checkpoint_every >= 0) c.train.checkpoint_every = a.checkpoint_every;
  c.validate();
  return c;
}

void print_progress(const nets::EpisodeRecord& r, const nets::TrainProgress& p) {
  std::fprintf(stderr, "\repisode %d/%d  return %9.1f  mean100 %9.1f  success100 %5.1f%%  %7.0f steps/s  ETA %6.0f s ",
               p.episodes_done, p.episodes_total, r.episode_return, p.mean_return_100, 100.0 * p.success_rate_100,
               p.steps_per_second, p.eta_seconds);
  if (p.episodes_done == p.episodes_total) std::fprintf(stderr, "\n");
}

void run(const TrainArgs& args) {
  catch_stop_signals();  // before the first episode: a signal during start-up also stops cleanly
  nets::Trainer trainer(resolve_config(args), args.out_dir, args.resume);
  if (args.resume && trainer.episodes_done() > 0)
    std::fprintf(stderr, "resuming %s after episode %d\n", args.out_dir.c_str(), trainer.episodes_done());
  // The episode under way when a signal arrives is finished (a fraction of a second to a few
  // seconds), so the checkpoint sits on an episode boundary and the resumed curve is exact.
  const bool finished = trainer.run(args.quiet ? nets::Trainer::ProgressFn{} : print_progress,
                                    [] { return stop_signal() != 0; });
  if (!finished) {
    if (!args.quiet) std::fprintf(stderr, "\n");
    throw Interrupted(stop_signal(), std::string("stopped by ") + signal_name(stop_signal()) + " after episode " +
                                         std::to_string(trainer.episodes_done()) + "; checkpoint in " + args.out_dir +
                                         "/checkpoints, continue with --resume");
  }
  std::printf("%s/model.safetensors\n", args.out_dir.c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a policy (SDDPG-NAV, DDPG or TD3) into a run directory");
  cmd->add_option("--algo", args->algorithm, "sddpg | ddpg | td3")->check(CLI::IsMember({"sddpg", "ddpg", "td3"}));
  cmd->add_option("--env", args->env, "world preset: ENV-I | ENV-II | ENV-III | ENV-IV (default: the config's)");
  cmd->add_option("--config", args->config_path, "JSON config (default: the algorithm's built-in defaults, "
                                                  "identical to data/configs/<algo>.json)");
  cmd->add_option("--seed", args->seed, "run seed (overrides the config)");
  cmd->add_option("--episodes", args->episodes, "episodes to train (overrides the config)");
  cmd->add_option("--checkpoint-every", args->checkpoint_every, "episodes between checkpoints (0: only at the end)");
  cmd->add_option("--out", args->out_dir, "run directory (episodes.csv, config.json, model.safetensors, checkpoints/)")
      ->required();
  cmd->add_flag("--resume", args->resume, "continue from the newest valid checkpoint in --out");
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->callback([args] { run(*args); });
}

}  // namespace sdnav::cli
