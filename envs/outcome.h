// How an episode ends: the world decides it (envs/uav_env.h), the reward pays for it
// (envs/reward.h), evaluation counts it.
#pragma once

#include <string_view>

namespace sdnav::envs {

enum class Outcome { none, success, collision, stray };
std::string_view to_string(Outcome outcome);
// The inverse of to_string; any other text throws naming the four names.
Outcome outcome_from_string(std::string_view text);

}  // namespace sdnav::envs
