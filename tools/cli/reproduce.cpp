// sdnav reproduce: train the three algorithms over seeds (parallel `sdnav train` processes),
// evaluate every model and baseline in ENV-I..IV (and, for the paper budget, the walls worlds), run the sweeps, draw every figure and table, and
// write DIR/README.md. Re-running skips finished work: a finished training run (all its episodes
// in episodes.csv and a model file) and an existing result file; an interrupted run resumes
// (`sdnav train --resume`). Result files are written atomically, so one that exists is complete.
// --scheduler slurm submits the same jobs as dependent Slurm job arrays instead (tools/scheduling/slurm.h,
// docs/cluster.md); the figures and the index are then drawn by a last job.
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/base/files.h"
#include "core/base/folder_lock.h"
#include "nets/agent/recipe.h"
#include "nets/training/run_config.h"
#include "nets/training/run_directory.h"
#include "tools/cli/commands.h"
#include "tools/cli/flags.h"
#include "tools/scheduling/job_pool.h"
#include "tools/reproduce/paper_outputs.h"
#include "tools/reproduce/layout.h"
#include "tools/reproduce/wall_outputs.h"
#include "tools/scheduling/slurm.h"

namespace sdnav::cli {
namespace {

namespace fs = std::filesystem;

struct Budget {
  std::string name;
  int seeds, episodes, checkpoint_every;
  int scenes, missions;  // per evaluation
  std::vector<double> density, area, refresh;
  bool walls = false;  // also evaluate every model and baseline in the walls worlds (beyond the paper)
  // Episodes between validations of each run (train.validate_every); its best-kept model is then
  // evaluated in ENV-I..IV too, for a second Table III. 0: none.
  int validate_every = 0;
};

Budget budget_named(const std::string& name) {
  if (name == "tiny") return {"tiny", 2, 3, 0, 1, 2, {0.2, 0.8}, {1, 2}, {10, 50}, false, 3};
  // 1000 episodes: where sdnav-2's SDDPG-NAV has learned ENV-I (docs/results.md; at 400 it flies
  // about two thirds, level with straight). 6 runs on 2 cores take a few minutes (docs/evaluation.md).
  if (name == "quick") return {"quick", 2, 1000, 100, 5, 20, {0.2, 0.4, 0.6, 0.8}, {1, 2, 4, 8}, {10, 30, 50}, false, 100};
  if (name == "paper")
    return {"paper", 10, 2000, 100, 10, 100, tools::default_sweep_values(tools::SweepKind::density),
            tools::default_sweep_values(tools::SweepKind::area), tools::default_sweep_values(tools::SweepKind::refresh),
            true, 100};
  throw std::runtime_error("budget must be tiny|quick|paper, got '" + name + "'");
}

struct ReproduceArgs {
  std::string budget = "quick";
  std::string recipe{nets::to_string(nets::kDefaultRecipe)};
  std::string out;
  std::optional<int> jobs;  // absent: the number of cores
  bool quiet = false;
  std::string scheduler = "local";
  tools::SlurmOptions slurm;
  bool no_wait = false;
  std::string walls_models;  // a folder of models trained in the walls worlds, flown there (beyond the paper)
};

// The episodes a run has recorded so far.
int episodes_recorded(const fs::path& dir) { return nets::RunDirectory(dir.string()).episode_rows(); }

bool training_finished(const fs::path& dir, int episodes) {
  return fs::exists(dir / "model.safetensors") && episodes_recorded(dir) >= episodes;
}

std::vector<tools::Job> training_jobs(const std::string& self, const fs::path& root, const Budget& b,
                                      const std::string& recipe) {
  std::vector<tools::Job> jobs;
  for (int seed = 0; seed < b.seeds; ++seed)
    for (const auto& algo : tools::kLearnedAlgorithms) {
      const fs::path dir = tools::run_dir(root, algo, seed);
      if (training_finished(dir, b.episodes)) continue;
      jobs.push_back({"train " + tools::run_name(algo, seed),
                      {self, "train", "--algo", algo, "--recipe", recipe, "--env", "ENV-I", "--seed", std::to_string(seed), "--episodes",
                       std::to_string(b.episodes), "--checkpoint-every", std::to_string(b.checkpoint_every),
                       "--validate-every", std::to_string(b.validate_every), "--out", dir.string(), "--resume"},
                      root / "logs" / ("train_" + tools::run_name(algo, seed) + ".log")});
    }
  return jobs;
}

struct Evaluee {
  std::string name;                 // sddpg_seed0, straight, ...
  std::vector<std::string> source;  // --model FILE or --policy NAME
  bool keeps_trajectories;          // seed 0 and the baselines draw the map figures
  bool flies_dynamic_task;          // the learned seed-0 models also fly Fig. 11's task
  // Flown in the walls worlds alone: a controller of tools::kWallBaselines (budgets that fly the
  // walls worlds), or a --walls-models model (any budget).
  bool walls_only = false;
  bool best_kept = false;           // a run's best.safetensors: ENV-I..IV alone, filed under best/ (layout.h)
};

// The model files of a --walls-models folder, in name order; refused in one line when the folder
// holds no model.
std::vector<fs::path> walls_model_files(const std::string& folder) {
  if (folder.empty()) return {};
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.path().extension() == ".safetensors") files.push_back(fs::absolute(entry.path()));
  if (ec) throw UsageError("--walls-models " + folder + ": " + ec.message());
  if (files.empty()) throw UsageError("--walls-models " + folder + " holds no .safetensors model");
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Evaluee> evaluees(const fs::path& root, const Budget& b, const std::vector<fs::path>& walls_models) {
  std::vector<Evaluee> out;
  for (int seed = 0; seed < b.seeds; ++seed)
    for (const auto& algo : tools::kLearnedAlgorithms)
      out.push_back({tools::run_name(algo, seed), {"--model", (tools::run_dir(root, algo, seed) / "model.safetensors").string()},
                     seed == 0, seed == 0});
  if (b.validate_every > 0)
    for (int seed = 0; seed < b.seeds; ++seed)
      for (const auto& algo : tools::kLearnedAlgorithms)
        out.push_back({tools::run_name(algo, seed), {"--model", (tools::run_dir(root, algo, seed) / "best.safetensors").string()},
                       false, false, false, true});
  for (const auto& p : tools::kBaselines) out.push_back({p, {"--policy", p}, true, false});
  if (b.walls)
    for (const auto& p : tools::kWallBaselines) out.push_back({p, {"--policy", p}, true, false, true});
  // Models trained in the walls worlds fly them alone, under their model's series (an algorithm
  // with a memory is its own: sddpg+local_map), so the paper's tables stay as they are.
  for (const fs::path& m : walls_models)
    out.push_back({m.stem().string(), {"--model", m.string()}, false, false, true});
  return out;
}

std::string joined(const std::vector<double>& xs) {
  std::string s;
  for (double x : xs) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    s += (s.empty() ? "" : ",") + std::string(buf);
  }
  return s;
}

const std::vector<double>& sweep_values(const Budget& b, tools::SweepKind k) {
  return k == tools::SweepKind::density ? b.density : k == tools::SweepKind::area ? b.area : b.refresh;
}

// The sweeps of one evaluee not yet in root/sweeps/.
void add_sweep_jobs(const std::string& self, const fs::path& root, const Budget& b, const Evaluee& e,
                    const std::vector<std::string>& protocol, std::vector<tools::Job>& jobs) {
  for (tools::SweepKind k : tools::kSweeps) {
    const fs::path out = tools::sweep_path(root, k, e.name);
    if (fs::exists(out)) continue;
    fs::create_directories(out.parent_path());
    std::vector<std::string> argv = {self, "eval", "--env", "ENV-I", "--sweep", std::string(tools::to_string(k)),
                                     "--values", joined(sweep_values(b, k)), "--out", out.string()};
    argv.insert(argv.end(), e.source.begin(), e.source.end());
    argv.insert(argv.end(), protocol.begin(), protocol.end());
    const std::string label = std::string(tools::to_string(k)) + "_" + e.name;
    jobs.push_back({"sweep " + label, argv, root / "logs" / ("sweep_" + label + ".log")});
  }
}

std::vector<tools::Job> eval_jobs(const std::string& self, const fs::path& root, const Budget& b,
                                  const std::vector<fs::path>& walls_models) {
  std::vector<tools::Job> jobs, sweeps;
  const std::vector<std::string> protocol = {"--scenes", std::to_string(b.scenes), "--missions", std::to_string(b.missions),
                                             "--seed", "1000", "--quiet"};
  std::vector<std::string> worlds = tools::kPaperEnvironments;
  if (b.walls || !walls_models.empty())
    worlds.insert(worlds.end(), tools::kWallEnvironments.begin(), tools::kWallEnvironments.end());
  for (const Evaluee& e : evaluees(root, b, walls_models)) {
    const fs::path results = e.best_kept ? tools::best_models_root(root) : root;
    for (const auto& env : worlds) {
      if (e.walls_only && !tools::is_wall_environment(env)) continue;
      if (tools::is_wall_environment(env) && (e.best_kept || (!b.walls && !e.walls_only))) continue;
      const fs::path out = tools::eval_path(results, env, e.name);
      if (fs::exists(out)) continue;
      std::vector<std::string> argv = {self, "eval", "--env", env, "--out", out.string()};
      argv.insert(argv.end(), e.source.begin(), e.source.end());
      argv.insert(argv.end(), protocol.begin(), protocol.end());
      if (e.keeps_trajectories) {
        const bool paper_world = env.starts_with("ENV-");
        const std::string kept = std::to_string(paper_world ? 1 : tools::kWallFlightMissions);
        for (const std::string& a : {std::string("--trajectories"), tools::trajectory_dir(root, env, e.name).string(),
                                     std::string("--trajectory-limit"), kept})
          argv.push_back(a);
      }
      const std::string best = e.best_kept ? "best " : "";  // the same name's best-kept model
      jobs.push_back({"eval " + best + e.name + " " + env, argv,
                      root / "logs" / (std::string("eval_") + (e.best_kept ? "best_" : "") + e.name + "_" + env + ".log")});
    }
    if (e.flies_dynamic_task) {
      const fs::path out = tools::eval_path(root, tools::kDynamicFlights, e.name);
      if (!fs::exists(out)) {
        const std::string missions = std::to_string(tools::kDynamicFlightMissions);
        std::vector<std::string> argv = {self, "eval", "--env", "ENV-I", "--refresh-interval",
                                         std::to_string(tools::kDynamicFlightRefresh), "--scenes", "1", "--missions", missions,
                                         "--seed", "1000", "--trajectories",
                                         tools::trajectory_dir(root, tools::kDynamicFlights, e.name).string(),
                                         "--out", out.string(), "--quiet"};
        argv.insert(argv.end(), e.source.begin(), e.source.end());
        jobs.push_back({"eval " + e.name + " dynamic", argv, root / "logs" / ("eval_" + e.name + "_dynamic.log")});
      }
    }
    if (!e.walls_only && !e.best_kept) add_sweep_jobs(self, root, b, e, protocol, sweeps);  // the sweeps are the paper's ENV-I
  }
  // The longest jobs first (a sweep flies 5-7 worlds' missions, an evaluation one world's), so
  // the phase does not end with one long sweep running alone while the other cores idle.
  sweeps.insert(sweeps.end(), jobs.begin(), jobs.end());
  return sweeps;
}

// Episodes trained so far over all runs of the budget, as a fraction of all episodes.
tools::WorkDone training_work(const fs::path& root, const Budget& b) {
  return [root, b] {
    long done = 0;
    for (int seed = 0; seed < b.seeds; ++seed)
      for (const auto& algo : tools::kLearnedAlgorithms)
        done += std::min(b.episodes, episodes_recorded(tools::run_dir(root, algo, seed)));
    return static_cast<double>(done) / (static_cast<double>(b.seeds) * b.episodes * tools::kLearnedAlgorithms.size());
  };
}

void run_phase(const std::vector<tools::Job>& jobs, int parallel, const std::string& phase, bool quiet,
               const tools::WorkDone& work_done = {}) {
  if (jobs.empty()) {
    if (!quiet) std::fprintf(stderr, "%-10s nothing left to do\n", phase.c_str());
    return;
  }
  for (const auto& j : jobs)
    for (size_t i = 0; i + 1 < j.argv.size(); ++i)
      if (j.argv[i] == "--out" && j.argv[0].size()) fs::create_directories(fs::path(j.argv[i + 1]).parent_path());
  const tools::PoolReport r = tools::run_jobs(jobs, parallel, phase, !quiet, work_done, stop_signal);
  if (r.stopped_by)
    throw Interrupted(r.stopped_by, std::string("stopped by ") + signal_name(r.stopped_by) + " during " + phase +
                                        "; re-run the same command to continue (training resumes from its checkpoints)");
  if (!r.failed.empty()) {
    // One line: the first failure with its reason; the others' logs lie beside its log.
    std::string what = phase + ": " + std::to_string(r.failed.size()) + " job(s) failed; the first, " + r.failed.front();
    if (r.failed.size() > 1) what += "; the others' logs are beside its log";
    throw std::runtime_error(what);
  }
}

std::string preamble(const Budget& b, const std::string& recipe, const std::string& out) {
  // A recipe may train ENV-I's task in a denser world than ENV-I (nets::recipe_training_world).
  const double training_density = nets::recipe_training_world(nets::recipe_from_string(recipe), "ENV-I").density;
  const std::string validation =
      b.validate_every > 0
          ? " Every " + std::to_string(b.validate_every) +
                " episodes each run validates its saved actor (validation.csv) and keeps the best as best.safetensors; "
                "Table III is the final models' (the paper's way), and the best-kept models have a Table III of their own."
          : "";
  char buf[1400];
  std::snprintf(buf, sizeof buf,
                "# Reproduction (budget: %s, recipe: %s)\n\n"
                "`sdnav reproduce --budget %s --recipe %s --out %s`: SDDPG-NAV, DDPG and TD3 trained on ENV-I's task "
                "at density %g under recipe %s "
                "(docs/paper-notes.md, \"Learning recipe\"), %d seeds x %d episodes; "
                "each model and the straight/apf baselines evaluated with %d scenes x %d missions (seed 1000); "
                "sweeps over x_d {%s}, x_a {%s}, x_f {%s} on ENV-I%s.%s Learned algorithms pool the missions of their seeds; "
                "intervals are Wilson 95 %% (rates) and bootstrap 95 %% (path length, IQM). See docs/evaluation.md.\n\n",
                b.name.c_str(), recipe.c_str(), b.name.c_str(), recipe.c_str(), out.c_str(), training_density,
                recipe.c_str(), b.seeds,
                b.episodes, b.scenes, b.missions,
                joined(b.density).c_str(), joined(b.area).c_str(), joined(b.refresh).c_str(),
                b.walls ? "; every model and baseline also flies the walls worlds (beyond the paper), "
                         "and so does the wall-follower (there only)" : "",
                validation.c_str());
  return buf;
}

// `out` as the user gave it, for the index's command line.
void draw(const Budget& b, const std::string& recipe, const fs::path& root, const std::string& out) {
  auto entries = tools::write_paper_outputs(root, root);
  for (tools::IndexEntry& e : tools::write_best_model_outputs(root, root)) entries.push_back(std::move(e));
  for (tools::IndexEntry& e : tools::write_wall_outputs(root, root)) entries.push_back(std::move(e));
  tools::write_index(root, entries, preamble(b, recipe, out));
  std::printf("%s\n", (root / "README.md").string().c_str());
}

// The output folder exists and takes files (on a cluster it must also be shared with the nodes:
// a task that cannot write it fails with that message, see tools/scheduling/slurm.cpp).
void require_writable(const fs::path& root) {
  std::error_code ec;
  fs::create_directories(root / "logs", ec);
  if (ec) throw std::runtime_error("cannot write the output folder " + root.string() + ": " + ec.message());
  const fs::path probe = root / "logs" / ".writable";
  try {
    base::write_file_atomic(probe.string(), "ok\n");  // real bytes: an empty file fits even on a full disk
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write the output folder " + root.string() + ": " + e.what());
  }
  fs::remove(probe);
}

// A folder holds one recipe's runs: a re-run under another recipe would skip the finished runs of
// the first and index a mixture. Each run's config.json names the recipe it was trained under.
void require_same_recipe(const fs::path& root, const Budget& b, const std::string& recipe) {
  for (int seed = 0; seed < b.seeds; ++seed)
    for (const auto& algo : tools::kLearnedAlgorithms) {
      const fs::path config = tools::run_dir(root, algo, seed) / "config.json";
      if (!fs::exists(config)) continue;
      const std::string recorded{nets::to_string(nets::RunConfig::load(config.string()).recipe)};
      if (recorded != recipe)
        throw UsageError(root.string() + " holds recipe " + recorded + "'s runs; use another --out for recipe " + recipe);
    }
}

// Training, then evaluation and sweeps, then the figures as Slurm job arrays, each depending on
// the ones before; the figures job is this command with the local scheduler, which finds nothing
// left to do but the drawing.
void run_slurm(const ReproduceArgs& a, const Budget& b, const fs::path& root, const std::string& self) {
  tools::require_slurm_commands();
  // One submitter and waiter per folder; the folder itself is taken by the figures job, which is
  // this command with the local scheduler.
  fs::create_directories(root / "slurm");
  const base::FolderLock submitter((root / "slurm").string(), "reproduce --scheduler slurm");
  std::vector<tools::Job> evals = eval_jobs(self, root, b, walls_model_files(a.walls_models));
  for (const auto& j : evals)  // sweep and trajectory folders: the tasks write into them
    for (size_t i = 0; i + 1 < j.argv.size(); ++i)
      if (j.argv[i] == "--out") fs::create_directories(fs::path(j.argv[i + 1]).parent_path());
  const tools::Job figures{"figures",
                           {self, "reproduce", "--budget", b.name, "--recipe", a.recipe, "--out", root.string(), "--scheduler", "local",
                            "--jobs", "1", "--quiet"},
                           root / "logs" / "figures.log"};
  const std::vector<tools::SlurmPhase> phases = {
      {"train", training_jobs(self, root, b, a.recipe), training_work(root, b)},
      {"evaluate", evals, {}},
      {"figures", {figures}, {}, true}};
  const tools::SlurmReport r = tools::run_on_slurm(root, phases, a.slurm, a.no_wait, !a.quiet, stop_signal);
  for (const auto& s : r.submitted) std::printf("submitted %s\n", s.c_str());
  if (!r.anything_to_do) {  // everything is there: only the drawing, here
    const base::FolderLock results(root.string(), "reproduce");
    return draw(b, a.recipe, root, a.out);
  }
  if (a.no_wait) {
    std::printf("not waiting; the same command without --no-wait waits for these jobs and finishes\n");
    return;
  }
  if (r.stopped_by)
    throw Interrupted(r.stopped_by, std::string("stopped waiting (") + signal_name(r.stopped_by) +
                                        "); the jobs stay queued: re-run the same command to wait for them");
  if (!r.failed.empty()) {
    std::string what = std::to_string(r.failed.size()) + " Slurm task(s) failed: " + r.failed.front();
    if (r.failed.size() > 1) what += " (and " + std::to_string(r.failed.size() - 1) + " more, in the logs)";
    if (r.not_run > 0) what += "; " + std::to_string(r.not_run) + " dependent task(s) did not run";
    throw std::runtime_error(what + "; re-run to submit only what is missing");
  }
  if (r.not_run > 0)
    throw std::runtime_error(std::to_string(r.not_run) + " Slurm task(s) were cancelled before they started; "
                             "re-run to submit only what is missing");
  std::printf("%s\n", (root / "README.md").string().c_str());
}

void run(const ReproduceArgs& a) {
  if (a.scheduler != "slurm" && (!a.slurm.partition.empty() || !a.slurm.time.empty() || !a.slurm.account.empty() || a.no_wait))
    throw UsageError("--partition, --time, --account and --no-wait only go with --scheduler slurm");
  const Budget b = budget_named(a.budget);
  const fs::path root = fs::absolute(a.out).lexically_normal();  // tasks may start in another folder
  require_writable(root);
  require_same_recipe(root, b, a.recipe);
  catch_stop_signals();
  const std::string self = tools::self_executable();
  if (a.scheduler == "slurm") return run_slurm(a, b, root, self);
  // One reproduce per folder: a second would start the same training runs and draw over the first.
  const base::FolderLock owner(root.string(), "reproduce");
  const int parallel = a.jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  run_phase(training_jobs(self, root, b, a.recipe), parallel, "train", a.quiet, training_work(root, b));
  run_phase(eval_jobs(self, root, b, walls_model_files(a.walls_models)), parallel, "evaluate", a.quiet);
  draw(b, a.recipe, root, a.out);
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand("reproduce", "Train, evaluate, sweep and draw everything into one folder with an index");
  cmd->add_option("--budget", a->budget, "tiny (seconds, for tests) | quick (2 x 1000 episodes, about 2 min on 2 cores) | paper (2000 episodes x 10 seeds)")
      ->check(CLI::IsMember({"tiny", "quick", "paper"}));
  cmd->add_option("--out", a->out, "output folder (runs/, eval/, sweeps/, figures/, tables/, README.md)")->required();
  cmd->add_option("--recipe", a->recipe,
                  nets::recipe_choices() + ": the defaults every training run starts from (default " +
                      std::string(nets::to_string(nets::kDefaultRecipe)) + ")")
      ->check(recipe_name());
  add_number(*cmd, "--jobs", a->jobs, tools::kParallelJobsRange, "parallel processes", "the number of cores");
  cmd->add_flag("--quiet", a->quiet, "no progress display");
  cmd->add_option("--scheduler", a->scheduler, "local (processes on this machine, default) | slurm (job arrays, docs/cluster.md)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("--partition", a->slurm.partition, "slurm: partition for every job (default: the cluster's)");
  cmd->add_option("--time", a->slurm.time, "slurm: time limit per task, as sbatch --time takes it (e.g. 2:00:00)");
  cmd->add_option("--account", a->slurm.account, "slurm: account to charge");
  cmd->add_option("--walls-models", a->walls_models,
                  "a folder of models trained in the walls worlds (e.g. data/models/walls), flown there (beside every "
                  "controller in the paper budget) into tables/walls.md under their own series");
  cmd->add_flag("--no-wait", a->no_wait, "slurm: submit, print the job ids and return; a later run waits and finishes");
  cmd->callback([a] { run(*a); });
}

}  // namespace sdnav::cli
