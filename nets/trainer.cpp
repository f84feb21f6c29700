#include "nets/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/files.h"
#include "core/base/number_text.h"
#include "core/base/rng.h"
#include "core/base/settings_reader.h"
#include "core/isa.h"
#include "core/safetensors.h"
#include "nets/model_file.h"

namespace sdnav::nets {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kReplayStream = 0xd6e8feb86659fd93ULL;
constexpr uint64_t kHelperStream = 0x9e3779b97f4a7c15ULL;
constexpr const char* kCheckpointFormat = "sdnav-checkpoint";
constexpr const char* kCheckpointVersion = "1";

double now_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

std::string checkpoint_name(int episode) {
  char name[64];
  std::snprintf(name, sizeof name, "episode-%07d.ckpt", episode);
  return name;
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

// The checkpoint's record of episodes.csv: core's content checksum of the file's bytes.
constexpr const char* kEpisodesDigestKey = "episodes_csv";
std::string episodes_digest(std::string_view csv) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(core::fnv1a64(csv)));
  return std::string(core::kChecksumPrefix) + hex;
}

}  // namespace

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
  std::vector<std::string> f;
  std::stringstream fields(row);
  for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
  constexpr size_t kFields = 9 + envs::kRewardTerms.size();
  if (f.size() != kFields)
    throw std::runtime_error("episodes.csv row has " + std::to_string(f.size()) + " fields, not " +
                             std::to_string(kFields) + ": " + row);
  EpisodeRecord r;
  try {
    r.episode = std::stoi(f[0]);
    r.episode_return = std::stod(f[1]);
    r.steps = std::stoi(f[2]);
    r.outcome = envs::outcome_from_string(f[3]);
    r.final_distance = std::stod(f[4]);
    r.epsilon = std::stod(f[5]);
    r.critic_loss = std::stod(f[6]);
    r.actor_loss = std::stod(f[7]);
    size_t i = 8;
    for (const auto& [name, term] : envs::kRewardTerms) r.return_terms.*term = std::stod(f[i++]);
    r.wall_seconds = std::stod(f[i]);
  } catch (const std::logic_error&) {  // stoi/stod's invalid_argument and out_of_range
    throw std::runtime_error("episodes.csv row is not a number where one belongs: " + row);
  }
  return r;
}

Trainer::Trainer(RunConfig config, std::string out_dir, bool resume)
    : config_(std::move(config)),
      out_dir_(std::move(out_dir)),
      env_(config_.env, config_.train.seed),
      agent_(std::make_unique<Agent>(config_.agent, config_.train.seed)),
      mapping_(config_.agent.speed_action, config_.env),
      replay_(config_.agent.replay_capacity, envs::kObservationSize, envs::kActionSize),
      replay_rng_(config_.train.seed ^ kReplayStream) {
  config_.validate();
  if (config_.train.helper != TrainingHelper::none && config_.train.helper_episodes > 0)
    helper_ = make_baseline_policy(std::string(base::choice_name(kTrainingHelperNames, config_.train.helper)), config_.env);
  fs::create_directories(checkpoint_dir());
  const std::string config_path = out_dir_ + "/config.json";
  const std::string config_text = config_.to_json().dump(2) + "\n";
  if (resume && fs::exists(config_path)) {
    const RunConfig saved = RunConfig::load(config_path);
    if (saved.to_json() != config_.to_json())
      throw std::runtime_error("cannot resume " + out_dir_ + ": its config.json differs from this run's settings");
  }
  if (!(resume && restore_newest_checkpoint())) truncate_episodes_csv(0);
  base::write_file_atomic(config_path, config_text);
  // Which build computes this run: needed to replay it bit for bit (docs/regression.md).
  const nlohmann::json build = {{"isa_level", core::isa_level()}, {"source_revision", source_revision()}};
  base::write_file_atomic(out_dir_ + "/build.json", build.dump(2) + "\n");
  process_start_ = now_seconds();
  process_start_episode_ = episodes_done_;
}

Trainer::~Trainer() = default;

std::string Trainer::checkpoint_dir() const { return out_dir_ + "/checkpoints"; }

bool Trainer::run(const ProgressFn& progress, const StopFn& stop) {
  while (episodes_done_ < config_.train.episodes) {
    const EpisodeRecord record = run_episode();
    check_parameters_finite();
    ++episodes_done_;
    append_episode_row(record);
    const int every = config_.train.checkpoint_every;
    const bool periodic = every > 0 && episodes_done_ % every == 0 && episodes_done_ < config_.train.episodes;
    if (periodic) write_checkpoint();
    if (progress) progress(record, progress_after(record));
    if (stop && episodes_done_ < config_.train.episodes && stop()) {
      if (!periodic) write_checkpoint();
      return false;
    }
  }
  const Network& saved = config_.train.saved_actor == SavedActor::target ? agent_->actor_target() : agent_->actor();
  save_model(out_dir_ + "/model.safetensors", saved,
             model_info_for(config_.env, config_.agent.algorithm, config_.agent.speed_action, config_.train.seed,
                            episodes_done_));
  write_checkpoint();
  return true;
}

EpisodeRecord Trainer::run_episode() {
  EpisodeRecord record;
  record.episode = episodes_done_ + 1;
  record.epsilon = agent_->epsilon();
  envs::Observation obs = env_.reset().observation;
  agent_->begin_episode();
  Policy* helper = helper_flies(record.episode) ? helper_.get() : nullptr;
  if (helper) helper->reset();
  double critic_sum = 0, actor_sum = 0;
  int critic_n = 0, actor_n = 0;
  while (true) {
    // The replay buffer holds the actor's outputs (a helper's action in the actor's terms); the
    // world gets what they command.
    const envs::Action actor_action = helper ? mapping_.to_actor(obs, helper->act(obs)) : agent_->explore(obs);
    const envs::Action world_action = mapping_.to_world(obs, actor_action);
    const envs::StepResult result = env_.step(world_action);
    replay_.push({obs.data(), actor_action.data(), static_cast<float>(result.reward), result.observation.data(),
                  result.terminated});
    ++total_steps_;
    ++process_steps_;
    if (replay_.size() >= config_.agent.learning_starts) {
      for (int u = 0; u < config_.agent.updates_per_step; ++u) {
        replay_.sample(config_.agent.batch_size, replay_rng_, batch_);
        const UpdateStats stats = agent_->update(batch_);
        check_finite(stats.critic_loss, stats.actor_loss);
        critic_sum += stats.critic_loss;
        ++critic_n;
        if (stats.actor_loss) {
          actor_sum += *stats.actor_loss;
          ++actor_n;
        }
      }
    }
    record.episode_return += result.reward;
    for (const auto& [name, term] : envs::kRewardTerms) record.return_terms.*term += result.info.reward.*term;
    obs = result.observation;
    if (result.terminated || result.truncated) {
      record.steps = result.info.step;
      record.outcome = result.info.outcome;
      record.final_distance = result.info.distance_to_goal;
      break;
    }
  }
  agent_->end_episode();
  record.critic_loss = critic_n ? critic_sum / critic_n : 0.0;
  record.actor_loss = actor_n ? actor_sum / actor_n : 0.0;
  record.wall_seconds = wall_offset_ + (now_seconds() - process_start_);
  return record;
}

bool Trainer::helper_flies(int episode) const {
  if (!helper_ || episode > config_.train.helper_episodes) return false;
  // A draw of its own per episode (not a stream), so resuming needs no extra state.
  base::Rng draw(config_.train.seed ^ kHelperStream ^ (static_cast<uint64_t>(episode) << 20));
  const double share = config_.train.helper_share * (1.0 - double(episode - 1) / config_.train.helper_episodes);
  return draw.uniform() < share;
}

void Trainer::check_finite(double critic_loss, std::optional<float> actor_loss) const {
  const int episode = episodes_done_ + 1;
  if (!std::isfinite(critic_loss))
    throw TrainingDiverged("training diverged in episode " + std::to_string(episode) + ": critic loss is " +
                           base::json_text(critic_loss) + "; the last checkpoint in " + checkpoint_dir() + " is intact");
  if (actor_loss && !std::isfinite(*actor_loss))
    throw TrainingDiverged("training diverged in episode " + std::to_string(episode) + ": actor loss is " +
                           base::json_text(*actor_loss) + "; the last checkpoint in " + checkpoint_dir() + " is intact");
}

void Trainer::check_parameters_finite() const {
  for (const auto& [name, matrix] : agent_->all_parameters())
    if (!matrix->allFinite())
      throw TrainingDiverged("training diverged in episode " + std::to_string(episodes_done_ + 1) + ": tensor " +
                             name + " holds NaN or Inf; the last checkpoint in " + checkpoint_dir() + " is intact");
}

void Trainer::write_checkpoint() {
  core::TensorFile file;
  file.metadata["format"] = kCheckpointFormat;
  file.metadata["format_version"] = kCheckpointVersion;
  file.metadata["config"] = config_.to_json().dump();
  file.metadata["isa_level"] = core::isa_level();
  file.metadata["episodes_done"] = std::to_string(episodes_done_);
  file.metadata["total_steps"] = std::to_string(total_steps_);
  file.metadata["wall_seconds"] = base::json_text(wall_offset_ + (now_seconds() - process_start_));
  file.metadata["env_rng"] = env_.rng_state();
  file.metadata["replay_rng"] = replay_rng_.state();
  // What episodes.csv held when this state was saved: a resume refuses a file edited since.
  file.metadata[kEpisodesDigestKey] = episodes_digest(base::read_file_bytes(out_dir_ + "/episodes.csv"));
  agent_->save_state(file, "agent.");
  replay_.save_state(file, "replay.");
  core::write_safetensors_atomic(checkpoint_dir() + "/" + checkpoint_name(episodes_done_), file);

  // Keep the newest few: each one holds the whole replay buffer.
  const std::vector<fs::path> all = list_checkpoints(checkpoint_dir());
  for (size_t i = 0; i + config_.train.keep_checkpoints < all.size(); ++i) fs::remove(all[i]);
}

// The newest checkpoint that restores, skipping damaged ones (and ones that episodes.csv no
// longer matches) for older ones: an older state is re-run to the same bits. When checkpoints
// exist but none restores, the resume stops with the newest one's reason instead of starting
// afresh, which would cut episodes.csv: the folder is left as it was.
bool Trainer::restore_newest_checkpoint() {
  const std::vector<fs::path> all = list_checkpoints(checkpoint_dir());
  std::vector<std::string> skipped;
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      restore_checkpoint(it->string());
      for (const std::string& s : skipped) std::fprintf(stderr, "sdnav: skipped checkpoint %s\n", s.c_str());
      return true;
    } catch (const OtherLevelCheckpoint&) {
      throw;
    } catch (const std::exception& e) {
      skipped.push_back(it->filename().string() + ": " + e.what());
    }
  }
  if (!all.empty())
    throw std::runtime_error("cannot resume " + out_dir_ + ": none of its " + std::to_string(all.size()) +
                             " checkpoints restores (newest " + skipped.front() +
                             "); nothing was changed — remove checkpoints/ to start the run afresh");
  return false;
}

void Trainer::restore_checkpoint(const std::string& path) {
  const core::TensorFile file = core::read_safetensors(path);
  if (file.meta("format") != kCheckpointFormat || file.meta("format_version") != kCheckpointVersion)
    throw std::runtime_error("not an sdnav checkpoint of version " + std::string(kCheckpointVersion));
  // Checkpoints from before levels were recorded carry none and are taken as they are.
  const auto level = file.metadata.find("isa_level");
  if (level != file.metadata.end() && level->second != core::isa_level())
    throw OtherLevelCheckpoint("cannot resume " + out_dir_ + ": " + fs::path(path).filename().string() +
                               " was written at instruction-set level " + level->second +
                               " and this build is " + core::isa_level() + ", so the rest of the run would not be bit-identical; resume "
                               "with a build configured -DSDNAV_ISA=" + level->second);
  if (nlohmann::json::parse(file.meta("config")) != config_.to_json())
    throw std::runtime_error("checkpoint was written with a different config");
  // Build into fresh objects first: a checkpoint that fails half-way must not leave a mixed state.
  auto agent = std::make_unique<Agent>(config_.agent, config_.train.seed);
  agent->load_state(file, "agent.");
  ReplayBuffer buffer(config_.agent.replay_capacity, envs::kObservationSize, envs::kActionSize);
  buffer.load_state(file, "replay.");
  const int episodes = std::stoi(file.meta("episodes_done"));
  const std::string kept = kept_episode_rows(episodes);  // throws for a file with fewer rows
  // Checkpoints from before the digest was recorded carry none and are taken as they are.
  const auto digest = file.metadata.find(kEpisodesDigestKey);
  if (digest != file.metadata.end() && digest->second != episodes_digest(kept))
    throw std::runtime_error("episodes.csv's first " + std::to_string(episodes) +
                             " rows are not the ones it recorded (edited or replaced since)");
  env_.set_rng_state(file.meta("env_rng"));
  replay_rng_.set_state(file.meta("replay_rng"));
  agent_ = std::move(agent);
  replay_ = std::move(buffer);
  episodes_done_ = episodes;
  total_steps_ = std::stoll(file.meta("total_steps"));
  wall_offset_ = std::stod(file.meta("wall_seconds"));
  base::write_file_atomic(out_dir_ + "/episodes.csv", kept);
}

void Trainer::append_episode_row(const EpisodeRecord& record) {
  base::append_to_file(out_dir_ + "/episodes.csv", record.csv_row() + "\n");
}

// The header and the first `rows` episodes of episodes.csv; rows after a checkpoint are re-run
// identically. The last 100 kept rows seed the progress line, so a resumed run's mean100 and
// success100 go on from where the killed one stood.
std::string Trainer::kept_episode_rows(int rows) {
  const std::string path = out_dir_ + "/episodes.csv";
  std::string kept = std::string(EpisodeRecord::csv_header()) + "\n";
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  recent_.clear();
  for (int i = 0; i < rows; ++i) {
    if (!std::getline(in, line) || in.eof())
      throw std::runtime_error(path + " has fewer than the checkpoint's " + std::to_string(rows) + " complete rows");
    kept += line + "\n";
    if (rows - i <= 100) recent_.push_back(EpisodeRecord::from_csv_row(line));
  }
  return kept;
}

void Trainer::truncate_episodes_csv(int rows) { base::write_file_atomic(out_dir_ + "/episodes.csv", kept_episode_rows(rows)); }

TrainProgress Trainer::progress_after(const EpisodeRecord& record) {
  recent_.push_back(record);
  if (recent_.size() > 100) recent_.erase(recent_.begin());
  TrainProgress p;
  p.episodes_done = episodes_done_;
  p.episodes_total = config_.train.episodes;
  for (const EpisodeRecord& r : recent_) {
    p.mean_return_100 += r.episode_return / static_cast<double>(recent_.size());
    p.success_rate_100 += (r.outcome == envs::Outcome::success ? 1.0 : 0.0) / static_cast<double>(recent_.size());
  }
  const double elapsed = now_seconds() - process_start_;
  p.steps_per_second = elapsed > 0 ? static_cast<double>(process_steps_) / elapsed : 0;
  const int episodes_here = episodes_done_ - process_start_episode_;
  p.eta_seconds = episodes_here > 0 ? elapsed / episodes_here * (config_.train.episodes - episodes_done_) : 0;
  return p;
}

}  // namespace sdnav::nets
