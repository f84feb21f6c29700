#include "nets/training/run_directory.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "core/base/csv.h"
#include "core/base/files.h"
#include "core/base/number_text.h"
#include "core/base/record_table.h"
#include "core/isa.h"
#include "core/state_reader.h"
#include "nets/policies/model_file.h"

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

// An entry every checkpoint of this build holds (the level, episodes.csv's checksum). Checkpoints
// of the early version-1 builds that lacked one are refused, not guessed at: a run is resumed by
// the build that started it.
const std::string& required_entry(const core::TensorFile& file, const std::string& key) {
  const auto it = file.metadata.find(key);
  if (it == file.metadata.end())
    throw std::runtime_error("no '" + key + "' entry: a checkpoint of an early version-" + kCheckpointVersion +
                             " build, which this build does not resume from");
  return it->second;
}

}  // namespace

std::string RunDirectory::checkpoint_path(int episodes) const {
  char name[64];
  std::snprintf(name, sizeof name, "/episode-%07d.ckpt", episodes);
  return checkpoint_dir() + name;
}

RunDirectory::RunDirectory(std::string root) : root_(std::move(root)) {}

void RunDirectory::create() const { fs::create_directories(checkpoint_dir()); }

base::FolderLock RunDirectory::lock_for_writing() const {
  base::FolderLock lock(root_, "train");
  // A writer killed mid-write left its temporary (a checkpoint's is as large as the checkpoint).
  for (const std::string& dir : {root_, checkpoint_dir()}) base::remove_leftover_temporaries(dir);
  return lock;
}

std::optional<std::string> RunDirectory::run_held() const {
  const int rows = episode_rows();
  const std::vector<fs::path> checkpoints =
      fs::is_directory(checkpoint_dir()) ? list_checkpoints(checkpoint_dir()) : std::vector<fs::path>{};
  const std::string episodes = std::to_string(rows) + (rows == 1 ? " episode" : " episodes");
  if (fs::exists(model_path())) return "a finished run of " + episodes;
  if (!checkpoints.empty()) {
    const std::string newest = checkpoints.back().stem().string();  // episode-NNNNNNN
    return "an interrupted run: " + episodes + ", checkpoints up to episode " +
           std::to_string(std::stoi(newest.substr(newest.find('-') + 1)));
  }
  if (rows > 0) return "an interrupted run: " + episodes + " and no checkpoint";
  if (fs::exists(config_path())) return "a run's config.json and no episode";
  return std::nullopt;
}

void RunDirectory::remove_run() const {
  for (const std::string& file :
       {config_path(), root_ + "/build.json", episodes_path(), model_path(), validation_path(), best_model_path()})
    fs::remove(file);
  if (fs::is_directory(checkpoint_dir()))
    for (const fs::path& checkpoint : list_checkpoints(checkpoint_dir())) fs::remove(checkpoint);
}

void RunDirectory::require_config(const RunConfig& config) const {
  if (!fs::exists(config_path())) return;
  const nlohmann::json recorded = RunConfig::load(config_path()).to_json(), wanted = config.to_json();
  const nlohmann::json patch = nlohmann::json::diff(recorded, wanted);
  if (patch.empty()) return;
  // The first difference, as a dotted key with the folder's value and this run's.
  const nlohmann::json::json_pointer at(patch[0]["path"].get<std::string>());
  const auto value_in = [&](const nlohmann::json& j) { return j.contains(at) ? j.at(at).dump() : std::string("absent"); };
  std::string key = at.to_string().substr(1);
  std::replace(key.begin(), key.end(), '/', '.');
  throw std::runtime_error("cannot resume " + root_ + ": its config.json has " + key + " " + value_in(recorded) +
                           " and this run's settings " + value_in(wanted) +
                           " (resume with its settings, or start over with --overwrite)");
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

namespace {

// validation.csv's columns: episode, success, collision, stray (the rates as std::to_chars writes them).
const base::RecordTable<RunDirectory::Validation>& validation_table() {
  using V = RunDirectory::Validation;
  const auto rate = [](const char* name, double V::*field) {
    return base::Column<V>{name, [field](const V& v) { return base::shortest_text(v.*field); },
                           [field](const std::string& text, V& v) { v.*field = base::number_in(text); }};
  };
  static const base::RecordTable<V> table(
      {base::whole_column("episode", &V::episode), rate("success", &V::success), rate("collision", &V::collision),
       rate("stray", &V::stray)});
  return table;
}

}  // namespace

void RunDirectory::start_validation() const {
  base::write_file_atomic(validation_path(), validation_table().header() + "\n");
}

void RunDirectory::append_validation(const Validation& row) const {
  base::append_to_file(validation_path(), validation_table().row(row) + "\n");
}

std::vector<RunDirectory::Validation> RunDirectory::validations() const {
  if (!fs::exists(validation_path())) return {};
  const std::vector<base::CsvLine> lines = base::csv_lines(base::read_file_bytes(validation_path()));
  if (lines.empty()) throw std::runtime_error(validation_path() + ": no header (" + validation_table().header() + ")");
  return validation_table().read_rows(lines, validation_path());
}

int RunDirectory::episode_rows() const { return fs::exists(episodes_path()) ? episodes_csv_rows(episodes_path()) : 0; }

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

core::TensorFile RunDirectory::read_checkpoint(const std::string& path) const {
  core::TensorFile file = core::read_safetensors(path);
  if (file.meta("format") != kCheckpointFormat || file.meta("format_version") != kCheckpointVersion)
    throw std::runtime_error("not an sdnav checkpoint of version " + std::string(kCheckpointVersion));
  const std::string& level = required_entry(file, "isa_level");
  if (level != core::isa_level())
    throw OtherLevelCheckpoint("cannot resume " + root_ + ": " + fs::path(path).filename().string() +
                               " was written at instruction-set level " + level + " and this build is " +
                               core::isa_level() +
                               ", so the rest of the run would not be bit-identical; resume with a build "
                               "configured -DSDNAV_ISA=" + level);
  return file;
}

std::optional<RunDirectory::Resumed> RunDirectory::resume(const std::function<void(const core::TensorFile&)>& restore) const {
  const std::vector<fs::path> all = fs::is_directory(checkpoint_dir()) ? list_checkpoints(checkpoint_dir())
                                                                         : std::vector<fs::path>{};
  std::vector<std::string> skipped;
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    Resumed resumed;
    std::string kept;
    try {
      const core::TensorFile file = read_checkpoint(it->string());
      core::StateReader(file).read("episodes_done", resumed.episodes);
      kept = kept_episodes_text(resumed.episodes, resumed.records);  // throws for a file with fewer rows
      if (required_entry(file, kEpisodesDigestKey) != episodes_digest(kept))
        throw std::runtime_error("episodes.csv's first " + std::to_string(resumed.episodes) +
                                 " rows are not the ones it recorded (edited or replaced since)");
      restore(file);  // last: the trainer takes a checkpoint whose every other part fits
    } catch (const OtherLevelCheckpoint&) {
      throw;
    } catch (const std::exception& e) {
      skipped.push_back(it->filename().string() + ": " + e.what());
      continue;
    }
    // Outside the search: a failed write is no fault of this checkpoint, so it ends the resume
    // (and the trainer being built) instead of moving on to an older one; the file is replaced
    // whole or not at all.
    base::write_file_atomic(episodes_path(), kept);
    if (fs::exists(validation_path())) {
      std::vector<Validation> validated = validations();
      std::erase_if(validated, [&](const Validation& v) { return v.episode > resumed.episodes; });
      base::write_file_atomic(validation_path(), validation_table().text(validated));
    }
    for (const std::string& s : skipped) std::fprintf(stderr, "sdnav: skipped checkpoint %s\n", s.c_str());
    return resumed;
  }
  if (!all.empty())
    throw std::runtime_error("cannot resume " + root_ + ": none of its " + std::to_string(all.size()) +
                             " checkpoints restores (newest " + skipped.front() +
                             "); nothing was changed — start the run over with --overwrite");
  return std::nullopt;
}

}  // namespace sdnav::nets
