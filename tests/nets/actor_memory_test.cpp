// What a policy carries between steps: the previous action it sent, fed after the observation by
// every policy made from a model file that records it, reset at a mission's start.
#include "nets/memory/actor_memory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/base/rng.h"
#include "nets/policies/model_file.h"
#include "nets/policies/policy.h"
#include "tests/nets/test_folder.h"

namespace sdnav::nets {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

envs::Observation observation(int seed) {
  base::Rng rng(static_cast<uint64_t>(seed));
  envs::Observation o;
  for (float& v : o) v = static_cast<float>(rng.uniform(0.0, 1.0));
  return o;
}

std::vector<float> with_previous(const envs::Observation& o, const envs::Action& previous) {
  std::vector<float> row(o.begin(), o.end());
  row.insert(row.end(), previous.begin(), previous.end());
  return row;
}

TEST(FlightMemory, WithoutMemoryTheRowIsTheObservation) {
  FlightMemory memory;
  memory.remember(observation(0), {0.5f, -0.5f, 1.0f});
  const envs::Observation o = observation(1);
  EXPECT_EQ(memory.input_row(o), std::vector<float>(o.begin(), o.end()));
  EXPECT_EQ(actor_input_width("none"), envs::kObservationSize);
}

TEST(FlightMemory, ThePreviousActionFollowsTheObservationAndAResetClearsIt) {
  FlightMemory memory("previous_action");
  EXPECT_EQ(memory.input_width(), envs::kObservationSize + envs::kActionSize);
  EXPECT_EQ(memory.input_row(observation(1)), with_previous(observation(1), {0, 0, 0}));  // a mission's first step
  memory.remember(observation(0), {0.25f, -1.0f, 0.75f});
  EXPECT_EQ(memory.input_row(observation(2)), with_previous(observation(2), {0.25f, -1.0f, 0.75f}));
  memory.remember(observation(0), {-0.5f, 0.0f, 1.0f});
  EXPECT_EQ(memory.input_row(observation(3)), with_previous(observation(3), {-0.5f, 0.0f, 1.0f}));
  memory.reset();
  EXPECT_EQ(memory.input_row(observation(3)), with_previous(observation(3), {0, 0, 0}));
}

class ModelWithMemory : public ::testing::Test {
 protected:
  void SetUp() override {
    base::Rng rng(5);
    Network actor(sddpg_actor_spec(SddpgActorSizes{}, actor_input_width("previous_action")), rng);
    // A target speed: the world's action differs from the actor's, so the test sees which one
    // the memory holds.
    ModelInfo info = model_info_for(world_, "sddpg", SpeedAction::target, 1, 1);
    info.actor_memory = "previous_action";
    save_model(path(), actor, info);
  }
  std::string path() const { return folder_.path("memory.safetensors"); }

  // What the actor outputs, and what the world is sent, for one input row.
  envs::Action outputs(const LoadedModel& model, const std::vector<float>& row) const {
    envs::Action a;
    actor_outputs(model, row.data(), 1, a.data());
    return a;
  }
  envs::Action world_action(const LoadedModel& model, const std::vector<float>& row) const {
    envs::Action a;
    act_rows(model, row.data(), 1, a.data());
    return a;
  }

  envs::EnvConfig world_ = envs::EnvConfig::preset("ENV-I");
  testing_support::TestFolder folder_{"sdnav_actor_memory_test"};
};

// Step t's input holds the actor's output of step t-1 (not the world action it became), and a
// reset starts the next mission with zeros.
TEST_F(ModelWithMemory, APolicyFeedsTheActorItsPreviousOutputAndForgetsItAtReset) {
  const LoadedModel model = load_model(path());
  EXPECT_EQ(model.info.actor_memory, "previous_action");
  const std::unique_ptr<Policy> policy = load_model_policy(path(), world_);
  policy->reset();
  envs::Action previous{};
  for (int t = 0; t < 5; ++t) {
    const std::vector<float> row = with_previous(observation(10 + t), previous);
    EXPECT_EQ(policy->act(observation(10 + t)), world_action(model, row)) << "step " << t;
    const envs::Action sent = outputs(model, row);
    EXPECT_NE(sent, world_action(model, row)) << "the target speed makes them differ, or the test shows nothing";
    previous = sent;
  }
  // The memory matters: the same observation with and without it gives another action.
  EXPECT_NE(world_action(model, with_previous(observation(20), previous)),
            world_action(model, with_previous(observation(20), {0, 0, 0})));
  policy->act(observation(19));
  policy->reset();
  EXPECT_EQ(policy->act(observation(20)), world_action(model, with_previous(observation(20), {0, 0, 0})));
  EXPECT_EQ(policy->describe().at("actor_memory"), "previous_action");
  // Its own series: a model with a memory never joins the memoryless algorithm's rows.
  EXPECT_EQ(policy->series(), "sddpg+previous_action");
}

// Several flights at once keep one memory each.
TEST_F(ModelWithMemory, EachFlightOfABatchRemembersItsOwnAction) {
  const LoadedModel model = load_model(path());
  std::vector<FlightMemory> memories(2, FlightMemory("previous_action"));
  std::vector<FlightMemory> alone(2, FlightMemory("previous_action"));
  for (int t = 0; t < 3; ++t) {
    std::vector<float> observations;
    for (int r = 0; r < 2; ++r) {
      const envs::Observation o = observation(30 + 2 * t + r);
      observations.insert(observations.end(), o.begin(), o.end());
    }
    std::vector<float> actions(2 * envs::kActionSize);
    act_remembering(model, observations.data(), memories, actions.data());
    for (int r = 0; r < 2; ++r) {
      envs::Action one;
      act_remembering(model, observations.data() + r * envs::kObservationSize, std::span(&alone[r], 1), one.data());
      for (int i = 0; i < envs::kActionSize; ++i)
        EXPECT_NEAR(actions[r * envs::kActionSize + i], one[i], 1e-5) << "step " << t << " row " << r;
    }
  }
}

TEST_F(ModelWithMemory, TheFileRecordsTheMemoryAndAFileWithoutTheWordHasNone) {
  core::TensorFile file = core::read_safetensors(path());
  EXPECT_EQ(file.meta("actor_memory"), "previous_action");
  base::Rng rng(6);
  const Network plain(sddpg_actor_spec(SddpgActorSizes{}), rng);
  core::TensorFile old = model_to_tensor_file(plain, model_info_for(world_, "sddpg", SpeedAction::change, 1, 1));
  EXPECT_EQ(old.meta("actor_memory"), "none");
  old.metadata.erase("actor_memory");  // a file written before the memory was recorded
  old.metadata[std::string(kMetadataChecksumKey)] = metadata_checksum(old.metadata);
  EXPECT_EQ(model_from_tensor_file(old).info.actor_memory, "none");
  EXPECT_EQ(make_model_policy("old", model_from_tensor_file(old))->series(), "sddpg");
}

TEST_F(ModelWithMemory, AWrongWordOrAWidthThatDoesNotFitTheMemoryIsRefused) {
  core::TensorFile file = core::read_safetensors(path());
  file.metadata["actor_memory"] = "stack4";
  EXPECT_THAT([&] { model_from_tensor_file(file); },
              ThrowsMessage<core::FormatError>(HasSubstr(
                  "metadata 'actor_memory' is 'stack4', a memory kind this build does not know (it knows none, "
                  "previous_action")));
  EXPECT_EQ(file.meta("actor_memory_width"), "3");
  file.metadata["actor_memory"] = "previous_action";
  file.metadata["actor_memory_width"] = "5";
  EXPECT_THAT([&] { model_from_tensor_file(file); },
              ThrowsMessage<core::FormatError>(HasSubstr(
                  "metadata 'actor_memory_width' is 5, but this build's 'previous_action' memory is 3 columns wide")));
  // The network reads 23 columns, but the file (of a build that recorded no width) says it
  // remembers nothing.
  file.metadata.erase("actor_memory_width");
  file.metadata["actor_memory"] = "none";
  file.metadata[std::string(kMetadataChecksumKey)] = metadata_checksum(file.metadata);
  const std::string edited = folder_.path("edited.safetensors");
  core::write_safetensors_atomic(edited, file);
  EXPECT_THAT([&] { load_model_policy(edited, world_); },
              ThrowsMessage<std::runtime_error>(HasSubstr("the actor must map one input of 20 columns")));
}

}  // namespace
}  // namespace sdnav::nets
