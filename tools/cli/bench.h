// The benchmark sub-commands of `sdnav bench`, one file each.
#pragma once

#include <CLI/CLI.hpp>

#include "tools/cli/commands.h"

namespace sdnav::cli {

}  // namespace sdnav::cli
