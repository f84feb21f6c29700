#include "core/isa.h"

#include <unistd.h>

#include <cstring>

#ifndef SDNAV_ISA_LEVEL
#error "SDNAV_ISA_LEVEL is set by the top CMakeLists.txt"
#endif

namespace sdnav::core {

const char* isa_level() { return SDNAV_ISA_LEVEL; }

namespace {

// A binary of a wider level on an older CPU would die of SIGILL somewhere; this runs before any
// other constructor of the program (priority 101) and is compiled for plain x86-64 itself, so
// such a CPU gets one line instead.
__attribute__((constructor(101), target("arch=x86-64"))) void refuse_a_cpu_below_the_build_level() {
  __builtin_cpu_init();
  bool runs = true;
#if !defined(__clang__)  // clang 14 knows no level names; what it builds here (the fuzzers) is portable
  const char* level = SDNAV_ISA_LEVEL;
  if (std::strcmp(level, "x86-64-v2") == 0) runs = __builtin_cpu_supports("x86-64-v2");
  if (std::strcmp(level, "x86-64-v3") == 0) runs = __builtin_cpu_supports("x86-64-v3");
  if (std::strcmp(level, "x86-64-v4") == 0) runs = __builtin_cpu_supports("x86-64-v4");
#endif
  if (runs) return;
  static const char message[] =
      "sdnav: error: this build is for " SDNAV_ISA_LEVEL " and this CPU lacks some of its instructions; "
      "rebuild on this machine (cmake -DSDNAV_ISA=auto) or with -DSDNAV_ISA=portable\n";
  (void)!write(STDERR_FILENO, message, sizeof message - 1);
  _exit(1);
}

}  // namespace
}  // namespace sdnav::core
