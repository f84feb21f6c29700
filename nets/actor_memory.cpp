#include "nets/actor_memory.h"

namespace sdnav::nets {

int actor_input_width(ActorMemory memory) {
  return envs::kObservationSize + (memory == ActorMemory::previous_action ? envs::kActionSize : 0);
}

std::vector<float> FlightMemory::input_row(const envs::Observation& seen) const {
  std::vector<float> row(seen.begin(), seen.end());
  if (kind_ == ActorMemory::previous_action) row.insert(row.end(), previous_action_.begin(), previous_action_.end());
  return row;
}

}  // namespace sdnav::nets
