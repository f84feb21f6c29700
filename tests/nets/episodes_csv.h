// Reading a run directory in tests: what must repeat exactly when a run is made again, resumed,
// or made beside other runs.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "nets/training/episode_record.h"

namespace sdnav::nets::testing_support {

// episodes.csv without the wall_seconds column (found in the column table): everything a rerun or
// a resume must reproduce.
inline std::string episodes_without_wall_seconds(const std::filesystem::path& csv) {
  const std::vector<EpisodeColumn>& columns = episode_columns();
  const auto wall = static_cast<size_t>(
      std::find_if(columns.begin(), columns.end(), [](const EpisodeColumn& c) { return c.name == "wall_seconds"; }) -
      columns.begin());
  std::ifstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (size_t i = 0, written = 0; std::getline(fields, field, ','); ++i)
      if (i != wall) out += (written++ ? "," : "") + field;
    out += "\n";
  }
  return out;
}

// Every entry of a run folder, sorted, with each file's bytes; episodes.csv without wall_seconds
// and checkpoints by name alone (they record the wall time too).
inline std::vector<std::string> run_folder_without_wall_time(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = std::filesystem::relative(e.path(), dir).string();
    if (e.is_directory() || e.path().extension() == ".ckpt") {
      out.push_back(name);
    } else if (e.path().filename() == "episodes.csv") {
      out.push_back(name + ": " + episodes_without_wall_seconds(e.path()));
    } else {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      out.push_back(name + ": " + bytes.str());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sdnav::nets::testing_support
