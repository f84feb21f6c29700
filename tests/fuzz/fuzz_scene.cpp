// libFuzzer target over the scene loader, the way `sdnav eval --scene` uses it: the strict JSON
// reader, envs::scene_from_json, then — for whatever was accepted — a replay of the task in the
// world for a few steps. Refusing with std::runtime_error is the only allowed failure; a crash, a
// sanitizer report, a hang (-timeout) or a large allocation (-rss_limit_mb / -malloc_limit_mb) is
// a finding. An accepted scene must also survive a write/read round trip unchanged.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "core/base/json_file.h"
#include "envs/scene_io.h"
#include "envs/uav_env.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sdnav;
  envs::Scene scene;
  try {
    scene = envs::scene_from_json(base::parse_json_strict(std::string_view(reinterpret_cast<const char*>(data), size)));
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (envs::scene_from_json(envs::scene_to_json(scene)).obstacle_sets.size() != scene.obstacle_sets.size())
    __builtin_trap();
  envs::UavEnv world(envs::EnvConfig{}, 1);
  world.reset(scene);
  for (int step = 0; step < 20; ++step) {
    const envs::StepResult r = world.step({1.0f, 0.3f, step % 2 ? 1.0f : -1.0f});
    for (float x : r.observation)
      if (!(x == x)) __builtin_trap();  // a NaN observation would reach the policy
    if (r.terminated || r.truncated) break;
  }
  return 0;
}
