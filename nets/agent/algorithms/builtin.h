// The library's algorithms, one file each (nets/agent/algorithm.h lists them).
#pragma once

#include "nets/agent/algorithm.h"

namespace sdnav::nets {

Algorithm sddpg_algorithm();       // sddpg.cpp
Algorithm ddpg_algorithm();        // ddpg.cpp
Algorithm td3_algorithm();         // td3.cpp
Algorithm sddpg_twin_algorithm();  // sddpg_twin.cpp

// DDPG's baseline settings, which TD3 starts from (ddpg.cpp).
void configure_ddpg(AgentConfig& c);
// TD3's critic side, which sddpg-twin puts on SDDPG-NAV (td3.cpp).
void take_td3_critic_side(AgentConfig& c);

}  // namespace sdnav::nets
