// sdnav bench env: steps the UAV world with uniformly random actions on one thread. Time spent in
// reset() (a new scene and task per episode) is measured separately and excluded from the step
// rate, since how often resets happen depends on the policy; both rates are printed.
// The last line is `steps_per_second <float>`.
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/base/random_streams.h"
#include "envs/uav_env.h"
#include "tools/cli/bench.h"
#include "tools/cli/flags.h"

namespace sdnav::cli {
namespace {

struct EnvBenchOptions {
  std::string env = "ENV-I";
  long steps = 1000000;
  uint64_t seed = 1;
};

void run_bench_env(const EnvBenchOptions& o) {
  using Clock = std::chrono::steady_clock;
  envs::UavEnv env(envs::EnvConfig::preset(o.env), o.seed);
  base::Rng actions(base::stream_seed(o.seed, base::kBenchActionsStream));
  double reset_seconds = 0, checksum = 0;
  long episodes = 0;
  auto timed_reset = [&] {
    const auto t0 = Clock::now();
    env.reset();
    reset_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    ++episodes;
  };
  const auto start = Clock::now();
  const double cpu_start = thread_cpu_seconds();
  timed_reset();
  for (long i = 0; i < o.steps; ++i) {
    const envs::Action a{float(actions.uniform(-1, 1)), float(actions.uniform(-1, 1)), float(actions.uniform(-1, 1))};
    const envs::StepResult r = env.step(a);
    checksum += r.reward;  // keeps the work observable
    if (r.terminated || r.truncated) timed_reset();
  }
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_total = thread_cpu_seconds() - cpu_start;
  const double step_seconds = total - reset_seconds;
  std::printf("env %s steps %ld episodes %ld mean_reward %.4f\n", o.env.c_str(), o.steps, episodes,
              checksum / double(o.steps));
  std::printf("total_seconds %.4f reset_seconds %.4f step_seconds %.4f\n", total, reset_seconds, step_seconds);
  std::printf("cpu_seconds %.4f (%.0f%% of wall time)\n", cpu_total, 100.0 * cpu_total / total);
  std::printf("resets_per_second %.1f\n", double(episodes) / reset_seconds);
  std::printf("steps_per_second %.1f\n", double(o.steps) / step_seconds);
}

}  // namespace

void add_bench_env(CLI::App& bench) {
  auto options = std::make_shared<EnvBenchOptions>();
  CLI::App* cmd = bench.add_subcommand("env", "Steps per second of the UAV world under random actions (resets excluded)");
  cmd->add_option("--env", options->env, "Environment preset: " + env_preset_choices())
      ->capture_default_str()
      ->check(env_preset_name());
  add_number(*cmd, "--steps", options->steps, base::SettingRange::at_least(1).whole_numbers(), "Number of steps to time");
  add_number(*cmd, "--seed", options->seed, base::kSeedRange,
             "Seed of the world and of the random actions");
  cmd->callback([options] { run_bench_env(*options); });
}

}  // namespace sdnav::cli
