// Flies episodes of the C++ world with a fixed action schedule and prints every step, for
// tests/python/test_world_matches_cpp.py, which flies the same schedule through sdnav.UavEnv:
//   episode_fixture PRESET SEED EPISODES
// The first episode starts with reset(SEED), the next ones with reset() (the world's stream).
// Per line: episode step terminated truncated outcome reward obs_0 ... obs_19, reward as %.17g
// and observations as %.9g, so that both print back to the same double and float.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "envs/uav_env.h"

namespace {

using namespace sdnav::envs;

// The schedule the Python test repeats: exact binary fractions of the step index.
Action scheduled_action(int step) {
  return {float(((step * 7) % 21 - 10) / 10.0), float(((step * 5) % 17 - 8) / 8.0),
          float(((step * 3) % 13 - 6) / 6.0)};
}

void print_row(int episode, int step, bool terminated, bool truncated, Outcome outcome, double reward,
               const Observation& observation) {
  std::printf("%d %d %d %d %s %.17g", episode, step, int(terminated), int(truncated),
              std::string(to_string(outcome)).c_str(), reward);
  for (float v : observation) std::printf(" %.9g", v);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: episode_fixture PRESET SEED EPISODES\n");
    return 2;
  }
  try {
    UavEnv world(EnvConfig::preset(argv[1]));
    const int episodes = std::atoi(argv[3]);
    for (int e = 0; e < episodes; ++e) {
      const ResetResult start = e == 0 ? world.reset(std::strtoull(argv[2], nullptr, 10)) : world.reset();
      print_row(e, 0, false, false, start.info.outcome, 0.0, start.observation);
      for (int t = 0;; ++t) {
        const StepResult r = world.step(scheduled_action(t));
        print_row(e, r.info.step, r.terminated, r.truncated, r.info.outcome, r.reward, r.observation);
        if (r.terminated || r.truncated) break;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "episode_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
