// A memory kind added the way any is: this one file, whose registration is the object at the
// bottom. Linked into sdnav's own main (tests/tools/CMakeLists.txt: sdnav_with_toys), an agent
// trains with it (`agent.actor_memory` "step_count"), its model file records it, and `sdnav eval`
// and `sdnav act --episodes` fly it, without a line elsewhere.
//
// "step_count" remembers how many steps the flight has taken, a quarter per step (exact in a
// float, so a states CSV can spell the same column): one column, 0 at a mission's first step.
#include <memory>

#include "nets/memory/actor_memory.h"

namespace {

using namespace sdnav;

class StepCount final : public nets::Memory {
 public:
  void reset() override { steps_ = 0; }
  void append_to(std::vector<float>& row) const override { row.push_back(0.25f * static_cast<float>(steps_)); }
  void remember(const envs::Observation&, const envs::Action&) override { ++steps_; }
  std::unique_ptr<nets::Memory> clone() const override { return std::make_unique<StepCount>(*this); }

 private:
  int steps_ = 0;
};

const nets::MemoryKindRegistration kStepCount({"step_count", 1, [](const envs::EnvConfig&) {
                                                 return std::unique_ptr<nets::Memory>(std::make_unique<StepCount>());
                                               }});

}  // namespace
