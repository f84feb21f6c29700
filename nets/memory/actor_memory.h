// What a policy carries from one step to the next that the world does not have to: the seam for
// policies with state.
//
// A memoryless actor sees only the present observation; in a dead end it may turn one way and then
// back, step after step. A memory kind adds `width` columns after the observation to the actor's
// input (and the critic's): what one flight's Memory holds, reset at the mission's start and told
// every step's observation and the action sent. In the SDDPG-NAV actor the two sub-networks read
// their observation blocks as before and the global network reads the whole input row, so the
// memory enters where the branches' outputs are combined (docs/paper-notes.md, "Learning recipe").
//
// The kinds by name: "none", "previous_action" (the actor's own output in [-1, 1]^3 at the
// previous step, zeros at a mission's first) and "local_map", "local_map_wide", "local_map_coarse",
// "local_map_goal" (nets/memory/local_map_memory.h: occupied and visited cells around the UAV) are
// the library's; another is one file that defines its Memory and a MemoryKind, and one
// MemoryKindRegistration object (tests/tools/toy_memory.cpp).
//
// A recurrent actor (agent.actor_recurrent_width, nets/agent/network.h) keeps one more thing per
// flight: its state, the GRU's output at the previous step (zeros at a mission's first), which
// follows the memory's columns in the row and is what the actor hands back with each action.
//
// Like ActionMapping it is the policy's, not the world's: the trainer builds the rows the agent
// sees (the replay buffer holds them, so the critic and its target see them too), the model file
// records the kind and its width (`actor_memory`, `actor_memory_width`; a kind this build does not
// know is refused in one line), eval, `sdnav act --episodes` and Python keep one memory per
// flight and reset it at each mission's start; the world's observation stays the paper's.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "envs/env_config.h"
#include "envs/observation.h"

namespace sdnav::nets {

// One flight's memory.
class Memory {
 public:
  virtual ~Memory() = default;
  virtual void reset() = 0;  // a mission's start
  // Appends its columns (the kind's width) to the actor's input row.
  virtual void append_to(std::vector<float>& row) const = 0;
  // This step's world observation and the actor's output sent on it (in [-1, 1]^3).
  virtual void remember(const envs::Observation& observation, const envs::Action& action) = 0;
  virtual std::unique_ptr<Memory> clone() const = 0;
};

struct MemoryKind {
  std::string name;  // agent.actor_memory and the model file's actor_memory
  int width = 0;     // columns after the observation
  // A flight's memory for a world of these scales (an observation's meaning in metres and
  // radians); empty for "none".
  std::function<std::unique_ptr<Memory>(const envs::EnvConfig& world)> make;
};

// The library's own: none, previous_action, local_map, local_map_wide, local_map_coarse,
// local_map_goal.
std::vector<MemoryKind> builtin_memory_kinds();
// Adds a kind after the built-in ones; throws naming it when the name is taken or empty.
void register_memory_kind(MemoryKind kind);
const MemoryKind* find_memory_kind(std::string_view name);  // nullptr when unknown
// "none, previous_action": for messages that list what is known.
std::string memory_kind_choices();

// The columns a memory kind adds, and those an actor's input row has (the observation's, then the
// memory's). Both throw naming the known kinds for an unknown one.
int memory_width(std::string_view memory);
int actor_input_width(std::string_view memory);

// Registers a memory kind when a program starts: one object at namespace scope in its file.
struct MemoryKindRegistration {
  explicit MemoryKindRegistration(MemoryKind kind) { register_memory_kind(std::move(kind)); }
};

// One flight's memory of a kind, by value: copies remember independently.
class FlightMemory {
 public:
  // `world`: the scales its observations have (the trained world's, for a model's memory);
  // `state_width`: a recurrent actor's state, 0 for an actor without one.
  explicit FlightMemory(std::string_view kind = "none", const envs::EnvConfig& world = {}, int state_width = 0);
  FlightMemory(const FlightMemory& other);
  FlightMemory& operator=(const FlightMemory& other);
  FlightMemory(FlightMemory&&) noexcept = default;
  FlightMemory& operator=(FlightMemory&&) noexcept = default;

  const std::string& kind() const { return kind_.name; }
  int input_width() const { return envs::kObservationSize + kind_.width + static_cast<int>(state_.size()); }
  int state_width() const { return static_cast<int>(state_.size()); }
  void reset();
  // The actor's input row: `seen` (the observation as the actor sees it), then what is remembered,
  // then the actor's state.
  std::vector<float> input_row(const envs::Observation& seen) const;
  // This step's world observation, `action` (the actor's output in [-1, 1]^3) sent on it and the
  // actor's next state (state_width() floats; ignored without one).
  void remember(const envs::Observation& observation, const envs::Action& action, std::span<const float> state = {});

 private:
  MemoryKind kind_;                 // a copy: the registry's list may grow
  std::unique_ptr<Memory> memory_;  // null for "none"
  std::vector<float> state_;        // a recurrent actor's, zeros at a mission's start
};

}  // namespace sdnav::nets
