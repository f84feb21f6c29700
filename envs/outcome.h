// How an episode ends: the world decides it (envs/uav_env.h), the reward pays for it
// (envs/reward.h), evaluation counts it.
#pragma once

#include <string_view>

namespace sdnav::envs {

enum class Outcome { none, success, collision, stray };
std::string_view to_string(Outcome outcome);
// The inverse of to_string; any other text throws naming the four names.
Outcome outcome_from_string(std::string_view text);

// What a collision hit (none when the step ended otherwise): evaluation counts each kind, since
// the ground, an obstacle and the world's boundary call for different remedies.
enum class Contact { none, ground, obstacle, boundary };
std::string_view to_string(Contact contact);
// The inverse of to_string; any other text throws naming the four names.
Contact contact_from_string(std::string_view text);

}  // namespace sdnav::envs
