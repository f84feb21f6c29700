#include "envs/trajectory.h"

#include <cstdio>
#include <optional>
#include <stdexcept>

#include "core/base/csv.h"
#include "core/base/files.h"

namespace sdnav::envs {
namespace {

TrajectoryRow row_of(const StepInfo& info, double reward) {
  return {info.step, info.uav, info.ranges, reward, info.outcome};
}

constexpr int kColumns = 7 + kRangeFinderCount + 2;

}  // namespace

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

std::string trajectory_csv_header() {
  std::string h = "step,x,y,z,heading,speed,climb";
  for (int i = 0; i < kRangeFinderCount; ++i) h += ",range_" + std::to_string(i);
  return h + ",reward,event\n";
}

std::string trajectory_to_csv(const std::vector<TrajectoryRow>& rows) {
  std::string out = trajectory_csv_header();
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.10g", v);
    out += buf;
  };
  for (const TrajectoryRow& r : rows) {
    out += std::to_string(r.step);
    for (double v : {r.uav.position.x, r.uav.position.y, r.uav.position.z, r.uav.heading, r.uav.speed, r.uav.climb})
      put(v);
    for (double v : r.ranges) put(v);
    put(r.reward);
    out += ",";
    out += to_string(r.event);
    out += "\n";
  }
  return out;
}

void write_trajectory_csv(const std::string& path, const std::vector<TrajectoryRow>& rows) {
  base::write_file_atomic(path, trajectory_to_csv(rows));
}

std::vector<TrajectoryRow> read_trajectory_csv(const std::string& path) {
  const std::vector<base::CsvLine> lines = base::csv_lines(base::read_file_bytes(path));
  const std::vector<std::string> header = base::split_fields(trajectory_csv_header().substr(0, trajectory_csv_header().size() - 1));
  if (lines.empty() || lines.front().number != 1 || lines.front().fields != header)
    throw std::runtime_error("trajectory.csv '" + path + "': header must be " + trajectory_csv_header());
  std::vector<TrajectoryRow> rows;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string>& cells = lines[i].fields;
    const std::string where = "trajectory.csv '" + path + "' line " + std::to_string(lines[i].number);
    if (static_cast<int>(cells.size()) != kColumns)
      throw std::runtime_error(where + ": must have " + std::to_string(kColumns) + " columns, got " +
                               std::to_string(cells.size()));
    std::vector<double> v(kColumns - 1);
    for (int c = 0; c < kColumns - 1; ++c) {
      const std::optional<double> number = base::number_field(cells[c]);
      if (!number) throw std::runtime_error(where + " column " + std::to_string(c + 1) + ": not a number: '" + cells[c] + "'");
      v[c] = *number;
    }
    TrajectoryRow r;
    r.step = static_cast<int>(v[0]);
    r.uav = {{v[1], v[2], v[3]}, v[4], v[5], v[6]};
    for (int k = 0; k < kRangeFinderCount; ++k) r.ranges[k] = v[7 + k];
    r.reward = v[7 + kRangeFinderCount];
    r.event = outcome_from_string(cells.back());
    rows.push_back(r);
  }
  return rows;
}

}  // namespace sdnav::envs
