#include "nets/run_directory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/base/csv.h"
#include "core/base/files.h"
#include "core/base/number_text.h"
#include "core/isa.h"
#include "nets/model_file.h"

namespace sdnav::nets {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCheckpointFormat = "sdnav-checkpoint";
constexpr const char* kCheckpointVersion = "1";
// The checkpoint's record of episodes.csv: core's content checksum of the file's bytes.
constexpr const char* kEpisodesDigestKey = "episodes_csv";

std::string episodes_digest(std::string_view csv) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(core::fnv1a64(csv)));
  return std::string(core::kChecksumPrefix) + hex;
}

// The run's checkpoint files, oldest first (their names sort by episode).
std::vector<fs::path> list_checkpoints(const std::string& dir) {
  std::vector<fs::path> all;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".ckpt") all.push_back(entry.path());
  std::sort(all.begin(), all.end());
  return all;
}

// A checkpoint of another instruction-set level is intact but must not be resumed from: the rest
// of the run would follow that level's arithmetic and differ from an uninterrupted run. Unlike a
// damaged checkpoint it is not skipped (an older one has the same level).
class OtherLevelCheckpoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The columns of an episodes.csv, found by the names of its header.
class EpisodeColumns {
 public:
  explicit EpisodeColumns(const std::vector<std::string>& header) : width_(header.size()) {
    const auto column = [&](const std::string& name) -> std::optional<size_t> {
      const auto it = std::find(header.begin(), header.end(), name);
      return it == header.end() ? std::nullopt : std::optional<size_t>(it - header.begin());
    };
    for (const char* name : kRequired) {
      const auto at = column(name);
      if (!at) throw std::runtime_error(std::string("no '") + name + "' column in the header");
      required_.push_back(*at);
    }
    for (const auto& [name, term] : envs::kRewardTerms) terms_.push_back(column("return_" + std::string(name)));
  }

  // Throws saying what is wrong with the row (its caller says where it is).
  EpisodeRecord record(const std::vector<std::string>& fields) const {
    if (fields.size() != width_)
      throw std::runtime_error("episodes.csv row has " + std::to_string(fields.size()) + " fields, not " +
                               std::to_string(width_));
    const auto number = [&](size_t column) {
      const std::optional<double> v = base::number_field(fields[column]);
      if (!v) throw std::runtime_error("episodes.csv row is not a number where one belongs");
      return *v;
    };
    const auto whole = [&](size_t column) {
      const double v = number(column);
      if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
        throw std::runtime_error("episodes.csv row is not a whole number where one belongs");
      return static_cast<int>(v);
    };
    EpisodeRecord r;
    r.episode = whole(required_[0]);
    r.episode_return = number(required_[1]);
    r.steps = whole(required_[2]);
    r.outcome = envs::outcome_from_string(fields[required_[3]]);
    r.final_distance = number(required_[4]);
    r.epsilon = number(required_[5]);
    r.critic_loss = number(required_[6]);
    r.actor_loss = number(required_[7]);
    r.wall_seconds = number(required_[8]);
    size_t t = 0;
    for (const auto& [name, term] : envs::kRewardTerms) {
      if (terms_[t]) r.return_terms.*term = number(*terms_[t]);
      ++t;
    }
    return r;
  }

 private:
  static constexpr const char* kRequired[] = {"episode",    "return",      "steps",      "outcome",     "final_distance",
                                              "epsilon",    "critic_loss", "actor_loss", "wall_seconds"};
  size_t width_;
  std::vector<size_t> required_;              // kRequired's columns
  std::vector<std::optional<size_t>> terms_;  // return_<term>, per envs::kRewardTerms
};

// The text up to its last newline (none: nothing): what a reader may take while a row is being appended.
std::string_view complete_lines(std::string_view text) { return text.substr(0, text.rfind('\n') + 1); }

const EpisodeColumns& current_columns() {
  static const EpisodeColumns columns(base::split_fields(EpisodeRecord::csv_header()));
  return columns;
}

}  // namespace

std::string RunDirectory::checkpoint_path(int episodes) const {
  char name[64];
  std::snprintf(name, sizeof name, "/episode-%07d.ckpt", episodes);
  return checkpoint_dir() + name;
}

std::string EpisodeRecord::csv_header() {
  std::string header = "episode,return,steps,outcome,final_distance,epsilon,critic_loss,actor_loss";
  for (const auto& [name, term] : envs::kRewardTerms) {
    header += ",return_";
    header += name;
  }
  return header + ",wall_seconds";
}

std::string EpisodeRecord::csv_row() const {
  std::ostringstream row;
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.3f", wall_seconds);
  row << episode << ',' << base::json_text(episode_return) << ',' << steps << ',' << envs::to_string(outcome) << ','
      << base::json_text(final_distance) << ',' << base::json_text(epsilon) << ',' << base::json_text(critic_loss) << ','
      << base::json_text(actor_loss);
  for (const auto& [name, term] : envs::kRewardTerms) row << ',' << base::json_text(return_terms.*term);
  row << ',' << wall;
  return row.str();
}

EpisodeRecord EpisodeRecord::from_csv_row(const std::string& row) {
  try {
    return current_columns().record(base::split_fields(row));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + ": " + row);
  }
}

std::vector<EpisodeRecord> read_episodes_csv(const std::string& path) {
  const std::string text = base::read_file_bytes(path);
  const std::vector<base::CsvLine> lines = base::csv_lines(complete_lines(text));
  std::vector<EpisodeRecord> out;
  if (lines.empty()) return out;
  const base::CsvLine* at = &lines.front();
  try {
    const EpisodeColumns columns(at->fields);
    for (size_t i = 1; i < lines.size(); ++i) {
      at = &lines[i];
      out.push_back(columns.record(at->fields));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + " line " + std::to_string(at->number) + ": " + e.what());
  }
  return out;
}

RunDirectory::RunDirectory(std::string root) : root_(std::move(root)) {}

void RunDirectory::create() const { fs::create_directories(checkpoint_dir()); }

base::FolderLock RunDirectory::lock_for_writing() const {
  base::FolderLock lock(root_, "train");
  // A writer killed mid-write left its temporary (a checkpoint's is as large as the checkpoint).
  for (const std::string& dir : {root_, checkpoint_dir()}) base::remove_leftover_temporaries(dir);
  return lock;
}

void RunDirectory::require_config(const RunConfig& config) const {
  if (!fs::exists(config_path())) return;
  if (RunConfig::load(config_path()).to_json() != config.to_json())
    throw std::runtime_error("cannot resume " + root_ + ": its config.json differs from this run's settings");
}

void RunDirectory::write_config(const RunConfig& config) const {
  base::write_file_atomic(config_path(), config.to_json().dump(2) + "\n");
}

void RunDirectory::write_build_info() const {
  const nlohmann::json build = {{"isa_level", core::isa_level()}, {"source_revision", source_revision()}};
  base::write_file_atomic(root_ + "/build.json", build.dump(2) + "\n");
}

void RunDirectory::start_episodes() const { base::write_file_atomic(episodes_path(), EpisodeRecord::csv_header() + "\n"); }

void RunDirectory::append_episode(const EpisodeRecord& record) const {
  base::append_to_file(episodes_path(), record.csv_row() + "\n");
}

int RunDirectory::episode_rows() const {
  if (!fs::exists(episodes_path())) return 0;
  const size_t lines = base::csv_lines(complete_lines(base::read_file_bytes(episodes_path()))).size();
  return lines > 0 ? static_cast<int>(lines) - 1 : 0;  // the header
}

void RunDirectory::write_checkpoint(core::TensorFile state, int episodes, int keep) const {
  state.metadata["format"] = kCheckpointFormat;
  state.metadata["format_version"] = kCheckpointVersion;
  state.metadata["isa_level"] = core::isa_level();
  state.metadata["episodes_done"] = std::to_string(episodes);
  // What episodes.csv held when this state was saved: a resume refuses a file edited since.
  state.metadata[kEpisodesDigestKey] = episodes_digest(base::read_file_bytes(episodes_path()));
  core::write_safetensors_atomic(checkpoint_path(episodes), state);

  // Keep the newest few: each one holds the whole replay buffer.
  const std::vector<fs::path> all = list_checkpoints(checkpoint_dir());
  for (size_t i = 0; i + keep < all.size(); ++i) fs::remove(all[i]);
}

// The header and the first `rows` episodes of episodes.csv, as they stand in the file (the rows
// after a checkpoint are computed again identically), with their records.
std::string RunDirectory::kept_episodes_text(int rows, std::vector<EpisodeRecord>& records) const {
  const std::string text = fs::exists(episodes_path()) ? base::read_file_bytes(episodes_path()) : "";
  std::string kept = EpisodeRecord::csv_header() + "\n";
  size_t from = text.find('\n');  // after the file's own header
  for (int i = 0; i < rows; ++i) {
    const size_t end = from == std::string::npos ? from : text.find('\n', from + 1);
    if (end == std::string::npos)
      throw std::runtime_error(episodes_path() + " has fewer than the checkpoint's " + std::to_string(rows) +
                               " complete rows");
    const std::string line = text.substr(from + 1, end - from - 1);
    kept += line + "\n";
    records.push_back(EpisodeRecord::from_csv_row(line));
    from = end;
  }
  return kept;
}

std::optional<RunDirectory::Resumed> RunDirectory::resume(const std::function<void(const core::TensorFile&)>& restore) const {
  const std::vector<fs::path> all = fs::is_directory(checkpoint_dir()) ? list_checkpoints(checkpoint_dir())
                                                                         : std::vector<fs::path>{};
  std::vector<std::string> skipped;
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      const core::TensorFile file = core::read_safetensors(it->string());
      if (file.meta("format") != kCheckpointFormat || file.meta("format_version") != kCheckpointVersion)
        throw std::runtime_error("not an sdnav checkpoint of version " + std::string(kCheckpointVersion));
      // Checkpoints from before levels were recorded carry none and are taken as they are.
      const auto level = file.metadata.find("isa_level");
      if (level != file.metadata.end() && level->second != core::isa_level())
        throw OtherLevelCheckpoint("cannot resume " + root_ + ": " + it->filename().string() +
                                   " was written at instruction-set level " + level->second + " and this build is " +
                                   core::isa_level() +
                                   ", so the rest of the run would not be bit-identical; resume with a build "
                                   "configured -DSDNAV_ISA=" + level->second);
      restore(file);
      Resumed resumed;
      resumed.episodes = std::stoi(file.meta("episodes_done"));
      const std::string kept = kept_episodes_text(resumed.episodes, resumed.records);  // throws for a file with fewer rows
      // Checkpoints from before the digest was recorded carry none and are taken as they are.
      const auto digest = file.metadata.find(kEpisodesDigestKey);
      if (digest != file.metadata.end() && digest->second != episodes_digest(kept))
        throw std::runtime_error("episodes.csv's first " + std::to_string(resumed.episodes) +
                                 " rows are not the ones it recorded (edited or replaced since)");
      base::write_file_atomic(episodes_path(), kept);
      for (const std::string& s : skipped) std::fprintf(stderr, "sdnav: skipped checkpoint %s\n", s.c_str());
      return resumed;
    } catch (const OtherLevelCheckpoint&) {
      throw;
    } catch (const std::exception& e) {
      skipped.push_back(it->filename().string() + ": " + e.what());
    }
  }
  if (!all.empty())
    throw std::runtime_error("cannot resume " + root_ + ": none of its " + std::to_string(all.size()) +
                             " checkpoints restores (newest " + skipped.front() +
                             "); nothing was changed — remove checkpoints/ to start the run afresh");
  return std::nullopt;
}

}  // namespace sdnav::nets
