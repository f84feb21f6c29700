// TD3 (Fujimoto et al. 2018), the paper's second baseline: DDPG's baseline settings (ddpg.cpp) with
// Gaussian exploration and TD3's critic side.
#include "nets/agent/agent_config.h"
#include "nets/agent/algorithms/builtin.h"

namespace sdnav::nets {

// Clipped double-Q, a delayed actor, target policy smoothing: against a single critic's
// overestimation.
void take_td3_critic_side(AgentConfig& c) {
  c.twin_critics = true;
  c.policy_delay = 2;
  c.target_noise = 0.2;
  c.target_noise_clip = 0.5;
}

namespace {

void configure_td3(AgentConfig& c) {
  configure_ddpg(c);
  c.noise = ExplorationNoise::gaussian;  // N(0, 0.1) at a constant scale
  c.gaussian_sigma = 0.1;
  take_td3_critic_side(c);
}

}  // namespace

Algorithm td3_algorithm() { return {"td3", "TD3", 0x9467BD /* purple */, configure_td3}; }

}  // namespace sdnav::nets
