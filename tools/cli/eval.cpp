// sdnav eval: the paper's evaluation protocol for one policy (result.json), or a generalisation
// sweep for a set of policies (--sweep density|area|refresh: sweep JSON + CSV). The world is an
// --env preset (default ENV-I) or the env section of a --config file (a run's config.json), with
// --density / --area-factor / --refresh-interval on top. --scene FILE flies one saved task instead.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/number_text.h"
#include "core/base/progress_line.h"
#include "nets/controllers/controller_registry.h"
#include "nets/policies/policy.h"
#include "nets/training/run_config.h"
#include "tools/cli/commands.h"
#include "tools/cli/flags.h"
#include "tools/eval/missions.h"
#include "tools/eval/sweep.h"

namespace sdnav::cli {
namespace {

struct EvalArgs {
  std::vector<std::string> models;
  std::vector<std::string> policies;
  std::optional<std::string> env;  // absent: ENV-I, or the --config file's world
  std::string config_path;
  std::string scene;  // one saved task instead of the protocol's random ones
  tools::EvalProtocol protocol;  // --scenes, --missions, --seed, --trajectories, --trajectory-limit
  std::string out;
  std::optional<double> density, area_factor;
  std::optional<int> refresh_interval;
  std::string sweep;
  std::vector<double> values;
  bool quiet = false;
};

struct World {
  envs::EnvConfig config;
  std::string name;  // the preset it starts from (result.json's env_name)
};

World resolve_world(const EvalArgs& a) {
  World w;
  if (!a.config_path.empty()) {
    const nets::RunConfig run = nets::RunConfig::load(a.config_path);  // a bad file: one line naming it
    w = {run.env, run.env_preset};
  } else {
    w.name = a.env.value_or("ENV-I");
    w.config = nets::recipe_world(nets::kDefaultRecipe, w.name);
  }
  if (!a.density && !a.area_factor && !a.refresh_interval) return w;
  if (a.density) w.config.density = *a.density;
  if (a.area_factor) w.config.area_factor = *a.area_factor;
  if (a.refresh_interval) w.config.refresh_interval = *a.refresh_interval;
  try {
    w.config.validate();  // each flag is in range; together with the world's other settings they may not be
  } catch (const std::exception& e) {
    throw UsageError(std::string("--density / --area-factor / --refresh-interval make an impossible world: ") + e.what());
  }
  return w;
}

std::vector<std::unique_ptr<nets::Policy>> load_policies(const EvalArgs& a, const envs::EnvConfig& env) {
  std::vector<std::unique_ptr<nets::Policy>> out;
  for (const std::string& m : a.models) out.push_back(nets::load_model_policy(m, env));
  for (const std::string& p : a.policies) out.push_back(nets::make_policy("", p, env));
  return out;
}

// Every 10 missions on a terminal; in a log file a line per tenth of them (base::ProgressLine).
tools::MissionProgress progress_line(bool quiet) {
  if (quiet) return {};
  auto line = std::make_shared<base::ProgressLine>();
  return [line](int done, int total) {
    if (done % 10 != 0 && done != total) return;
    line->show("mission " + std::to_string(done) + "/" + std::to_string(total),
               done == total || done % std::max(1, total / 10) == 0);
    if (done == total) line->finish();
  };
}

void print_summary(const tools::EvalSummary& s) {
  auto line = [](const char* name, const tools::Proportion& p) {
    std::printf("%-10s %6.1f %%  [%5.1f, %5.1f]  (%lld/%lld)\n", name, 100 * p.rate, 100 * p.ci.lo, 100 * p.ci.hi,
                static_cast<long long>(p.successes), static_cast<long long>(p.trials));
  };
  line("success", s.success);
  line("collision", s.collision);
  if (s.collision.successes > 0)
    std::printf("           ground %lld, obstacle %lld, boundary %lld\n", static_cast<long long>(s.ground_contacts),
                static_cast<long long>(s.obstacle_contacts), static_cast<long long>(s.boundary_contacts));
  line("stray", s.stray);
  if (s.success.successes > 0)
    std::printf("path       %.1f m (successful missions; their straight-line start-goal distance %.1f m)\n",
                s.mean_path_length, s.mean_straight_distance_success);
  else
    std::printf("path       n/a (no mission succeeded)\n");
}

void run_single(const EvalArgs& a) {
  if (a.models.size() + a.policies.size() != 1)
    throw UsageError("sdnav eval needs exactly one of --model FILE and --policy NAME (several only with --sweep)");
  const World world = resolve_world(a);
  auto policies = load_policies(a, world.config);
  tools::EvalResult r = a.scene.empty()
                            ? tools::run_missions(*policies[0], world.config, a.protocol, progress_line(a.quiet))
                            : tools::run_scene(*policies[0], world.config, a.scene, a.protocol);
  r.env_name = world.name;
  if (!a.out.empty()) tools::write_eval_json(a.out, r);
  print_summary(r.summary);
}

void run_sweep(const EvalArgs& a) {
  if (a.models.empty() && a.policies.empty()) throw UsageError("--sweep needs at least one --model or --policy");
  if (a.out.empty()) throw UsageError("--sweep needs --out FILE.json (a CSV is written beside it)");
  const tools::SweepKind kind = tools::sweep_kind_from_string(a.sweep);
  const World world = resolve_world(a);
  const std::vector<double> values = a.values.empty() ? tools::default_sweep_values(kind) : a.values;
  for (double x : values) {  // every point before the first evaluation
    try {
      tools::apply_sweep_value(world.config, kind, x);
    } catch (const std::exception& e) {
      throw UsageError("--values " + base::short_text(x) + ": " + e.what());
    }
  }
  auto owned = load_policies(a, world.config);
  std::vector<nets::Policy*> policies;
  for (auto& p : owned) policies.push_back(p.get());
  const tools::SweepResult s =
      tools::run_sweep(policies, world.config, world.name, kind, values, a.protocol, progress_line(a.quiet));
  tools::write_sweep_files(a.out, s);
  std::printf("%s\n", a.out.c_str());
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate policies: missions x scenes, rates with Wilson 95 % intervals, sweeps");
  cmd->add_option("--model", a->models, "model file (repeatable with --sweep)");
  cmd->add_option("--policy", a->policies, "a controller: " + nets::controller_choices() + " (repeatable with --sweep)")
      ->check(baseline_policy_name());
  CLI::Option* env = cmd->add_option("--env", a->env, "world preset: " + env_preset_choices() + " (default ENV-I; with --sweep the base world)")
                         ->check(env_preset_name());
  cmd->add_option("--config", a->config_path,
                  "a config file (e.g. a run's config.json): its env section, with its env_preset, is the world")
      ->excludes(env);
  CLI::Option* scenes =
      add_number(*cmd, "--scenes", a->protocol.scenes, tools::kScenesRange, "random scenes (obstacle fields)");
  CLI::Option* missions =
      add_number(*cmd, "--missions", a->protocol.missions, tools::kMissionsRange, "missions (start/goal tasks) per scene");
  CLI::Option* scene = cmd->add_option("--scene", a->scene,
                                       "fly this one saved task (a scene.json, e.g. from --trajectories) instead of "
                                       "random ones; --trajectories DIR then writes DIR/scene.json + trajectory.csv")
                           ->excludes(scenes)
                           ->excludes(missions);
  add_number(*cmd, "--seed", a->protocol.seed, base::kSeedRange, "evaluation seed");
  cmd->add_option("--out", a->out, "result JSON (with --sweep: sweep JSON, CSV beside it)");
  CLI::Option* sweep = cmd->add_option("--sweep", a->sweep, "density | area | refresh: evaluate every policy at every --values point")
                           ->check(checked_by([](const std::string& s) { tools::sweep_kind_from_string(s); }));
  CLI::Option* trajectories =
      cmd->add_option("--trajectories", a->protocol.trajectories_dir, "write scene.json + trajectory.csv per mission into DIR")
          ->excludes(sweep);
  add_number(*cmd, "--trajectory-limit", a->protocol.trajectory_limit, tools::kTrajectoryLimitRange,
             "only the first N missions' trajectories", "every mission's")
      ->needs(trajectories)
      ->excludes(scene);
  scene->excludes(sweep);
  add_number(*cmd, "--density", a->density, envs::kDensityRange, "override x_d", "the world's density");
  add_number(*cmd, "--area-factor", a->area_factor, envs::kAreaFactorRange, "override x_a", "the world's area_factor");
  add_number(*cmd, "--refresh-interval", a->refresh_interval, envs::kRefreshIntervalRange, "override x_f (0: static)",
             "the world's refresh_interval");
  cmd->add_option("--values", a->values, "sweep points (default: x_d 0.2..0.8, x_a 1,2,4,6,8, x_f 10..50), each in the range "
                                         "of the swept flag (refresh: >= 1)")
      ->delimiter(',')
      ->needs(sweep);
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->callback([a] { a->sweep.empty() ? run_single(*a) : run_sweep(*a); });
}

}  // namespace sdnav::cli
