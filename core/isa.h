// The instruction-set level this build was compiled for (CMake's SDNAV_ISA). It fixes Eigen's
// kernels (vector width, FMA), and so the bits of every result: machines of one level compute the
// same numbers, two levels do not (docs/regression.md). The other machine property that would
// enter, Eigen's cache sizes, is pinned by core/runtime.h.
#pragma once

namespace sdnav::core {

// "portable" (plain x86-64), "x86-64-v2", "x86-64-v3" or "x86-64-v4".
const char* isa_level();

}  // namespace sdnav::core
