// Reading a run directory's episodes.csv in tests: the columns that must repeat exactly.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace sdnav::nets::testing_support {

// episodes.csv without the wall_seconds column: everything a rerun or a resume must reproduce.
inline std::string episodes_without_wall_seconds(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace sdnav::nets::testing_support
