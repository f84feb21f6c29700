// Uniform experience replay (Algorithm 1, lines 14-15).
//
// Transitions live in flat float arrays (one row each) so that a minibatch is a handful of row
// copies into preallocated matrices. `terminated` is stored apart from time-limit truncation: a
// truncated transition is stored with terminated = false, so its target still bootstraps.
// A transition may span several steps (n-step returns, nets/agent/n_step_returns.h): its reward is
// their discounted sum, its next observation the one after the last, and `steps` how many there
// were, so that the target discounts the bootstrap by gamma^steps.
// Transitions are stored in flight order and each knows whether it is its episode's first, so a
// recurrent actor's update can read the rows before a sampled one in the same flight (its history).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/safetensors.h"
#include "core/tensor.h"

namespace sdnav::nets {

struct Transition {
  const float* observation;       // obs_size floats
  const float* action;            // action_size floats
  float reward;
  const float* next_observation;  // obs_size floats
  bool terminated;
  int steps = 1;                  // the world steps the transition spans
  bool episode_start = false;     // the first of its episode
};

struct Batch {
  core::Matrix observation, action, reward, next_observation, not_terminated, steps;  // reward etc.: B x 1
  // With a history of k rows (a recurrent actor's update): history[j] (B x obs_size) holds, for
  // each sampled transition, the observation row j - k steps before it in its flight, oldest first;
  // in_flight(b, j) is 1 where that row exists, 0 (and the row zeros) where the flight had not
  // begun yet or the row is no longer stored. The rows that exist are always the last ones.
  std::vector<core::Matrix> history;
  core::Matrix in_flight;
};

class ReplayBuffer {
 public:
  ReplayBuffer(int64_t capacity, int observation_size, int action_size);

  void push(const Transition& t);
  // Uniform with replacement, indices drawn from `rng`; fills `batch` (resized on first use), with
  // `history` rows of each transition's flight before it (the draws do not depend on it).
  void sample(int batch_size, base::Rng& rng, Batch& batch, int history = 0) const;

  int64_t size() const { return size_; }
  int64_t capacity() const { return capacity_; }
  int64_t cursor() const { return cursor_; }
  int observation_size() const { return obs_size_; }
  int action_size() const { return action_size_; }

  // Checkpointing, as state-dict entries under `prefix` (core/state_dict.h): metadata
  // "<prefix>size" and "<prefix>cursor", tensors "<prefix>observations", "<prefix>actions",
  // "<prefix>rewards", "<prefix>next_observations", "<prefix>terminated", "<prefix>steps" (one row
  // per stored transition, in storage order; a file without "steps", from before n-step returns,
  // holds one-step transitions), "<prefix>episode_starts" (absent in files from before recurrent
  // actors: none known, so a history runs back to the oldest row). load_state throws when they do not fit this buffer, and then
  // leaves it as it was.
  void save_state(core::TensorFile& file, const std::string& prefix) const;
  void load_state(const core::TensorFile& file, const std::string& prefix);

  // The same state as plain arrays: the stored rows (oldest storage slot first) and the cursor.
  struct Contents {
    std::vector<float> observations, actions, rewards, next_observations, terminated, steps, episode_starts;
    int64_t size = 0, cursor = 0;
  };
  Contents contents() const;
  void restore(const Contents& c);  // throws when sizes do not fit this buffer, changing nothing

 private:
  void reserve_for(int64_t rows);
  // How many rows before storage slot i belong to its flight and are still stored, up to `most`.
  int flight_rows_before(int64_t i, int most) const;

  int64_t capacity_;
  int obs_size_, action_size_;
  int64_t size_ = 0, cursor_ = 0;
  // Grown on demand (doubling) up to capacity: a short run does not pay for 1e6 rows.
  std::vector<float> obs_, action_, reward_, next_obs_, terminated_, steps_, episode_starts_;
};

}  // namespace sdnav::nets
