// DDPG (Lillicrap et al. 2016), the paper's first baseline. It keeps Table II's optimisation
// settings (learning rates, batch, replay, τ, γ), so that the comparison isolates what the paper
// claims for SDDPG-NAV (the decomposition, smooth L1, the decayed noise), and takes its own paper's
// ingredients for the rest.
#include "nets/agent/agent_config.h"
#include "nets/agent/algorithms/builtin.h"

namespace sdnav::nets {

void configure_ddpg(AgentConfig& c) {
  c.decomposed_actor = false;       // one MLP on the whole state (actor_hidden, 64-64)
  c.critic_loss = CriticLoss::mse;  // eq. (6)
  c.decay_epsilon = false;          // OU(0.15, 0.2) at a constant scale
  c.epsilon_start = 1.0;
}

Algorithm ddpg_algorithm() { return {"ddpg", "DDPG", 0xFF7F0E /* orange */, configure_ddpg}; }

}  // namespace sdnav::nets
