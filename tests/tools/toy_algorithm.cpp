// An algorithm added the way any is: this one file, whose registration is the object at the
// bottom. Linked into sdnav's own main (tests/tools/CMakeLists.txt: sdnav_with_toys), `sdnav config`
// and `sdnav train --algo td3-ou` know it, and its model file and eval result name it, without a
// line elsewhere.
//
// "td3-ou" is TD3 exploring with DDPG's Ornstein-Uhlenbeck noise instead of its Gaussian.
#include "nets/agent/agent_config.h"

namespace {

using namespace sdnav;

const nets::AlgorithmRegistration kTd3Ou({"td3-ou", "TD3 + OU noise", 0x393B79, [](nets::AgentConfig& c) {
                                            nets::find_algorithm("td3")->configure(c);
                                            c.noise = nets::ExplorationNoise::ou;
                                          }});

}  // namespace
