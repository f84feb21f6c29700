#include "envs/trajectory.h"

#include <cstdio>
#include <stdexcept>

#include "core/base/csv.h"
#include "core/base/files.h"

namespace sdnav::envs {
namespace {

TrajectoryRow row_of(const StepInfo& info, double reward) {
  return {info.step, info.uav, info.ranges, reward, info.outcome};
}

// Ten significant digits: a trajectory is for drawing and reports, not for reproducing a run.
std::string ten_digits(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

using Row = TrajectoryRow;

// A number of the row, reached through `at` (a member, a coordinate, a range reading), which
// takes the row const for writing and not for reading.
template <class Field>
base::Column<Row> number(std::string name, Field at) {
  return {std::move(name), [at](const Row& r) { return ten_digits(at(r)); },
          [at](const std::string& text, Row& r) { at(r) = base::number_in(text); }};
}

base::RecordTable<Row> make_table() {
  std::vector<base::Column<Row>> columns = {
      base::whole_column("step", &Row::step),
      number("x", [](auto& r) -> auto& { return r.uav.position.x; }),
      number("y", [](auto& r) -> auto& { return r.uav.position.y; }),
      number("z", [](auto& r) -> auto& { return r.uav.position.z; }),
      number("heading", [](auto& r) -> auto& { return r.uav.heading; }),
      number("speed", [](auto& r) -> auto& { return r.uav.speed; }),
      number("climb", [](auto& r) -> auto& { return r.uav.climb; })};
  for (int i = 0; i < kRangeFinderCount; ++i)
    columns.push_back(number("range_" + std::to_string(i), [i](auto& r) -> auto& { return r.ranges[i]; }));
  columns.push_back(number("reward", [](auto& r) -> auto& { return r.reward; }));
  columns.push_back({"event", [](const Row& r) { return std::string(to_string(r.event)); },
                     [](const std::string& text, Row& r) { r.event = outcome_from_string(text); }});
  return base::RecordTable<Row>(std::move(columns));
}

}  // namespace

const base::RecordTable<TrajectoryRow>& trajectory_table() {
  static const base::RecordTable<TrajectoryRow> table = make_table();
  return table;
}

void EpisodeRecorder::start(const ResetResult& reset) {
  rows_.clear();
  rows_.push_back(row_of(reset.info, 0.0));
}

void EpisodeRecorder::record(const StepResult& step) {
  if (rows_.empty()) throw std::runtime_error("EpisodeRecorder::record before start");
  rows_.push_back(row_of(step.info, step.reward));
}

double EpisodeRecorder::path_length() const {
  double length = 0;
  for (size_t i = 1; i < rows_.size(); ++i) length += norm(rows_[i].uav.position - rows_[i - 1].uav.position);
  return length;
}

double EpisodeRecorder::total_reward() const {
  double total = 0;
  for (const auto& row : rows_) total += row.reward;
  return total;
}

std::string trajectory_csv_header() { return trajectory_table().header() + "\n"; }

std::string trajectory_to_csv(const std::vector<TrajectoryRow>& rows) { return trajectory_table().text(rows); }

void write_trajectory_csv(const std::string& path, const std::vector<TrajectoryRow>& rows) {
  base::write_file_atomic(path, trajectory_to_csv(rows));
}

std::vector<TrajectoryRow> read_trajectory_csv(const std::string& path) {
  return trajectory_table().read_rows(base::csv_lines(base::read_file_bytes(path)), "trajectory.csv '" + path + "'");
}

}  // namespace sdnav::envs
