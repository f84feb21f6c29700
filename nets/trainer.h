// The training loop of Algorithm 1 with its files: episodes.csv, config.json, checkpoints and the
// final model, all in one run directory.
//
// Exactness is the design constraint: every random stream is seeded from the run seed and saved in
// each checkpoint, checkpoints are taken at episode boundaries, and a resumed run first cuts
// episodes.csv back to the checkpoint's episode, so a run killed at any moment and resumed writes
// the same episodes.csv as one that never stopped (wall_seconds aside).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envs/uav_env.h"
#include "nets/action_mapping.h"
#include "nets/agent.h"
#include "nets/policy.h"
#include "nets/replay_buffer.h"
#include "nets/run_config.h"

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
  static EpisodeRecord from_csv_row(const std::string& row);  // throws naming a malformed row
};

struct TrainProgress {
  int episodes_done = 0;
  int episodes_total = 0;
  double mean_return_100 = 0;   // over the last (up to) 100 episodes
  double success_rate_100 = 0;
  double steps_per_second = 0;  // this process's environment steps per wall second
  double eta_seconds = 0;
};

// A parameter or loss became NaN or infinite; training stopped and the last checkpoint is intact.
class TrainingDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Trainer {
 public:
  using ProgressFn = std::function<void(const EpisodeRecord&, const TrainProgress&)>;
  // Asked after every episode; true stops the run early (a signal arrived: preemption, Ctrl-C).
  using StopFn = std::function<bool()>;

  // With resume, continues from the newest valid checkpoint in out_dir (or starts afresh when
  // there is none); the config must then equal the one the run was started with.
  Trainer(RunConfig config, std::string out_dir, bool resume);
  ~Trainer();

  // Runs the remaining episodes, then writes model.safetensors and a final checkpoint; returns true.
  // When `stop` says so after an episode, writes a checkpoint of that episode boundary instead and
  // returns false: a --resume run then goes on exactly as if there had been no stop.
  bool run(const ProgressFn& progress = {}, const StopFn& stop = {});

  int episodes_done() const { return episodes_done_; }
  const Agent& agent() const { return *agent_; }

 private:
  EpisodeRecord run_episode();
  bool helper_flies(int episode) const;  // train.helper: does the helper fly this episode?
  void check_finite(double critic_loss, std::optional<float> actor_loss) const;
  void check_parameters_finite() const;
  void write_checkpoint();
  bool restore_newest_checkpoint();
  void restore_checkpoint(const std::string& path);
  void append_episode_row(const EpisodeRecord& record);
  std::string kept_episode_rows(int rows);
  void truncate_episodes_csv(int rows);
  TrainProgress progress_after(const EpisodeRecord& record);
  std::string checkpoint_dir() const;

  RunConfig config_;
  std::string out_dir_;
  envs::UavEnv env_;
  std::unique_ptr<Agent> agent_;
  ActionMapping mapping_;           // the actor's outputs -> the world's action
  std::unique_ptr<Policy> helper_;  // train.helper's controller, when there is one
  ReplayBuffer replay_;
  base::Rng replay_rng_;
  Batch batch_;
  int episodes_done_ = 0;
  int64_t total_steps_ = 0;
  double wall_offset_ = 0;  // wall seconds of earlier processes of this run
  double process_start_ = 0;
  int64_t process_steps_ = 0;
  int process_start_episode_ = 0;
  std::vector<EpisodeRecord> recent_;  // the last 100, for the progress line
};

}  // namespace sdnav::nets
