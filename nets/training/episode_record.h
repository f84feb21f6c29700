// One finished training episode, and episodes.csv, the file of them a run folder keeps
// (nets/training/run_directory.h).
//
// The file's columns are one table, episode_table() (core/base/record_table.h): the header, the
// writer, the reader and the tests all go through it, so a column is added in one place. Two
// layouts are read:
//   layout 2 (written now)  every column of episode_columns()
//   layout 1                without the return_<term> columns (runs trained before the return was
//                           split into its reward terms); those terms read as 0
// Columns are found by the header's names; any other header is refused naming the missing column.
#pragma once

#include <string>
#include <vector>

#include "core/base/record_table.h"

#include "envs/outcome.h"
#include "envs/reward.h"

namespace sdnav::nets {

struct EpisodeRecord {
  int episode = 0;  // 1-based
  double episode_return = 0;
  envs::RewardTerms return_terms;  // each reward term summed over the episode: what the return is made of
  int steps = 0;
  envs::Outcome outcome = envs::Outcome::none;
  double final_distance = 0;
  double epsilon = 0;      // the value used during this episode
  double critic_loss = 0;  // mean over the episode's updates (0 before learning starts)
  double actor_loss = 0;
  double wall_seconds = 0;  // since the run first started, summed over resumes

  static std::string csv_header();
  std::string csv_row() const;
  // One row in csv_header()'s layout; throws naming a malformed row.
  static EpisodeRecord from_csv_row(const std::string& row);
};

// The columns of episodes.csv, in file order: episode, return, steps, outcome, final_distance,
// epsilon, critic_loss, actor_loss, return_<term> per envs::kRewardTerms (absent in layout 1),
// wall_seconds (three decimals: the one column that differs between two runs of the same seed).
using EpisodeColumn = base::Column<EpisodeRecord>;
const base::RecordTable<EpisodeRecord>& episode_table();
inline const std::vector<EpisodeColumn>& episode_columns() { return episode_table().columns(); }

// Every row of an episodes.csv (either layout); throws naming the file and line of a bad row. A
// last line without its newline is a row being appended (or one a crash cut) and is not read.
std::vector<EpisodeRecord> read_episodes_csv(const std::string& path);
// The complete rows after the header, without reading them: how far a run got.
int episodes_csv_rows(const std::string& path);

}  // namespace sdnav::nets
