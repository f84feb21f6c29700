// sdnav eval: the paper's evaluation protocol for one policy (result.json), or a generalisation
// sweep for a set of policies (--sweep density|area|refresh: sweep JSON + CSV).
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "nets/policy.h"
#include "nets/run_config.h"
#include "tools/cli/commands.h"
#include "tools/eval/missions.h"
#include "tools/eval/sweep.h"

namespace sdnav::cli {
namespace {

struct EvalArgs {
  std::vector<std::string> models;
  std::vector<std::string> policies;
  std::string env = "ENV-I";
  std::string config;  // a run config file whose env section is the world
  int missions = 100;
  int scenes = 10;
  int64_t seed = 1000;
  std::string out;
  std::string trajectories;
  int trajectory_limit = -1;
  double density = -1, area_factor = -1;
  int refresh_interval = -1;
  std::string sweep;
  std::vector<double> values;
  bool quiet = false;
};

envs::EnvConfig resolve_env(const EvalArgs& a) {
  envs::EnvConfig c = a.config.empty() ? nets::recipe_world(nets::kDefaultRecipe, a.env)
                                       : nets::RunConfig::load(a.config).env;
  if (a.density >= 0) c.density = a.density;
  if (a.area_factor >= 0) c.area_factor = a.area_factor;
  if (a.refresh_interval >= 0) c.refresh_interval = a.refresh_interval;
  c.validate();
  return c;
}

std::vector<std::unique_ptr<nets::Policy>> load_policies(const EvalArgs& a, const envs::EnvConfig& env) {
  std::vector<std::unique_ptr<nets::Policy>> out;
  for (const std::string& m : a.models) out.push_back(nets::load_model_policy(m, env));
  for (const std::string& p : a.policies) out.push_back(nets::make_policy("", p, env));
  return out;
}

tools::MissionProgress progress_line(bool quiet) {
  if (quiet) return {};
  return [](int done, int total) {
    if (done % 10 == 0 || done == total) std::fprintf(stderr, "\rmission %d/%d ", done, total);
    if (done == total) std::fprintf(stderr, "\n");
  };
}

void print_summary(const tools::EvalSummary& s) {
  auto line = [](const char* name, const tools::Proportion& p) {
    std::printf("%-10s %6.1f %%  [%5.1f, %5.1f]  (%lld/%lld)\n", name, 100 * p.rate, 100 * p.ci.lo, 100 * p.ci.hi,
                static_cast<long long>(p.successes), static_cast<long long>(p.trials));
  };
  line("success", s.success);
  line("collision", s.collision);
  line("stray", s.stray);
  std::printf("path       %.1f m (successful missions; their straight-line start-goal distance %.1f m)\n",
              s.mean_path_length, s.mean_straight_distance_success);
}

void run_single(const EvalArgs& a) {
  if (a.models.size() + a.policies.size() != 1)
    throw std::runtime_error("sdnav eval needs exactly one of --model FILE and --policy straight|apf (several only with --sweep)");
  const envs::EnvConfig env = resolve_env(a);
  auto policies = load_policies(a, env);
  tools::EvalProtocol protocol{a.scenes, a.missions, static_cast<uint64_t>(a.seed), a.trajectories, a.trajectory_limit};
  tools::EvalResult r = tools::run_missions(*policies[0], env, protocol, progress_line(a.quiet));
  r.env_name = a.env;
  if (!a.out.empty()) tools::write_eval_json(a.out, r);
  print_summary(r.summary);
}

void run_sweep(const EvalArgs& a) {
  if (a.models.empty() && a.policies.empty()) throw std::runtime_error("--sweep needs at least one --model or --policy");
  if (a.out.empty()) throw std::runtime_error("--sweep needs --out FILE.json (a CSV is written beside it)");
  const tools::SweepKind kind = tools::sweep_kind_from_string(a.sweep);
  const envs::EnvConfig env = resolve_env(a);
  auto owned = load_policies(a, env);
  std::vector<nets::Policy*> policies;
  for (auto& p : owned) policies.push_back(p.get());
  const std::vector<double> values = a.values.empty() ? tools::default_sweep_values(kind) : a.values;
  tools::EvalProtocol protocol{a.scenes, a.missions, static_cast<uint64_t>(a.seed), "", -1};
  const tools::SweepResult s = tools::run_sweep(policies, env, a.env, kind, values, protocol, progress_line(a.quiet));
  tools::write_sweep_files(a.out, s);
  std::printf("%s\n", a.out.c_str());
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate policies: missions x scenes, rates with Wilson 95 % intervals, sweeps");
  cmd->add_option("--model", a->models, "model file (repeatable with --sweep)");
  cmd->add_option("--policy", a->policies, "straight | apf (repeatable with --sweep)");
  cmd->add_option("--env", a->env, "world preset ENV-I..ENV-IV (default ENV-I; with --sweep the base world)");
  cmd->add_option("--config", a->config, "run config file: its env section is the world (instead of --env's preset)");
  cmd->add_option("--missions", a->missions, "missions (start/goal tasks) per scene (default 100)");
  cmd->add_option("--scenes", a->scenes, "random scenes (obstacle fields) (default 10)");
  cmd->add_option("--seed", a->seed, "evaluation seed (default 1000)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", a->out, "result JSON (with --sweep: sweep JSON, CSV beside it)");
  cmd->add_option("--trajectories", a->trajectories, "write scene.json + trajectory.csv per mission into DIR");
  cmd->add_option("--trajectory-limit", a->trajectory_limit, "only the first N missions' trajectories (default all)");
  cmd->add_option("--density", a->density, "override x_d");
  cmd->add_option("--area-factor", a->area_factor, "override x_a");
  cmd->add_option("--refresh-interval", a->refresh_interval, "override x_f (0: static)");
  cmd->add_option("--sweep", a->sweep, "density | area | refresh: evaluate every policy at every --values point");
  cmd->add_option("--values", a->values, "sweep points (default: x_d 0.2..0.8, x_a 1,2,4,6,8, x_f 10..50)")->delimiter(',');
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->callback([a] { a->sweep.empty() ? run_single(*a) : run_sweep(*a); });
}

}  // namespace sdnav::cli
