// What a policy carries from one step to the next that the world does not have to.
//
// A memoryless actor sees only the present observation; in a dead end it may turn one way and then
// back, step after step. With `previous_action` the actor's input (and the critic's) is the
// observation as the actor sees it (nets/observation_mapping.h) followed by the action the policy
// sent at the previous step: the actor's own output in [-1, 1]^3 (before the action mapping), zeros
// at a mission's first step. In the SDDPG-NAV actor the two sub-networks read their observation
// blocks as before and the global network reads the whole input row, so the previous action
// enters where the branches' outputs are combined (docs/paper-notes.md, "Learning recipe").
//
// Like ActionMapping it is the policy's, not the world's: the trainer builds the rows the agent
// sees (the replay buffer holds them, so the critic and its target see them too), the model file
// records it (`actor_memory` metadata), eval and Python keep one per flight and reset it at each
// mission's start, and `sdnav act` and tools/read_model.py, which keep nothing between rows, read
// it as the row's last columns; the world's observation stays the paper's.
#pragma once

#include <array>
#include <vector>

#include "core/base/names.h"
#include "envs/observation.h"

namespace sdnav::nets {

enum class ActorMemory { none, previous_action };
// The words a config file and a model file use (agent.actor_memory, the `actor_memory` metadata).
inline constexpr base::NameTable<ActorMemory, 2> kActorMemoryNames{
    {{"none", ActorMemory::none}, {"previous_action", ActorMemory::previous_action}}};

// The columns an actor's input row has: the observation's, then the memory's.
int actor_input_width(ActorMemory memory);

// One flight's memory: reset at a mission's start, told every action the policy sends.
class FlightMemory {
 public:
  explicit FlightMemory(ActorMemory kind = ActorMemory::none) : kind_(kind) {}

  ActorMemory kind() const { return kind_; }
  int input_width() const { return actor_input_width(kind_); }
  void reset() { previous_action_ = {}; }
  // The actor's input row: `seen` (the observation as the actor sees it), then what is remembered.
  std::vector<float> input_row(const envs::Observation& seen) const;
  // `action` (the actor's output in [-1, 1]^3) was sent this step.
  void remember(const envs::Action& action) { previous_action_ = action; }

 private:
  ActorMemory kind_;
  envs::Action previous_action_{};
};

}  // namespace sdnav::nets
