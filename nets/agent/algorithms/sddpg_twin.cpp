// SDDPG-NAV + twin critics, a variant of the paper's algorithm: its decomposed actor, loss and
// decayed noise (sddpg.cpp) with TD3's critic side (td3.cpp), which separates the two ideas the
// paper compares. A variant has a name of its own, so its runs, models and results never join the
// paper's algorithm's rows.
#include "nets/agent/agent_config.h"
#include "nets/agent/algorithms/builtin.h"

namespace sdnav::nets {

Algorithm sddpg_twin_algorithm() {
  return {"sddpg-twin", "SDDPG-NAV + twin critics", 0xE377C2 /* pink */, take_td3_critic_side};
}

}  // namespace sdnav::nets
