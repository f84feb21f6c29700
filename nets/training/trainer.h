// The training loop of Algorithm 1, into one run directory (nets/training/run_directory.h).
//
// Exactness is the design constraint: every random stream is seeded from the run seed
// (core/base/random_streams.h) and saved in each checkpoint, checkpoints are taken at episode
// boundaries, and a resumed run first cuts episodes.csv back to the checkpoint's episode, so a run
// killed at any moment and resumed writes the same episodes.csv as one that never stopped
// (wall_seconds aside).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envs/uav_env.h"
#include "nets/agent/action_mapping.h"
#include "nets/memory/actor_memory.h"
#include "nets/agent/observation_mapping.h"
#include "nets/agent/agent.h"
#include "nets/policies/policy.h"
#include "nets/agent/replay_buffer.h"
#include "nets/training/run_config.h"
#include "nets/training/run_directory.h"

namespace sdnav::nets {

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

// What one validation of the saved actor scored: the rates of its missions.
struct ValidationScore {
  double success = 0, collision = 0, stray = 0;
};

class Trainer {
 public:
  using ProgressFn = std::function<void(const EpisodeRecord&, const TrainProgress&)>;
  // Flies a policy on train.validation_* missions of the training world and scores it. The
  // trainer owns the schedule and the files (validation.csv, best.safetensors); the flying is the
  // evaluation protocol's (tools/eval/missions.h), which `sdnav train` passes in.
  using Validator = std::function<ValidationScore(Policy&, const TrainSettings&, const envs::EnvConfig&)>;
  // Asked after every episode; true stops the run early (a signal arrived: preemption, Ctrl-C).
  using StopFn = std::function<bool()>;

  // How a run meets its folder: `fresh` refuses a folder that holds a run (finished or not),
  // naming what it holds, so nothing is replaced by accident; `resume` continues from the newest
  // valid checkpoint (or starts afresh when there is none), the config equal to the one the run was
  // started with; `overwrite` removes the run the folder holds and starts over.
  enum class Start { fresh, resume, overwrite };
  // The trainer owns out_dir while it lives: another process writing it is refused (base::FolderBusy).
  // A config with train.validate_every > 0 needs a validator.
  Trainer(RunConfig config, std::string out_dir, Start start, Validator validator = {});
  ~Trainer();

  // Runs the remaining episodes, then writes model.safetensors and a final checkpoint; returns true.
  // When `stop` says so after an episode, writes a checkpoint of that episode boundary instead and
  // returns false: a --resume run then goes on exactly as if there had been no stop.
  bool run(const ProgressFn& progress = {}, const StopFn& stop = {});

  int episodes_done() const { return episodes_done_; }
  const Agent& agent() const { return *agent_; }

  // The checkpoint: every piece of state that continues the run exactly, and back. restore throws
  // for a checkpoint of another config or with a missing or malformed part, and then leaves the
  // trainer as it was.
  core::TensorFile state() const;
  void restore(const core::TensorFile& file);

 private:
  EpisodeRecord run_episode();
  struct LossSums {  // over an episode's updates, for its record's mean losses
    double critic = 0, actor = 0;
    int critic_n = 0, actor_n = 0;
  };
  void learn(LossSums& losses);
  bool helper_flies(int episode) const;  // train.helper: does the helper fly this episode?
  void check_finite(double critic_loss, std::optional<float> actor_loss) const;
  void check_parameters_finite() const;
  TrainProgress progress_after(const EpisodeRecord& record);
  ModelInfo saved_model_info() const;
  const Network& saved_actor() const;
  // Scores the saved actor into validation.csv, and keeps it as best.safetensors when it beats
  // every validation before it.
  void validate();

  RunConfig config_;
  RunDirectory run_dir_;
  base::FolderLock lock_;  // of run_dir_
  envs::UavEnv env_;
  std::optional<envs::UavEnv> curriculum_env_;  // train.curriculum_world's: its phase and revisits
  std::unique_ptr<Agent> agent_;
  ActionMapping mapping_;           // the actor's outputs -> the world's action
  ObservationMapping inputs_;       // the world's observation -> what the agent sees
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
  Validator validator_;
  std::optional<double> best_success_;  // the best validation's so far (from validation.csv on a resume)
};

}  // namespace sdnav::nets
