// A controller added the way any is: this one file, whose registration is the object at the
// bottom. Linked into sdnav's own main (tests/tools/CMakeLists.txt: sdnav_with_toys),
// it flies through `sdnav eval`, its series named and coloured, without a line elsewhere.
//
// "hover" holds the UAV where it starts: no speed, no turn, no climb. It never arrives and never
// hits anything, so every mission ends at the step limit: the test can tell it flew.
#include <memory>

#include "nets/controllers/controller_registry.h"
#include "nets/policies/policy.h"

namespace {

using namespace sdnav;

class HoverPolicy : public nets::Policy {
 public:
  envs::Action act(const envs::Observation& observation) override {
    envs::Action a{};
    a[0] = -1.0f;  // Δv at its most negative: a UAV at rest stays at rest (speeds clamp at 0)
    (void)observation;
    return a;
  }
  std::string series() const override { return "hover"; }
  nlohmann::json describe() const override { return {{"kind", "controller"}, {"name", "hover"}}; }
};

const nets::ControllerRegistration kHover({"hover", "Hover (toy)", 0x393B79, [](const envs::EnvConfig&) {
                                             return std::unique_ptr<nets::Policy>(std::make_unique<HoverPolicy>());
                                           }});

}  // namespace
