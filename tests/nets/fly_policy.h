// What the controller tests share: a world without obstacles, and one episode flown to its end.
#pragma once

#include "envs/env_config.h"
#include "envs/uav_env.h"
#include "nets/policies/policy.h"

namespace sdnav::nets::testing_support {

inline envs::EnvConfig empty_world() {
  envs::EnvConfig c;
  c.density = 0.0;
  return c;
}

// Flies one episode to its end and returns how it ended.
inline envs::Outcome fly(Policy& policy, envs::UavEnv& env, envs::ResetResult start) {
  policy.reset();
  envs::Observation o = start.observation;
  for (;;) {
    const envs::StepResult r = env.step(policy.act(o));
    o = r.observation;
    if (r.terminated || r.truncated) return r.info.outcome;
  }
}

}  // namespace sdnav::nets::testing_support
