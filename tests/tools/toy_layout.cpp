// A world layout added the way any is: this one file, whose registration is the object at the
// bottom. Linked into sdnav's own main with the toy controller (tests/tools/CMakeLists.txt), a
// config with "layout": "open" flies through `sdnav eval` without a line elsewhere.
//
// "open" holds no obstacle at all, whatever the density: the straight controller, which never
// looks at its range finders, arrives on every task, where in ENV-I's grid it hits some.
#include "envs/layouts.h"

namespace {

using namespace sdnav;

const envs::LayoutRegistration kOpen({"open", [](const envs::EnvConfig&, base::Rng&) { return envs::Field{}; },
                                      [](const envs::EnvConfig&) { return 0.0; }, {}});

}  // namespace
