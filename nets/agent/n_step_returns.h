// n-step returns (Sutton & Barto §7.1; with one critic, Meng et al., ICPR 2020): the transitions
// of an episode go to the replay buffer as n-step ones, reward r_t + γ r_{t+1} + … + γ^{m-1}
// r_{t+m-1} and next observation s_{t+m}, m = n, or fewer at the episode's end, where every
// pending step goes in with the steps that are left (a collision or an arrival ends them all
// terminated; a time limit ends them bootstrapping from the last observation). The target then
// discounts the bootstrap by γ^m (nets/agent/agent.cpp). With n = 1 each step goes in as it is (its
// reward rounded to float once), the paper's Algorithm 1. Nothing is pending between episodes, so checkpoints (at episode ends)
// need not hold the window. One object serves one episode: its first push is the episode's start.
#pragma once

#include <deque>
#include <vector>

#include "envs/uav_env.h"
#include "nets/agent/replay_buffer.h"

namespace sdnav::nets {

class NStepReturns {
 public:
  NStepReturns(int n, double gamma);

  // One step of the episode: the row the agent saw, its action, the reward, the next row, and
  // whether the world ended the episode (terminated) or a limit did (over, not terminated).
  // Pushes to `replay` every transition that is complete.
  void step(const std::vector<float>& seen, const envs::Action& action, double reward,
            const std::vector<float>& seen_next, bool terminated, bool episode_over, ReplayBuffer& replay);

 private:
  struct Pending {
    std::vector<float> seen;
    envs::Action action;
  };
  // The oldest pending step as one transition over every pending step, then dropped.
  void push_oldest(const std::vector<float>& seen_next, bool terminated, ReplayBuffer& replay);

  int n_;
  double gamma_;
  std::deque<Pending> pending_;
  std::deque<double> rewards_;  // the pending steps' rewards, oldest first
  bool pushed_ = false;         // a transition of this episode is in the buffer
};

}  // namespace sdnav::nets
