// trajectory.csv: one row per state of an episode, row 0 the start:
//   step,x,y,z,heading,speed,climb,range_0,...,range_11,reward,event
// ranges in metres, heading in radians, reward the step's total (0 at row 0),
// event none | success | collision | stray (the outcome the step ended with). The columns are one
// table, trajectory_table(): the writer, the reader (which finds columns by the header's names) and
// the tests go through it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/base/record_table.h"
#include "envs/uav_env.h"

namespace sdnav::envs {

struct TrajectoryRow {
  int step = 0;
  UavState uav;
  std::array<double, kRangeFinderCount> ranges{};
  double reward = 0;
  Outcome event = Outcome::none;
};

// Collects the rows of one episode from what reset() and step() return.
class EpisodeRecorder {
 public:
  void start(const ResetResult& reset);  // clears and records row 0
  void record(const StepResult& step);
  const std::vector<TrajectoryRow>& rows() const { return rows_; }
  double path_length() const;            // m, sum of the 3-D moves
  double total_reward() const;

 private:
  std::vector<TrajectoryRow> rows_;
};

const base::RecordTable<TrajectoryRow>& trajectory_table();
std::string trajectory_csv_header();  // with its newline
std::string trajectory_to_csv(const std::vector<TrajectoryRow>& rows);
void write_trajectory_csv(const std::string& path, const std::vector<TrajectoryRow>& rows);  // atomic
// Throws naming the line and column of a malformed row, or the column the header lacks.
std::vector<TrajectoryRow> read_trajectory_csv(const std::string& path);

}  // namespace sdnav::envs
