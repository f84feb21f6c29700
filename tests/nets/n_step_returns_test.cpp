// n-step transitions from an episode's steps, checked by hand, and the one-step path unchanged.
#include "nets/agent/n_step_returns.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/base/rng.h"

namespace sdnav::nets {
namespace {

// Step t's row is {t}, its action {t, 0, 0}, its reward rewards[t]; the next row {t + 1}.
std::vector<std::vector<float>> stored_rows(int n, const std::vector<double>& rewards, bool terminated,
                                            ReplayBuffer& replay) {
  NStepReturns returns(n, 0.5);
  for (size_t t = 0; t < rewards.size(); ++t) {
    const bool last = t + 1 == rewards.size();
    returns.step({float(t)}, {float(t), 0, 0}, rewards[t], {float(t + 1)}, last && terminated, last, replay);
  }
  std::vector<std::vector<float>> rows;  // obs, action, reward, next obs, not terminated, steps
  const ReplayBuffer::Contents c = replay.contents();
  for (int64_t i = 0; i < c.size; ++i)
    rows.push_back({c.observations[i], c.actions[3 * i], c.rewards[i], c.next_observations[i], 1 - c.terminated[i],
                    c.steps[i]});
  return rows;
}

TEST(NStepReturns, EachStepSpansNStepsAndTheEpisodesEndEveryStepLeft) {
  ReplayBuffer replay(100, 1, 3);
  // γ = 0.5, n = 3, rewards 1, 2, 4, 8 and a collision at the 4th step.
  const auto rows = stored_rows(3, {1, 2, 4, 8}, /*terminated=*/true, replay);
  const std::vector<std::vector<float>> want = {
      {0, 0, 1 + 0.5f * 2 + 0.25f * 4, 3, 1, 3},  // s0 → s3, bootstrapped γ³ later
      {1, 1, 2 + 0.5f * 4 + 0.25f * 8, 4, 0, 3},  // s1 → s4: the collision ends it
      {2, 2, 4 + 0.5f * 8, 4, 0, 2},
      {3, 3, 8, 4, 0, 1}};
  EXPECT_EQ(rows, want);
}

TEST(NStepReturns, ATimeLimitEndsThePendingStepsStillBootstrapping) {
  ReplayBuffer replay(100, 1, 3);
  const auto rows = stored_rows(5, {1, 1}, /*terminated=*/false, replay);
  const std::vector<std::vector<float>> want = {{0, 0, 1.5f, 2, 1, 2}, {1, 1, 1, 2, 1, 1}};
  EXPECT_EQ(rows, want);
}

TEST(NStepReturns, OneStepStoresEveryStepAsItIs) {
  ReplayBuffer replay(100, 1, 3);
  const auto rows = stored_rows(1, {0.1, 0.2}, /*terminated=*/true, replay);
  const std::vector<std::vector<float>> want = {{0, 0, 0.1f, 1, 1, 1}, {1, 1, 0.2f, 2, 0, 1}};
  EXPECT_EQ(rows, want);
  EXPECT_THROW(NStepReturns(0, 0.99), std::invalid_argument);
}

TEST(NStepReturns, TheStepsTravelThroughACheckpointAndOldFilesHoldOneStepRows) {
  ReplayBuffer replay(100, 1, 3);
  stored_rows(3, {1, 2, 4, 8}, /*terminated=*/false, replay);
  core::TensorFile file;
  replay.save_state(file, "replay.");
  ReplayBuffer restored(100, 1, 3);
  restored.load_state(file, "replay.");
  EXPECT_EQ(restored.contents().steps, replay.contents().steps);
  std::erase_if(file.tensors, [](const core::TensorRecord& t) { return t.name == "replay.steps"; });
  restored.load_state(file, "replay.");
  EXPECT_EQ(restored.contents().steps, std::vector<float>(4, 1.0f));
}

}  // namespace
}  // namespace sdnav::nets
