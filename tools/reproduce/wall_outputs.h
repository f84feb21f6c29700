// The walls worlds' outputs of a reproduce folder (beyond the paper: docs/paper-notes.md, "Worlds of
// walls"), beside the paper's, which stay as they are:
//   tables/walls.md|csv        every policy in each walls world (Table III's layout)
//   figures/walls_flights.png  one task per walls world flown by every policy (top views, and a
//                              projected 3-D view of the first): the first recorded mission in
//                              which apf did not arrive, chosen by apf's flight alone
// A folder without walls evaluations (the tiny and quick budgets) gets none of them, and no index entry.
#pragma once

#include <filesystem>
#include <vector>

#include "tools/reproduce/paper_outputs.h"

namespace sdnav::tools {

std::vector<IndexEntry> write_wall_outputs(const std::filesystem::path& root, const std::filesystem::path& out,
                                           const OutputOptions& options = {});

// The recorded mission of `env` the figure shows: the first in which apf did not arrive, else 0
// (-1 when apf's flights were not recorded).
int shown_wall_mission(const std::filesystem::path& root, const std::string& env);

}  // namespace sdnav::tools
