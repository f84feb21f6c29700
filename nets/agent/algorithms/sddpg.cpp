// SDDPG-NAV, the paper's algorithm (§III): Table II's settings are its own, so it changes none of
// AgentConfig's defaults. What they say it is:
//   actor   decomposed (Fig. 4): sub-network 1 on the 12 range readings, sub-network 2 on the
//           target state, a global network on [a_o, a_g, s]   decomposed_actor = true
//   critic  one Q network, smooth L1 loss (eq. 9)              twin_critics = false, critic_loss = smooth_l1
//   noise   Ornstein-Uhlenbeck, its scale ε decayed from 0.7   noise = ou, decay_epsilon = true, epsilon_start = 0.7
//   actor update every step, no target smoothing               policy_delay = 1, target_noise = 0
#include "nets/agent/agent_config.h"
#include "nets/agent/algorithms/builtin.h"

namespace sdnav::nets {

Algorithm sddpg_algorithm() {
  return {"sddpg", "SDDPG-NAV", 0x1F77B4 /* blue */, [](AgentConfig&) {}};
}

}  // namespace sdnav::nets
