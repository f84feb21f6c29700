#include "nets/agent/replay_buffer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace sdnav::nets {
namespace {

// A transition whose every float encodes its index, so a sampled row can be traced back.
struct Row {
  std::vector<float> obs, action, next;
  explicit Row(int i) : obs(2, float(i)), action(1, float(-i)), next(2, float(i + 1000)) {}
};

void push_index(ReplayBuffer& b, int i, bool terminated = false) {
  Row r(i);
  b.push({r.obs.data(), r.action.data(), float(10 * i), r.next.data(), terminated});
}

TEST(ReplayBuffer, SampledRowsAreWholeStoredTransitions) {
  ReplayBuffer b(100, 2, 1);
  for (int i = 0; i < 50; ++i) push_index(b, i, i % 7 == 0);
  base::Rng rng(1);
  Batch batch;
  b.sample(64, rng, batch);
  ASSERT_EQ(batch.observation.rows(), 64);
  for (int row = 0; row < 64; ++row) {
    const int i = int(batch.observation(row, 0));
    EXPECT_EQ(batch.observation(row, 1), float(i));
    EXPECT_EQ(batch.action(row, 0), float(-i));
    EXPECT_EQ(batch.reward(row, 0), float(10 * i));
    EXPECT_EQ(batch.next_observation(row, 0), float(i + 1000));
    EXPECT_EQ(batch.not_terminated(row, 0), i % 7 == 0 ? 0.0f : 1.0f);
  }
}

TEST(ReplayBuffer, OverwritesOldestWhenFull) {
  ReplayBuffer b(10, 2, 1);
  for (int i = 0; i < 25; ++i) push_index(b, i);
  EXPECT_EQ(b.size(), 10);
  EXPECT_EQ(b.cursor(), 5);
  base::Rng rng(2);
  Batch batch;
  std::set<int> seen;
  for (int k = 0; k < 20; ++k) {
    b.sample(32, rng, batch);
    for (int row = 0; row < 32; ++row) seen.insert(int(batch.observation(row, 0)));
  }
  EXPECT_EQ(seen, (std::set<int>{15, 16, 17, 18, 19, 20, 21, 22, 23, 24}));
}

TEST(ReplayBuffer, SamplingIsUniform) {
  ReplayBuffer b(4, 2, 1);
  for (int i = 0; i < 4; ++i) push_index(b, i);
  base::Rng rng(3);
  Batch batch;
  std::vector<int> counts(4, 0);
  for (int k = 0; k < 1000; ++k) {
    b.sample(40, rng, batch);
    for (int row = 0; row < 40; ++row) ++counts[int(batch.observation(row, 0))];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // 4 sigma of Binomial(40000, 1/4)
}

TEST(ReplayBuffer, RestoredBufferSamplesIdentically) {
  ReplayBuffer a(8, 2, 1);
  for (int i = 0; i < 13; ++i) push_index(a, i, i == 3);
  ReplayBuffer b(8, 2, 1);
  b.restore(a.contents());
  EXPECT_EQ(b.size(), a.size());
  EXPECT_EQ(b.cursor(), a.cursor());
  base::Rng ra(9), rb(9);
  Batch x, y;
  a.sample(16, ra, x);
  b.sample(16, rb, y);
  EXPECT_EQ(x.observation, y.observation);
  EXPECT_EQ(x.not_terminated, y.not_terminated);
  push_index(a, 99);
  push_index(b, 99);
  EXPECT_EQ(a.contents().observations, b.contents().observations);
}

TEST(ReplayBuffer, RestoreRefusesContentsOfAnotherShape) {
  ReplayBuffer a(8, 2, 1);
  for (int i = 0; i < 3; ++i) push_index(a, i);
  ReplayBuffer small(2, 2, 1);
  EXPECT_THROW(small.restore(a.contents()), std::runtime_error);
  ReplayBuffer::Contents broken = a.contents();
  broken.rewards.pop_back();
  ReplayBuffer b(8, 2, 1);
  EXPECT_THROW(b.restore(broken), std::runtime_error);
}

// The saved size and cursor are read strictly: a malformed one is refused, naming its key.
TEST(ReplayBuffer, AMalformedSavedCountIsRefusedNamingItsKey) {
  ReplayBuffer a(8, 2, 1);
  for (int i = 0; i < 3; ++i) push_index(a, i);
  core::TensorFile file;
  a.save_state(file, "replay.");
  for (const char* text : {"3x", "-3", "1e3", " 3"}) {
    core::TensorFile bad = file;
    bad.metadata["replay.cursor"] = text;
    ReplayBuffer b(8, 2, 1);
    EXPECT_THAT([&] { b.load_state(bad, "replay."); },
                testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(
                    std::string("checkpoint entry 'replay.cursor' must be a whole number in [0, 9223372036854775807], got '") +
                    text + "'")));
  }
  ReplayBuffer b(8, 2, 1);
  b.load_state(file, "replay.");
  EXPECT_EQ(std::pair(b.size(), b.cursor()), std::pair(a.size(), a.cursor()));
}

// A saved state that does not fit (here its last tensor is cut short) leaves the buffer's rows,
// size and cursor as they were.
TEST(ReplayBuffer, ALoadThatFailsHalfWayLeavesTheBufferAsItWas) {
  ReplayBuffer a(8, 2, 1);
  for (int i = 0; i < 5; ++i) push_index(a, i);
  core::TensorFile file;
  a.save_state(file, "replay.");
  for (core::TensorRecord& r : file.tensors)
    if (r.name == "replay.terminated") {
      r.shape[0] -= 1;
      r.data.pop_back();
    }
  ReplayBuffer b(8, 2, 1);
  for (int i = 0; i < 3; ++i) push_index(b, 100 + i, true);
  const ReplayBuffer::Contents before = b.contents();
  EXPECT_THROW(b.load_state(file, "replay."), std::runtime_error);
  const ReplayBuffer::Contents after = b.contents();
  EXPECT_EQ(std::pair(after.size, after.cursor), std::pair(before.size, before.cursor));
  EXPECT_EQ(after.observations, before.observations);
  EXPECT_EQ(after.actions, before.actions);
  EXPECT_EQ(after.rewards, before.rewards);
  EXPECT_EQ(after.next_observations, before.next_observations);
  EXPECT_EQ(after.terminated, before.terminated);
}

TEST(ReplayBuffer, EmptyBufferCannotBeSampled) {
  ReplayBuffer b(8, 2, 1);
  base::Rng rng(0);
  Batch batch;
  EXPECT_THROW(b.sample(1, rng, batch), std::logic_error);
  EXPECT_THROW(ReplayBuffer(0, 2, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sdnav::nets
