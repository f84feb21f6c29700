#include "nets/agent/replay_buffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/state_reader.h"

namespace sdnav::nets {

ReplayBuffer::ReplayBuffer(int64_t capacity, int observation_size, int action_size)
    : capacity_(capacity), obs_size_(observation_size), action_size_(action_size) {
  if (capacity <= 0) throw std::invalid_argument("replay buffer capacity must be positive, got " + std::to_string(capacity));
}

void ReplayBuffer::reserve_for(int64_t rows) {
  const int64_t have = static_cast<int64_t>(reward_.size());
  if (rows <= have) return;
  const int64_t grown = std::min(capacity_, std::max<int64_t>(rows, std::max<int64_t>(1024, 2 * have)));
  obs_.resize(grown * obs_size_);
  next_obs_.resize(grown * obs_size_);
  action_.resize(grown * action_size_);
  reward_.resize(grown);
  terminated_.resize(grown);
  steps_.resize(grown);
  episode_starts_.resize(grown);
}

void ReplayBuffer::push(const Transition& t) {
  reserve_for(cursor_ + 1);
  std::copy_n(t.observation, obs_size_, obs_.begin() + cursor_ * obs_size_);
  std::copy_n(t.next_observation, obs_size_, next_obs_.begin() + cursor_ * obs_size_);
  std::copy_n(t.action, action_size_, action_.begin() + cursor_ * action_size_);
  reward_[cursor_] = t.reward;
  terminated_[cursor_] = t.terminated ? 1.0f : 0.0f;
  steps_[cursor_] = static_cast<float>(t.steps);
  episode_starts_[cursor_] = t.episode_start ? 1.0f : 0.0f;
  cursor_ = (cursor_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

int ReplayBuffer::flight_rows_before(int64_t i, int most) const {
  // The oldest stored row is slot 0 until the buffer is full, then the cursor's.
  const int64_t stored_before = size_ < capacity_ ? i : (i - cursor_ + capacity_) % capacity_;
  int rows = 0;
  for (int64_t at = i; rows < most && rows < stored_before && episode_starts_[at] == 0.0f; ++rows)
    at = (at - 1 + capacity_) % capacity_;
  return rows;
}

void ReplayBuffer::sample(int batch_size, base::Rng& rng, Batch& batch, int history) const {
  if (size_ == 0) throw std::logic_error("cannot sample from an empty replay buffer");
  batch.observation.resize(batch_size, obs_size_);
  batch.next_observation.resize(batch_size, obs_size_);
  batch.action.resize(batch_size, action_size_);
  batch.reward.resize(batch_size, 1);
  batch.not_terminated.resize(batch_size, 1);
  batch.steps.resize(batch_size, 1);
  batch.history.assign(static_cast<size_t>(history), core::Matrix::Zero(batch_size, obs_size_));
  batch.in_flight = core::Matrix::Zero(batch_size, history);
  for (int row = 0; row < batch_size; ++row) {
    const int64_t i = static_cast<int64_t>(rng.uniform_int(static_cast<uint64_t>(size_)));
    std::copy_n(obs_.begin() + i * obs_size_, obs_size_, batch.observation.row(row).data());
    std::copy_n(next_obs_.begin() + i * obs_size_, obs_size_, batch.next_observation.row(row).data());
    std::copy_n(action_.begin() + i * action_size_, action_size_, batch.action.row(row).data());
    batch.reward(row, 0) = reward_[i];
    batch.not_terminated(row, 0) = 1.0f - terminated_[i];
    batch.steps(row, 0) = steps_[i];
    // The flight's rows before i, right-aligned: the one just before it is history[history - 1].
    const int before = flight_rows_before(i, history);
    for (int back = 1; back <= before; ++back) {
      const int64_t at = (i - back + capacity_) % capacity_;
      std::copy_n(obs_.begin() + at * obs_size_, obs_size_, batch.history[history - back].row(row).data());
      batch.in_flight(row, history - back) = 1.0f;
    }
  }
}

ReplayBuffer::Contents ReplayBuffer::contents() const {
  Contents c;
  c.size = size_;
  c.cursor = cursor_;
  c.observations.assign(obs_.begin(), obs_.begin() + size_ * obs_size_);
  c.next_observations.assign(next_obs_.begin(), next_obs_.begin() + size_ * obs_size_);
  c.actions.assign(action_.begin(), action_.begin() + size_ * action_size_);
  c.rewards.assign(reward_.begin(), reward_.begin() + size_);
  c.terminated.assign(terminated_.begin(), terminated_.begin() + size_);
  c.steps.assign(steps_.begin(), steps_.begin() + size_);
  c.episode_starts.assign(episode_starts_.begin(), episode_starts_.begin() + size_);
  return c;
}

void ReplayBuffer::restore(const Contents& c) {
  const auto n = static_cast<size_t>(c.size);
  const bool fits = c.size >= 0 && c.size <= capacity_ && c.cursor >= 0 && c.cursor < capacity_ &&
                    (c.size == capacity_ || c.cursor == c.size) && c.observations.size() == n * obs_size_ &&
                    c.next_observations.size() == n * obs_size_ && c.actions.size() == n * action_size_ &&
                    c.rewards.size() == n && c.terminated.size() == n && c.steps.size() == n && c.episode_starts.size() == n;
  if (!fits)
    throw std::runtime_error("replay buffer contents do not fit: size " + std::to_string(c.size) + ", cursor " +
                             std::to_string(c.cursor) + ", capacity " + std::to_string(capacity_));
  // Filled apart and moved in whole: a failed allocation leaves this buffer as it was.
  ReplayBuffer filled(capacity_, obs_size_, action_size_);
  filled.reserve_for(c.size);
  std::copy(c.observations.begin(), c.observations.end(), filled.obs_.begin());
  std::copy(c.next_observations.begin(), c.next_observations.end(), filled.next_obs_.begin());
  std::copy(c.actions.begin(), c.actions.end(), filled.action_.begin());
  std::copy(c.rewards.begin(), c.rewards.end(), filled.reward_.begin());
  std::copy(c.terminated.begin(), c.terminated.end(), filled.terminated_.begin());
  std::copy(c.steps.begin(), c.steps.end(), filled.steps_.begin());
  std::copy(c.episode_starts.begin(), c.episode_starts.end(), filled.episode_starts_.begin());
  filled.size_ = c.size;
  filled.cursor_ = c.cursor;
  *this = std::move(filled);
}

void ReplayBuffer::save_state(core::TensorFile& file, const std::string& prefix) const {
  const Contents c = contents();
  file.metadata[prefix + "size"] = std::to_string(c.size);
  file.metadata[prefix + "cursor"] = std::to_string(c.cursor);
  const auto add = [&](const char* name, int64_t cols, const std::vector<float>& data) {
    file.tensors.push_back({prefix + name, {c.size, cols}, data});
  };
  add("observations", obs_size_, c.observations);
  add("actions", action_size_, c.actions);
  add("rewards", 1, c.rewards);
  add("next_observations", obs_size_, c.next_observations);
  add("terminated", 1, c.terminated);
  add("steps", 1, c.steps);
  add("episode_starts", 1, c.episode_starts);
}

void ReplayBuffer::load_state(const core::TensorFile& file, const std::string& prefix) {
  const core::StateReader state(file, prefix);
  Contents c;
  state.read("size", c.size);
  state.read("cursor", c.cursor);
  c.observations = state.tensor("observations").data;
  c.actions = state.tensor("actions").data;
  c.rewards = state.tensor("rewards").data;
  c.next_observations = state.tensor("next_observations").data;
  c.terminated = state.tensor("terminated").data;
  c.steps = file.find(prefix + "steps") ? state.tensor("steps").data
                                        : std::vector<float>(c.terminated.size(), 1.0f);  // one-step rows
  c.episode_starts = file.find(prefix + "episode_starts") ? state.tensor("episode_starts").data
                                                          : std::vector<float>(c.terminated.size(), 0.0f);
  restore(c);
}

}  // namespace sdnav::nets
