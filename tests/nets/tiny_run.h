// A training run small enough for a test to make many of: 16-wide networks, updates from the 16th
// stored transition on, short episodes.
#pragma once

#include <string>

#include "nets/training/run_config.h"

namespace sdnav::nets::testing_support {

inline RunConfig tiny_run(const std::string& algorithm, int episodes, int seed, int max_steps, int checkpoint_every) {
  RunConfig c = RunConfig::defaults(algorithm);
  c.env.max_steps = max_steps;
  c.agent.sddpg_actor.global_hidden = {16, 16};
  c.agent.actor_hidden = {16, 16};
  c.agent.critic_hidden = {16, 16};
  c.agent.batch_size = 16;
  c.agent.learning_starts = 16;
  c.train.episodes = episodes;
  c.train.seed = seed;
  c.train.checkpoint_every = checkpoint_every;
  return c;
}

}  // namespace sdnav::nets::testing_support
