// The recurrent actor (agent.actor_recurrent_width): its spec, the replay's flight histories its
// update unrolls over, the update itself, and the state a flight carries through the seam.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/no_grad.h"
#include "nets/agent/agent.h"
#include "nets/agent/network.h"
#include "nets/agent/replay_buffer.h"
#include "nets/policies/model_file.h"
#include "nets/policies/policy.h"
#include "tests/nets/test_folder.h"

namespace sdnav::nets {
namespace {

constexpr int kState = 4;
constexpr int kRow = envs::kObservationSize + kState;

core::Matrix random_rows(int rows, int cols, uint64_t seed) {
  base::Rng rng(seed);
  core::Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

envs::Observation observation(uint64_t seed) {
  const core::Matrix m = random_rows(1, envs::kObservationSize, seed);
  envs::Observation o;
  std::copy_n(m.data(), envs::kObservationSize, o.begin());
  return o;
}

TEST(RecurrentActor, TheCellComesFirstAndItsOutputTakesTheStatesPlace) {
  for (const NetworkSpec& spec : {sddpg_actor_spec({}, kRow, HiddenNorm::none, kState),
                                  mlp_actor_spec({16}, kRow, HiddenNorm::none, kState)}) {
    EXPECT_EQ(spec.state, "recurrent");
    EXPECT_EQ(spec.state_width(), kState);
    EXPECT_EQ(spec.blocks.front().kind, BlockKind::gru);
    EXPECT_EQ(spec.blocks.front().sizes, (std::vector<int>{envs::kObservationSize, kState}));
    const nlohmann::json j = spec.to_json();
    EXPECT_EQ(j["state"], "recurrent");
    EXPECT_EQ(j["blocks"][0]["kind"], "gru");
    EXPECT_FALSE(j["blocks"][0].contains("hidden_activation"));
    EXPECT_FALSE(j["blocks"][1].contains("kind"));  // an MLP block is written as before
    EXPECT_EQ(NetworkSpec::from_json(j).to_json(), j);

    base::Rng rng(1);
    Network actor(spec, rng);
    EXPECT_EQ(actor.named_parameters()[0].first, "recurrent.weight_ih");
    core::NoGradGuard no_grad;
    core::Matrix rows = random_rows(3, kRow, 2);
    const Network::Step step = actor.step({core::Tensor(rows)});
    EXPECT_EQ(step.output.value(), actor.forward({core::Tensor(rows)}).value());
    EXPECT_EQ(step.state.value(), actor.next_state({core::Tensor(rows)}).value());
    // The previous state changes the action: the cell reads it and the global network reads the cell.
    rows.rightCols(kState).setZero();
    EXPECT_NE(actor.forward({core::Tensor(rows)}).value(), step.output.value());
  }
  // Without a state the specs are those of before, key for key.
  EXPECT_FALSE(sddpg_actor_spec({}).to_json().contains("state"));
  EXPECT_EQ(sddpg_actor_spec({}).state_width(), 0);
}

TEST(RecurrentActor, ASpecWhoseStateIsNotTheRowsLastColumnsIsRefused) {
  const NetworkSpec spec = sddpg_actor_spec({}, kRow, HiddenNorm::none, kState);
  nlohmann::json j = spec.to_json();
  j["blocks"][0]["inputs"][1]["begin"] = 0;  // the state read from the observation's columns
  j["blocks"][0]["inputs"][1]["end"] = kState;
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
  j = spec.to_json();
  j["blocks"][0]["sizes"][1] = kState + 1;  // a hidden size its state input does not have
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
  j = spec.to_json();
  j["state"] = "global";  // an MLP cannot be a state
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
  j = spec.to_json();
  j["blocks"][0]["kind"] = "lstm";
  EXPECT_THROW(NetworkSpec::from_json(j), std::runtime_error);
}

// The cell reads the observation; what a memory kind adds reaches the global network only.
TEST(RecurrentActor, TheCellReadsTheObservationAndTheStateOnly) {
  const int memory = memory_width("previous_action");
  const NetworkSpec spec = sddpg_actor_spec({}, kRow + memory, HiddenNorm::none, kState);
  const BlockSpec& cell = spec.blocks.front();
  ASSERT_EQ(cell.inputs.size(), 2u);
  EXPECT_EQ(cell.inputs[0].end, envs::kObservationSize);
  EXPECT_EQ(cell.inputs[1].begin, envs::kObservationSize + memory);
  EXPECT_EQ(spec.blocks.back().inputs[2].end, envs::kObservationSize + memory);  // the global network's row
}

// The critic reads the state (agent.critic_reads_actor_state, the default), or is blind to it.
TEST(RecurrentActor, TheCriticReadsTheStateUnlessToldNotTo) {
  for (const int unread : {0, kState}) {
    base::Rng rng(3);
    Network critic(critic_spec({16}, kRow, HiddenNorm::none, unread), rng);
    core::NoGradGuard no_grad;
    core::Matrix rows = random_rows(4, kRow, 4);
    const core::Tensor action(random_rows(4, envs::kActionSize, 5));
    const core::Matrix q = critic.forward({core::Tensor(rows), action}).value();
    rows.rightCols(kState).setRandom();
    EXPECT_EQ(critic.forward({core::Tensor(rows), action}).value() == q, unread > 0) << "unread " << unread;
  }
}

// Transitions whose observation's first column is their index.
void push(ReplayBuffer& buffer, int index, bool episode_start) {
  const std::vector<float> obs(2, float(index)), next(2, float(index + 1)), action(1, 0.0f);
  buffer.push({obs.data(), action.data(), 0.0f, next.data(), false, 1, episode_start});
}

// The history of the row sampled at `row`: the indices it holds, -1 where it holds none.
std::vector<int> history_of(const Batch& batch, int row) {
  std::vector<int> out;
  for (size_t j = 0; j < batch.history.size(); ++j)
    out.push_back(batch.in_flight(row, static_cast<Eigen::Index>(j)) == 1.0f ? int(batch.history[j](row, 0)) : -1);
  return out;
}

TEST(RecurrentActor, AHistoryIsTheFlightsRowsBeforeTheSampledOneAndStopsAtItsStart) {
  ReplayBuffer buffer(100, 2, 1);
  for (int i = 0; i < 12; ++i) push(buffer, i, i == 0 || i == 5);  // episodes 0-4 and 5-11
  base::Rng rng(6);
  Batch batch;
  buffer.sample(64, rng, batch, 3);
  ASSERT_EQ(batch.history.size(), 3u);
  for (int row = 0; row < 64; ++row) {
    const int i = int(batch.observation(row, 0));
    const int start = i < 5 ? 0 : 5;
    std::vector<int> expected;
    for (int back = 3; back >= 1; --back) expected.push_back(i - back >= start ? i - back : -1);
    EXPECT_EQ(history_of(batch, row), expected) << "row of transition " << i;
    for (int j = 0; j < 3; ++j)
      if (expected[j] < 0) {
        EXPECT_EQ(batch.history[j](row, 1), 0.0f) << "a row before the flight is zeros";
      }
  }
  // The draws do not depend on the history: the same rows come without it.
  base::Rng again(6);
  Batch plain;
  buffer.sample(64, again, plain);
  EXPECT_EQ(plain.observation, batch.observation);
  EXPECT_TRUE(plain.history.empty());
}

TEST(RecurrentActor, AHistoryNeverReachesRowsTheBufferNoLongerHolds) {
  ReplayBuffer buffer(6, 2, 1);
  for (int i = 0; i < 10; ++i) push(buffer, i, i == 0);  // one long episode; rows 0-3 overwritten
  base::Rng rng(7);
  Batch batch;
  buffer.sample(64, rng, batch, 4);
  for (int row = 0; row < 64; ++row) {
    const int i = int(batch.observation(row, 0));
    for (int j = 0; j < 4; ++j) {
      const int want = i - 4 + j;
      EXPECT_EQ(history_of(batch, row)[j], want >= 4 ? want : -1) << "row of transition " << i;
    }
  }
  // The starts travel through a checkpoint: a restored buffer gives the same histories.
  core::TensorFile file;
  buffer.save_state(file, "replay.");
  ReplayBuffer restored(6, 2, 1);
  restored.load_state(file, "replay.");
  base::Rng a(8), b(8);
  Batch from_saved, from_live;
  buffer.sample(32, a, from_live, 4);
  restored.sample(32, b, from_saved, 4);
  EXPECT_EQ(from_live.in_flight, from_saved.in_flight);
}

AgentConfig recurrent_config() {
  AgentConfig c = AgentConfig::defaults("sddpg");
  c.sddpg_actor.global_hidden = {16, 16};
  c.critic_hidden = {16, 16};
  c.batch_size = 8;
  c.learning_starts = 8;
  c.actor_recurrent_width = kState;
  c.actor_sequence_length = 3;
  return c;
}

Batch recurrent_batch(uint64_t seed, int history) {
  Batch b;
  b.observation = random_rows(8, kRow, seed);
  b.next_observation = random_rows(8, kRow, seed + 1);
  b.action = random_rows(8, envs::kActionSize, seed + 2);
  b.reward = random_rows(8, 1, seed + 3);
  b.not_terminated = core::Matrix::Ones(8, 1);
  b.steps = core::Matrix::Ones(8, 1);
  for (int j = 0; j < history; ++j) b.history.push_back(random_rows(8, kRow, seed + 10 + j));
  b.in_flight = core::Matrix::Ones(8, history);
  return b;
}

std::vector<core::Matrix> actor_parameters(const Agent& agent) {
  std::vector<core::Matrix> out;
  for (const auto& [name, t] : agent.actor().named_parameters()) out.push_back(t.value());
  return out;
}

// The actor's update unrolls the cell over each row's history: another history gives another
// update, a history outside the flight (in_flight 0) none, and the burn-in steps no gradient.
TEST(RecurrentActor, TheActorsUpdateRunsTheCellOverTheFlightsHistory) {
  const AgentConfig c = recurrent_config();
  Agent base(c, 9);
  EXPECT_EQ(base.history_length(), 3);
  const Batch batch = recurrent_batch(20, 3);
  const auto after = [&](const Batch& b, const AgentConfig& config = recurrent_config()) {
    Agent agent(config, 9);
    agent.update(b);
    return actor_parameters(agent);
  };
  const std::vector<core::Matrix> updated = after(batch);
  EXPECT_NE(updated, actor_parameters(base));
  Batch other = batch;
  other.history[0] = random_rows(8, kRow, 99);
  EXPECT_NE(after(other), updated) << "the oldest history row reaches the update";
  Batch outside = batch, outside_other = other;
  outside.in_flight.setZero();
  outside_other.in_flight.setZero();
  EXPECT_EQ(after(outside), after(outside_other)) << "rows outside the flight are not read";
  // Burnt in, the oldest row sets the state the update starts from but passes no gradient: the
  // update still differs with it, and stays deterministic.
  AgentConfig burnt = recurrent_config();
  burnt.actor_burn_in = 2;
  EXPECT_NE(after(other, burnt), after(batch, burnt));
  EXPECT_EQ(after(batch, burnt), after(batch, burnt));
}

TEST(RecurrentActor, ActingHandsBackTheNextStateAndTheSettingsAreChecked) {
  Agent agent(recurrent_config(), 10);
  std::vector<float> row(kRow, 0.1f), next;
  const envs::Action a = agent.act(row, &next);
  ASSERT_EQ(next.size(), size_t(kState));
  std::copy(next.begin(), next.end(), row.end() - kState);
  EXPECT_NE(agent.act(row), a) << "the state it handed back changes the next action";
  for (const bool reads : {true, false}) {
    AgentConfig c = recurrent_config();
    c.critic_reads_actor_state = reads;
    for (const auto& [name, weight] : Agent(c, 10).all_parameters())
      if (name == "critic0.q.0.weight") {
        EXPECT_EQ(weight->cols(), kRow + envs::kActionSize - (reads ? 0 : kState));
      }
  }
  AgentConfig bad = recurrent_config();
  bad.actor_burn_in = 4;  // more than the sequence
  EXPECT_THROW(bad.validate(), std::runtime_error);
  EXPECT_EQ(AgentConfig::defaults("sddpg").actor_recurrent_width, 0);  // the paper's: none
}

class RecurrentModel : public ::testing::Test {
 protected:
  void SetUp() override {
    base::Rng rng(11);
    const Network actor(sddpg_actor_spec(SddpgActorSizes{}, kRow, HiddenNorm::none, kState), rng);
    save_model(path(), actor, model_info_for(world_, "sddpg", SpeedAction::change, 1, 1));
  }
  std::string path() const { return folder_.path("recurrent.safetensors"); }

  envs::EnvConfig world_ = envs::EnvConfig::preset("ENV-I");
  testing_support::TestFolder folder_{"sdnav_recurrent_actor_test"};
};

// A flight's policy feeds the actor its own previous state: the same observation after another
// history gives another action, and a reset starts from zeros again.
TEST_F(RecurrentModel, APolicyCarriesTheStateThroughAFlightAndAResetClearsIt) {
  const LoadedModel model = load_model(path());
  EXPECT_EQ(model.input_width(), kRow);
  const std::unique_ptr<Policy> policy = load_model_policy(path(), world_);
  EXPECT_EQ(policy->series(), "sddpg+gru");
  // The row of an observation and a state; the world's action on it, and the state it hands back.
  const auto row_of = [](const envs::Observation& o, const std::vector<float>& state) {
    std::vector<float> row(o.begin(), o.end());
    row.insert(row.end(), state.begin(), state.end());
    return row;
  };
  const auto act_on = [&model](const std::vector<float>& row, std::vector<float>* next = nullptr) {
    envs::Action action, outputs;
    std::vector<float> state(kState);
    actor_outputs(model, row.data(), 1, outputs.data(), state.data());
    act_rows(model, row.data(), 1, action.data());
    if (next) *next = state;
    return action;
  };
  const std::vector<float> zeros(kState, 0.0f);
  policy->reset();
  const envs::Action fresh = policy->act(observation(1));
  EXPECT_EQ(fresh, act_on(row_of(observation(1), zeros)));
  for (int t = 2; t < 6; ++t) policy->act(observation(t));
  EXPECT_NE(policy->act(observation(1)), fresh) << "the flight so far changes the action";
  policy->reset();
  EXPECT_EQ(policy->act(observation(1)), fresh);
  // The second step's row holds the state the first step handed back.
  std::vector<float> state;
  act_on(row_of(observation(1), zeros), &state);
  EXPECT_EQ(policy->act(observation(2)), act_on(row_of(observation(2), state)));
}

}  // namespace
}  // namespace sdnav::nets
