#include "nets/training/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/base/number_text.h"
#include "core/base/random_streams.h"
#include "core/base/rng.h"
#include "core/safetensors.h"
#include "core/state_reader.h"
#include "nets/controllers/controller_registry.h"
#include "nets/policies/model_file.h"
#include "nets/agent/n_step_returns.h"

namespace sdnav::nets {
namespace {

constexpr size_t kProgressWindow = 100;  // episodes behind mean100 and success100

RunConfig validated(RunConfig config) {
  config.validate();
  return config;
}

double now_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

}  // namespace

Trainer::Trainer(RunConfig config, std::string out_dir, Start start, Validator validator)
    : config_(validated(std::move(config))),
      run_dir_(std::move(out_dir)),
      env_(config_.env, base::stream_seed(config_.train.seed, base::kWorldStream)),
      agent_(std::make_unique<Agent>(config_.agent, config_.train.seed)),
      mapping_(config_.agent.speed_action, config_.env),
      inputs_(config_.agent.goal_distance_limit, config_.env),
      replay_(config_.agent.replay_capacity, config_.agent.input_width(), envs::kActionSize),
      replay_rng_(base::stream_seed(config_.train.seed, base::kReplayStream)),
      validator_(std::move(validator)) {
  if (config_.train.validate_every > 0 && !validator_)
    throw std::runtime_error("train.validate_every is " + std::to_string(config_.train.validate_every) +
                             " but this trainer was given no way to fly validation missions");
  // The curriculum's world draws from the same world stream as the config's, in its own generator.
  if (config_.train.curriculum_world != "none" &&
      (config_.train.curriculum_episodes > 0 || config_.train.curriculum_revisit_every > 0))
    curriculum_env_.emplace(config_.curriculum_world_config(),
                            base::stream_seed(config_.train.seed, base::kWorldStream));
  // Any controller may help (apf, wallfollow, ...); the name is checked even when it never flies.
  if (config_.train.helper != "none") {
    if (!find_controller(config_.train.helper))
      throw std::runtime_error("config key train.helper must be none or one of " + controller_choices() + ", got '" +
                               config_.train.helper + "'");
    if (config_.train.helper_episodes > 0) helper_ = make_baseline_policy(config_.train.helper, config_.env);
  }
  run_dir_.create();
  lock_ = run_dir_.lock_for_writing();  // before anything in the folder changes
  if (start == Start::fresh)
    if (const auto held = run_dir_.run_held())
      throw std::runtime_error(run_dir_.root() + " holds " + *held +
                               ": continue it with --resume, or start over with --overwrite");
  if (start == Start::overwrite) run_dir_.remove_run();
  if (start == Start::resume) run_dir_.require_config(config_);
  const auto resumed =
      start == Start::resume ? run_dir_.resume([this](const core::TensorFile& file) { restore(file); }) : std::nullopt;
  if (resumed) {
    episodes_done_ = resumed->episodes;
    // The progress line goes on from where the stopped run stood.
    const size_t from = resumed->records.size() - std::min(resumed->records.size(), kProgressWindow);
    recent_.assign(resumed->records.begin() + static_cast<std::ptrdiff_t>(from), resumed->records.end());
    for (const RunDirectory::Validation& v : run_dir_.validations())
      if (!best_success_ || v.success > *best_success_) best_success_ = v.success;
  } else {
    run_dir_.start_episodes();
  }
  if (config_.train.validate_every > 0 && !resumed) run_dir_.start_validation();
  run_dir_.write_config(config_);
  run_dir_.write_build_info();
  process_start_ = now_seconds();
  process_start_episode_ = episodes_done_;
}

Trainer::~Trainer() = default;

bool Trainer::run(const ProgressFn& progress, const StopFn& stop) {
  const int episodes = config_.train.episodes, every = config_.train.checkpoint_every;
  while (episodes_done_ < episodes) {
    const EpisodeRecord record = run_episode();
    check_parameters_finite();
    ++episodes_done_;
    run_dir_.append_episode(record);
    if (config_.train.validate_every > 0 && episodes_done_ % config_.train.validate_every == 0) validate();
    const bool periodic = every > 0 && episodes_done_ % every == 0 && episodes_done_ < episodes;
    if (periodic) run_dir_.write_checkpoint(state(), episodes_done_, config_.train.keep_checkpoints);
    if (progress) progress(record, progress_after(record));
    if (stop && episodes_done_ < episodes && stop()) {
      if (!periodic) run_dir_.write_checkpoint(state(), episodes_done_, config_.train.keep_checkpoints);
      return false;
    }
  }
  save_model(run_dir_.model_path(), saved_actor(), saved_model_info());
  run_dir_.write_checkpoint(state(), episodes_done_, config_.train.keep_checkpoints);
  return true;
}

const Network& Trainer::saved_actor() const {
  return config_.train.saved_actor == SavedActor::target ? agent_->actor_target() : agent_->actor();
}

ModelInfo Trainer::saved_model_info() const {
  ModelInfo info = model_info_for(config_.env, config_.agent.algorithm,
                                  config_.agent.speed_action, config_.train.seed, episodes_done_);
  info.goal_distance_limit = config_.agent.goal_distance_limit;
  info.actor_memory = config_.agent.actor_memory;
  return info;
}

void Trainer::validate() {
  // The model file's image, read back: the validated policy is exactly what best.safetensors holds.
  const core::TensorFile model = model_to_tensor_file(saved_actor(), saved_model_info());
  std::unique_ptr<Policy> policy = make_model_policy(run_dir_.best_model_path(), model_from_tensor_file(model));
  const ValidationScore score = validator_(*policy, config_.train, config_.env);
  run_dir_.append_validation({episodes_done_, score.success, score.collision, score.stray});
  if (best_success_ && score.success <= *best_success_) return;
  best_success_ = score.success;
  core::write_safetensors_atomic(run_dir_.best_model_path(), model);
}

// One episode of Algorithm 1: act (the actor with noise, or the helper), step the world, store
// the transition, update from a minibatch once enough transitions are stored.
EpisodeRecord Trainer::run_episode() {
  EpisodeRecord record;
  record.episode = episodes_done_ + 1;
  record.epsilon = agent_->epsilon();
  envs::UavEnv& env = curriculum_env_ && config_.train.flies_curriculum_world(record.episode) ? *curriculum_env_ : env_;
  envs::Observation obs = env.reset().observation;
  agent_->begin_episode();
  agent_->set_training_progress(static_cast<double>(episodes_done_) / config_.train.episodes);
  Policy* helper = helper_flies(record.episode) ? helper_.get() : nullptr;
  if (helper) helper->reset();
  // Zeros at the episode's first step, a recurrent actor's state too.
  FlightMemory memory(config_.agent.actor_memory, config_.env, config_.agent.actor_recurrent_width);
  NStepReturns returns(config_.agent.n_step, config_.agent.gamma);
  LossSums losses;
  // The row the agent sees; each step's next row is the following step's row, built once.
  std::vector<float> seen = memory.input_row(inputs_.to_actor(obs));
  while (true) {
    // The replay buffer holds the rows the agent sees and the actor's outputs (a helper's action
    // in the actor's terms); the world gets what they command.
    // A recurrent actor runs under the helper too, so that its state follows the flight.
    std::vector<float> state;
    if (helper && config_.agent.actor_recurrent_width > 0) agent_->act(seen, &state);
    const envs::Action actor_action = helper ? mapping_.to_actor(obs, helper->act(obs)) : agent_->explore(seen, &state);
    const envs::Action world_action = mapping_.to_world(obs, actor_action);
    const envs::StepResult result = env.step(world_action);
    memory.remember(obs, actor_action, state);
    std::vector<float> seen_next = memory.input_row(inputs_.to_actor(result.observation));
    returns.step(seen, actor_action, result.reward, seen_next, result.terminated, result.truncated, replay_);
    ++total_steps_;
    ++process_steps_;
    if (replay_.size() >= config_.agent.learning_starts) learn(losses);
    record.episode_return += result.reward;
    for (const auto& [name, term] : envs::kRewardTerms) record.return_terms.*term += result.info.reward.*term;
    obs = result.observation;
    seen = std::move(seen_next);
    if (result.terminated || result.truncated) {
      record.steps = result.info.step;
      record.outcome = result.info.outcome;
      record.final_distance = result.info.distance_to_goal;
      break;
    }
  }
  agent_->end_episode();
  record.critic_loss = losses.critic_n ? losses.critic / losses.critic_n : 0.0;
  record.actor_loss = losses.actor_n ? losses.actor / losses.actor_n : 0.0;
  record.wall_seconds = wall_offset_ + (now_seconds() - process_start_);
  return record;
}

// Algorithm 1's learning step, updates_per_step times: a minibatch from the replay buffer and one
// update of the agent.
void Trainer::learn(LossSums& losses) {
  for (int u = 0; u < config_.agent.updates_per_step; ++u) {
    replay_.sample(config_.agent.batch_size, replay_rng_, batch_, agent_->history_length());
    const UpdateStats stats = agent_->update(batch_);
    check_finite(stats.critic_loss, stats.actor_loss);
    losses.critic += stats.critic_loss;
    ++losses.critic_n;
    if (stats.actor_loss) {
      losses.actor += *stats.actor_loss;
      ++losses.actor_n;
    }
  }
}

bool Trainer::helper_flies(int episode) const {
  if (!helper_ || episode > config_.train.helper_episodes) return false;
  // A generator of its own per episode, so resuming needs no extra state.
  base::Rng draw(base::item_seed(config_.train.seed, base::kHelperStream, static_cast<uint64_t>(episode)));
  const double share = config_.train.helper_share * (1.0 - double(episode - 1) / config_.train.helper_episodes);
  return draw.uniform() < share;
}

void Trainer::check_finite(double critic_loss, std::optional<float> actor_loss) const {
  const int episode = episodes_done_ + 1;
  const std::string intact = "; the last checkpoint in " + run_dir_.checkpoint_dir() + " is intact";
  if (!std::isfinite(critic_loss))
    throw TrainingDiverged("training diverged in episode " + std::to_string(episode) + ": critic loss is " +
                           base::json_text(critic_loss) + intact);
  if (actor_loss && !std::isfinite(*actor_loss))
    throw TrainingDiverged("training diverged in episode " + std::to_string(episode) + ": actor loss is " +
                           base::json_text(*actor_loss) + intact);
}

void Trainer::check_parameters_finite() const {
  for (const auto& [name, matrix] : agent_->all_parameters())
    if (!matrix->allFinite())
      throw TrainingDiverged("training diverged in episode " + std::to_string(episodes_done_ + 1) + ": tensor " +
                             name + " holds NaN or Inf; the last checkpoint in " + run_dir_.checkpoint_dir() +
                             " is intact");
}

core::TensorFile Trainer::state() const {
  core::TensorFile file;
  file.metadata["config"] = config_.to_json().dump();
  file.metadata["total_steps"] = std::to_string(total_steps_);
  file.metadata["wall_seconds"] = base::json_text(wall_offset_ + (now_seconds() - process_start_));
  file.metadata["env_rng"] = env_.rng_state();
  if (curriculum_env_) file.metadata["curriculum_env_rng"] = curriculum_env_->rng_state();
  file.metadata["replay_rng"] = replay_rng_.state();
  agent_->save_state(file, "agent.");
  replay_.save_state(file, "replay.");
  return file;
}

void Trainer::restore(const core::TensorFile& file) {
  const core::StateReader state(file);
  // Read through RunConfig, as config.json is: a key that a newer build added takes its recipe's
  // default, so a run of an older build resumes when its settings are this run's.
  if (RunConfig::from_json(state.json("config")).to_json() != config_.to_json())
    throw std::runtime_error("checkpoint was written with a different config");
  // Everything is read into fresh objects first and the trainer changes only after all of it
  // read: a checkpoint that fails half-way leaves the trainer as it was.
  auto agent = std::make_unique<Agent>(config_.agent, config_.train.seed);
  agent->load_state(file, "agent.");
  ReplayBuffer buffer(config_.agent.replay_capacity, config_.agent.input_width(), envs::kActionSize);
  buffer.load_state(file, "replay.");
  const auto total_steps = state.get<int64_t>("total_steps");
  const auto wall_seconds = state.get<double>("wall_seconds");
  base::Rng env_rng, replay_rng, curriculum_rng;
  env_rng.set_state(file.meta("env_rng"));
  replay_rng.set_state(file.meta("replay_rng"));
  if (curriculum_env_) curriculum_rng.set_state(file.meta("curriculum_env_rng"));

  agent_ = std::move(agent);
  replay_ = std::move(buffer);
  total_steps_ = total_steps;
  wall_offset_ = wall_seconds;
  env_.set_rng_state(env_rng.state());
  if (curriculum_env_) curriculum_env_->set_rng_state(curriculum_rng.state());
  replay_rng_ = replay_rng;
}

TrainProgress Trainer::progress_after(const EpisodeRecord& record) {
  recent_.push_back(record);
  if (recent_.size() > kProgressWindow) recent_.erase(recent_.begin());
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
