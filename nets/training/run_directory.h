// One training run's folder and every file in it:
//   config.json                        the effective RunConfig (a resume must match it)
//   build.json                         the build computing the run (instruction-set level, revision)
//   episodes.csv                       one EpisodeRecord per finished episode, appended as it ends
//                                      (its columns and layouts: nets/training/episode_record.h)
//   checkpoints/episode-NNNNNNN.ckpt   the newest train.keep_checkpoints states (safetensors)
//   model.safetensors                  the saved actor, written at the end
//   validation.csv                     with train.validate_every: episode,success,collision,stray
//                                      of each validation of the saved actor, appended as it ends
//   best.safetensors                   the saved actor of the best validation so far (the first
//                                      of equal scores)
//   sdnav.lock                         held by the one process writing the folder, with its
//                                      owner record (core/base/folder_lock.h); empty otherwise
// The trainer (nets/training/trainer.h) writes it; `sdnav reproduce` and `sdnav figures` read the same
// files back through this type, so episodes.csv has one writer and one reader. Readers take no
// lock and may read while the run goes on: every other file is replaced whole, and a row of
// episodes.csv counts from the moment its newline is in the file.
//
// A checkpoint records the episodes.csv it was written beside (core's content checksum of the
// file), so a resume cuts episodes.csv back to exactly that text and the rest of the run is
// computed again to the same bits.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/base/folder_lock.h"
#include "core/safetensors.h"
#include "nets/training/episode_record.h"
#include "nets/training/run_config.h"

namespace sdnav::nets {

class RunDirectory {
 public:
  explicit RunDirectory(std::string root);

  void create() const;  // the folder and its checkpoints/, for a run to write
  // The folder for this process to write, until the lock goes, cleared of the temporaries a writer
  // killed mid-write left; throws base::FolderBusy naming the process that holds it.
  [[nodiscard]] base::FolderLock lock_for_writing() const;
  const std::string& root() const { return root_; }
  std::string config_path() const { return root_ + "/config.json"; }
  std::string episodes_path() const { return root_ + "/episodes.csv"; }
  std::string model_path() const { return root_ + "/model.safetensors"; }
  std::string checkpoint_dir() const { return root_ + "/checkpoints"; }
  std::string validation_path() const { return root_ + "/validation.csv"; }
  std::string best_model_path() const { return root_ + "/best.safetensors"; }
  std::string checkpoint_path(int episodes) const;  // the checkpoint after `episodes` episodes

  // What the folder holds of a run ("a finished run of 400 episodes", "an interrupted run: 234
  // episodes, checkpoints up to episode 231"), or nothing for a folder no run has written.
  std::optional<std::string> run_held() const;
  // Removes the files of the run it holds (config, build record, episodes, model, checkpoints): a
  // run started over on purpose (`sdnav train --overwrite`).
  void remove_run() const;
  // config.json: with a resume, the run's settings must equal those it was started with; throws
  // naming the first setting that differs, with both values.
  void require_config(const RunConfig& config) const;
  void write_config(const RunConfig& config) const;
  // build.json: which build computes this run, needed to replay it bit for bit (docs/regression.md).
  void write_build_info() const;

  // episodes.csv.
  void start_episodes() const;  // the header alone: a run from its first episode
  void append_episode(const EpisodeRecord& record) const;
  std::vector<EpisodeRecord> episodes() const { return read_episodes_csv(episodes_path()); }
  // The complete rows after the header, without reading them (0 when there is no file): how far a run got.
  int episode_rows() const;

  // Writes the trainer's `state` as the checkpoint after `episodes` episodes, with the folder's own
  // entries (format, level, episodes.csv's checksum), and deletes all but the newest `keep`.
  void write_checkpoint(core::TensorFile state, int episodes, int keep) const;

  // validation.csv: the header alone, a row per validation, and the rows back (none without a file).
  struct Validation {
    int episode = 0;
    double success = 0, collision = 0, stray = 0;
  };
  void start_validation() const;
  void append_validation(const Validation& row) const;
  std::vector<Validation> validations() const;

  struct Resumed {
    int episodes = 0;                    // the checkpoint's episode
    std::vector<EpisodeRecord> records;  // episodes.csv's rows up to it
  };
  // The newest checkpoint that `restore` (the trainer's state, all of it or an exception) takes and
  // whose episodes.csv rows are still the file's: episodes.csv is cut back to them, and
  // validation.csv to the validations up to its episode (those after it are flown again, to the
  // same bits, and so is best.safetensors when one of them was the best). Damaged
  // checkpoints are skipped for older ones (each skip is reported on stderr); one of another
  // instruction-set level stops the resume. Nothing when there is no checkpoint; when none
  // restores, throws with the newest one's reason and leaves the folder as it was.
  std::optional<Resumed> resume(const std::function<void(const core::TensorFile&)>& restore) const;

 private:
  std::string kept_episodes_text(int rows, std::vector<EpisodeRecord>& records) const;
  // The checkpoint at `path` if this build resumes from it; throws saying why not.
  core::TensorFile read_checkpoint(const std::string& path) const;

  std::string root_;
};

}  // namespace sdnav::nets
