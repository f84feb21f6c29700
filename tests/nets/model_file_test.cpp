// Model files: a saved network comes back bit for bit from the file alone, and every way the
// metadata or the tensors can disagree with the architecture is refused by name.
#include "nets/policies/model_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <set>

#include "core/base/files.h"
#include "core/base/rng.h"
#include "core/isa.h"
#include "core/no_grad.h"
#include "envs/observation.h"
#include "nets/agent/agent_config.h"
#include "nets/policies/policy.h"
#include "tests/nets/test_folder.h"

namespace sdnav::nets {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

core::Matrix random_batch(base::Rng& rng, int rows, int cols) {
  core::Matrix m(rows, cols);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
  return m;
}

core::Matrix run(Network& net, base::Rng& rng) {
  core::NoGradGuard no_grad;
  std::vector<core::Tensor> inputs;
  for (const auto& [name, width] : net.spec().inputs) inputs.emplace_back(random_batch(rng, 5, width));
  return net.forward(inputs).value();
}

ModelInfo sample_info() {
  ModelInfo info = model_info_for(envs::EnvConfig{}, "sddpg_nav", SpeedAction::change, 12345678901234ull, 2000);
  info.source_revision = "abc123";
  return info;
}

void expect_same_parameters(const Network& a, const Network& b) {
  const auto pa = a.named_parameters();
  const auto pb = b.named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].first, pb[i].first);
    const core::Matrix& x = pa[i].second.value();
    const core::Matrix& y = pb[i].second.value();
    ASSERT_EQ(x.rows(), y.rows());
    ASSERT_EQ(x.cols(), y.cols());
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(float)), 0) << pa[i].first;
  }
}

class ModelFileTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return folder_.path(name); }

  base::Rng rng_{7};
  Network actor_{sddpg_actor_spec(SddpgActorSizes{}), rng_};
  testing_support::TestFolder folder_{"sdnav_model_file_test"};
};

TEST_F(ModelFileTest, SaveLoadRebuildsTheSameNetworkFromTheFileAlone) {
  save_model(path("actor.safetensors"), actor_, sample_info());
  const LoadedModel loaded = load_model(path("actor.safetensors"));
  EXPECT_EQ(loaded.network->spec().to_json(), actor_.spec().to_json());
  expect_same_parameters(actor_, *loaded.network);
  base::Rng a(3), b(3);
  const core::Matrix expected = run(actor_, a);
  const core::Matrix actual = run(*loaded.network, b);
  EXPECT_EQ(std::memcmp(expected.data(), actual.data(), expected.size() * sizeof(float)), 0);

  EXPECT_EQ(loaded.info.algorithm, "sddpg_nav");
  EXPECT_EQ(loaded.info.seed, 12345678901234ull);
  EXPECT_EQ(loaded.info.episodes, 2000);
  EXPECT_EQ(loaded.info.source_revision, "abc123");
  EXPECT_EQ(loaded.info.env, envs::EnvConfig{}.to_json());
  EXPECT_EQ(loaded.info.action_scale, action_scale_json(envs::EnvConfig{}));
  EXPECT_EQ(loaded.observation_layout, observation_layout_json());
}

// The info keys are one table: each is written, read back to the value it was written from, and
// either shown by a model policy's describe() or named here as too large to show.
TEST_F(ModelFileTest, EveryInfoKeyIsWrittenReadBackAndDescribedOrTooLargeToBe) {
  ModelInfo info = sample_info();
  info.speed_action = SpeedAction::stoppable_target;
  info.goal_distance_limit = 1800;
  info.isa_level = "x86-64-v2";
  const core::TensorFile file = model_to_tensor_file(actor_, info);
  const LoadedModel loaded = model_from_tensor_file(file);
  const std::set<std::string> too_large = {"env", "action_scale"};
  std::set<std::string> described;
  for (const ModelInfoKey& k : model_info_keys()) {
    ASSERT_TRUE(file.metadata.count(k.key)) << k.key << " is not written";
    EXPECT_EQ(k.write(loaded.info), file.meta(k.key)) << k.key << " does not read back to what was written";
    if (k.describe) described.insert(k.key);
    else EXPECT_TRUE(too_large.count(k.key)) << k.key << " is neither described nor too large to be";
  }
  EXPECT_EQ(described.size() + too_large.size(), model_info_keys().size());
  const nlohmann::json shown = make_model_policy("m.safetensors", loaded)->describe();
  for (const std::string& key : described) EXPECT_TRUE(shown.contains(key)) << key << " is not in describe()";
  EXPECT_EQ(shown.at("goal_distance_limit"), 1800.0);
  EXPECT_EQ(shown.at("speed_action"), "stoppable_target");
  EXPECT_EQ(shown.at("isa_level"), "x86-64-v2");
}

TEST_F(ModelFileTest, EveryNetworkKindRoundTrips) {
  for (const NetworkSpec& spec : {mlp_actor_spec({16, 8}), critic_spec({16, 8}),
                                  sddpg_actor_spec({}, envs::kObservationSize, HiddenNorm::layer_norm)}) {
    Network net(spec, rng_);
    save_model(path(std::string(to_string(spec.kind))), net, sample_info());
    const LoadedModel loaded = load_model(path(std::string(to_string(spec.kind))));
    EXPECT_EQ(loaded.network->spec().kind, spec.kind);
    EXPECT_EQ(loaded.network->spec().to_json(), spec.to_json());
    expect_same_parameters(net, *loaded.network);
  }
}

TEST_F(ModelFileTest, FileHoldsPyTorchShapesAndEveryDocumentedKey) {
  const core::TensorFile file = model_to_tensor_file(actor_, sample_info());
  EXPECT_EQ(file.at("sub_obstacle.0.weight").shape, (std::vector<int64_t>{32, 12}));
  EXPECT_EQ(file.at("sub_obstacle.0.bias").shape, (std::vector<int64_t>{32}));
  EXPECT_EQ(file.at("global.4.weight").shape, (std::vector<int64_t>{3, 64}));
  for (const char* key : {"format", "format_version", "network", "observation_layout", "action_scale", "env",
                          "algorithm", "seed", "episodes", "source_revision", "isa_level"}) {
    EXPECT_TRUE(file.metadata.count(key)) << key;
  }
  EXPECT_EQ(file.meta("format"), "sdnav-model");
  EXPECT_EQ(file.meta("observation_layout"), R"({"internal":[0,4],"ranges":[4,16],"target":[16,20]})");
}

// What a results file says of a model (Policy::describe) names every entry of the model file's
// own record of it: its provenance and policy settings, everything but the file's structure
// (format, network, layouts, scales, the training world) and its checksums.
TEST_F(ModelFileTest, APolicyDescribesEveryInfoEntryOfItsFile) {
  save_model(path("m.safetensors"), actor_, sample_info());
  const nlohmann::json described = load_model_policy(path("m.safetensors"))->describe();
  const std::set<std::string> structure = {"format",       "format_version", "network",
                                           "observation_layout", "action_scale", "env",
                                           std::string(core::kChecksumKey), std::string(kMetadataChecksumKey)};
  int entries = 0;
  for (const auto& [key, value] : core::read_safetensors(path("m.safetensors")).metadata) {
    if (structure.contains(key)) continue;
    ++entries;
    EXPECT_TRUE(described.contains(key)) << "describe() leaves out the model file's '" << key << "'";
  }
  EXPECT_GE(entries, 8);
}

TEST_F(ModelFileTest, EmptySourceRevisionBecomesTheBuildRevision) {
  ModelInfo info = sample_info();
  info.source_revision.clear();
  EXPECT_EQ(model_to_tensor_file(actor_, info).meta("source_revision"), source_revision());
  EXPECT_FALSE(source_revision().empty());
}

// The metadata checksum over the file as it would have been written without `key`.
void drop_entry(core::TensorFile& file, const std::string& key) {
  file.metadata.erase(key);
  file.metadata.erase(std::string(kMetadataChecksumKey));
  file.metadata[std::string(kMetadataChecksumKey)] = metadata_checksum(file.metadata);
}

// The level that trained a model is kept for provenance; files from before it was recorded load.
TEST_F(ModelFileTest, RecordsTheBuildLevelAndReadsFilesWithoutOne) {
  core::TensorFile file = model_to_tensor_file(actor_, sample_info());
  EXPECT_EQ(file.meta("isa_level"), core::isa_level());
  EXPECT_EQ(model_from_tensor_file(file).info.isa_level, core::isa_level());
  drop_entry(file, "isa_level");
  EXPECT_EQ(model_from_tensor_file(file).info.isa_level, "");
}

class ModelFileRules : public ModelFileTest {
 protected:
  core::TensorFile file_ = model_to_tensor_file(actor_, sample_info());
  void expect_rejected(const std::string& part) {
    EXPECT_THAT([&] { model_from_tensor_file(file_); }, ThrowsMessage<core::FormatError>(HasSubstr(part)));
  }
};

TEST_F(ModelFileRules, MissingTensor) {
  file_.tensors.erase(file_.tensors.begin() + 3);
  expect_rejected("missing tensor 'sub_obstacle.2.bias' required by the network");
}

TEST_F(ModelFileRules, ExtraTensor) {
  file_.tensors.push_back({"global.6.weight", {3, 3}, std::vector<float>(9, 0.0f)});
  expect_rejected("unexpected tensor 'global.6.weight' is not a parameter of the network");
}

TEST_F(ModelFileRules, WrongShape) {
  for (auto& t : file_.tensors) {
    if (t.name == "sub_target.0.weight") t.shape = {4, 32};  // transposed: same numel
  }
  expect_rejected("tensor 'sub_target.0.weight' has shape [4, 32], the network needs [32, 4]");
  core::TensorFile bias_as_matrix = model_to_tensor_file(actor_, sample_info());
  for (auto& t : bias_as_matrix.tensors) {
    if (t.name == "global.0.bias") t.shape = {1, 64};
  }
  EXPECT_THAT([&] { model_from_tensor_file(bias_as_matrix); },
              ThrowsMessage<core::FormatError>(HasSubstr("'global.0.bias' has shape [1, 64], the network needs [64]")));
}

// A few bytes of metadata claiming huge layers must not make the loader allocate them: the
// tensors are checked against the spec before the network is built.
TEST_F(ModelFileRules, HugeClaimedLayersAreRefusedBeforeAllocation) {
  Network small(mlp_actor_spec({64, 64}), rng_);
  file_ = model_to_tensor_file(small, sample_info());
  nlohmann::json spec = small.spec().to_json();
  spec["blocks"][0]["sizes"] = {20, 65536, 65536, 3};  // 16 GiB of floats if it were built
  file_.metadata["network"] = spec.dump();
  expect_rejected("tensor 'actor.0.weight' has shape [64, 20], the network needs [65536, 20]");
}

TEST_F(ModelFileRules, WrongFormatOrVersion) {
  file_.metadata["format"] = "something-else";
  expect_rejected("metadata 'format' is 'something-else', expected 'sdnav-model'");
  file_.metadata["format"] = "sdnav-model";
  file_.metadata["format_version"] = "2";
  expect_rejected("unsupported format_version '2'");
}

TEST_F(ModelFileRules, MissingKey) {
  file_.metadata.erase("env");
  expect_rejected("missing metadata key 'env'");
}

TEST_F(ModelFileRules, NetworkNotJsonOrInvalid) {
  file_.metadata["network"] = "{not json";
  expect_rejected("metadata malformed: 'network' is not JSON");
  nlohmann::json spec = actor_.spec().to_json();
  spec["blocks"][2]["sizes"][0] = 24;
  file_.metadata["network"] = spec.dump();
  expect_rejected("metadata malformed: 'network': network spec: block \"global\" receives 26 columns but sizes[0] is 24");
}

TEST_F(ModelFileRules, MalformedScalarsAndObjects) {
  file_.metadata["seed"] = "-3";
  expect_rejected("'seed' must be a non-negative integer, got '-3'");
  file_.metadata["seed"] = "7";
  file_.metadata["episodes"] = "12abc";
  expect_rejected("'episodes' must be a non-negative integer, got '12abc'");
  file_.metadata["episodes"] = "12";
  file_.metadata["action_scale"] = "[2, 0.7, 1]";
  expect_rejected("'action_scale' must be a JSON object, got array");
}

TEST_F(ModelFileRules, ObservationLayoutFromAnotherBuild) {
  file_.metadata["observation_layout"] = R"({"internal":[0,3],"ranges":[3,19],"target":[19,23]})";
  expect_rejected("observation_layout {\"internal\":[0,3],\"ranges\":[3,19],\"target\":[19,23]} differs");
}

TEST_F(ModelFileTest, LoadErrorsNameTheFile) {
  const std::string file = path("actor.safetensors");
  save_model(file, actor_, sample_info());
  std::string bytes = base::read_file_bytes(file);
  bytes[bytes.size() - 1] ^= 0x40;
  base::write_file_atomic(file, bytes);
  EXPECT_THAT([&] { load_model(file); }, ThrowsMessage<core::FormatError>(HasSubstr(file + ": checksum mismatch")));
  core::TensorFile no_network = model_to_tensor_file(actor_, sample_info());
  no_network.metadata.erase("network");
  core::write_safetensors_atomic(file, no_network);
  EXPECT_THAT([&] { load_model(file); },
              ThrowsMessage<core::FormatError>(HasSubstr(file + ": missing metadata key 'network'")));
}

// The fixture written by tests/data/models/make_fixtures.py (Python, random weights) loads too. It
// is a version-1 file of the earliest kind (docs/model-format.md, "Versions read"): no
// speed_action, goal_distance_limit, actor_memory or isa_level, and an env of one key.
TEST(ModelFileFixture, LoadsTheModelWrittenByPython) {
  const std::string path = std::string(SDNAV_TEST_DATA_DIR) + "/models/tiny_actor.safetensors";
  const core::TensorFile file = core::read_safetensors(path);
  for (const char* key : {"speed_action", "goal_distance_limit", "actor_memory", "isa_level"})
    EXPECT_FALSE(file.metadata.count(key)) << key;
  const LoadedModel loaded = load_model(path);
  EXPECT_EQ(loaded.network->spec().kind, NetworkKind::sddpg_actor);
  EXPECT_EQ(loaded.network->spec().output_size(), envs::kActionSize);
  EXPECT_EQ(loaded.info.seed, 4u);
  EXPECT_EQ(loaded.network->named_parameters().size(), 18u);
  EXPECT_EQ(loaded.info.speed_action, SpeedAction::change);
  EXPECT_EQ(loaded.info.goal_distance_limit, 0);
  EXPECT_EQ(loaded.info.actor_memory, "none");
  EXPECT_EQ(loaded.info.isa_level, "");
  EXPECT_EQ(observation_scale_mismatch(loaded.info, envs::EnvConfig{}), "");  // its absent settings: the paper's
}


TEST(ModelFileScales, AWorldWithOtherObservationScalesIsNamed) {
  const envs::EnvConfig trained = envs::EnvConfig::preset("ENV-I");
  const ModelInfo info = model_info_for(trained, "sddpg", SpeedAction::change, 0, 1);
  EXPECT_EQ(observation_scale_mismatch(info, trained), "");
  EXPECT_EQ(observation_scale_mismatch(info, envs::EnvConfig::preset("ENV-III")), "");  // area is not a scale
  envs::EnvConfig other = trained;
  other.target_distance_scale = 300;
  EXPECT_EQ(observation_scale_mismatch(info, other), "target_distance_scale was 1800.0 in training but is 300.0 in this world");
  EXPECT_EQ(observation_scale_mismatch(ModelInfo{}, other), "");  // no env metadata: nothing to check
}


// Loading a policy to fly in a world checks the scales on the one load.
TEST_F(ModelFileTest, APolicyForAWorldWithOtherScalesIsRefused) {
  envs::EnvConfig trained;
  trained.target_distance_scale = 300;
  save_model(path("actor.safetensors"), actor_, model_info_for(trained, "sddpg", SpeedAction::change, 1, 1));
  EXPECT_THAT([&] { load_model_policy(path("actor.safetensors"), envs::EnvConfig{}); },
              ThrowsMessage<std::runtime_error>(::testing::HasSubstr(
                  "target_distance_scale was 300.0 in training but is 1800.0 in this world")));
  EXPECT_NE(load_model_policy(path("actor.safetensors"), trained), nullptr);
}

// A reward setting is a training signal, not part of what an observation means: a model trained
// with any reward flies in the presets as they are.
TEST_F(ModelFileTest, RewardSettingsNeverMakeAWorldRefuseAModel) {
  envs::EnvConfig trained = envs::EnvConfig::preset("ENV-I");
  trained.obstacle_penalty_scale = 0;
  trained.step_reward = -1;
  trained.target_reward = envs::TargetReward::potential;
  trained.target_reward_scale = 0.5;
  trained.obstacle_reward = envs::ObstacleReward::potential;
  trained.shaping_gamma = 0.9;
  trained.approach_gain_limit = envs::ApproachGainLimit::stopping;
  trained.ground_penalty_scale = 3;
  trained.ground_clearance = 40;
  trained.arrival_reward = 100;
  trained.collision_reward = -50;
  trained.stray_penalty = -1;
  trained.approach_exponent = 0.01;
  trained.approach_distance = envs::ApproachDistance::horizontal;
  trained.walls_in_obstacle_reward = false;
  trained.reward_mode = envs::RewardMode::sparse;
  save_model(path("actor.safetensors"), actor_, model_info_for(trained, "sddpg", SpeedAction::change, 1, 1));
  for (const auto name : envs::kEnvPresets)
    EXPECT_NE(load_model_policy(path("actor.safetensors"), envs::EnvConfig::preset(name)), nullptr) << name;
}

// A target speed is the policy's command: recorded in the model file, applied by every policy
// made from it, and a world never refuses it.
TEST_F(ModelFileTest, TheSpeedActionTravelsWithTheModel) {
  const envs::EnvConfig world = envs::EnvConfig::preset("ENV-I");
  save_model(path("target.safetensors"), actor_, model_info_for(world, "sddpg", SpeedAction::target, 1, 1));
  save_model(path("change.safetensors"), actor_, model_info_for(world, "sddpg", SpeedAction::change, 1, 1));
  const LoadedModel target = load_model(path("target.safetensors"));
  EXPECT_EQ(target.info.speed_action, SpeedAction::target);
  EXPECT_EQ(target.mapping.speed(), SpeedAction::target);
  EXPECT_EQ(load_model(path("change.safetensors")).info.speed_action, SpeedAction::change);

  // The same actor, one observation: the change model flies the actor's output, the target
  // model the change toward the speed it names.
  envs::Observation obs{};
  obs[envs::kSpeed] = 0.5f;  // 25 m/step
  envs::Action raw;
  act_rows(load_model(path("change.safetensors")), obs.data(), 1, raw.data());
  const envs::Action flown = load_model_policy(path("target.safetensors"), world)->act(obs);
  EXPECT_EQ(flown, ActionMapping(SpeedAction::target, world).to_world(obs, raw));
  EXPECT_EQ(flown[envs::kHeadingChange], raw[envs::kHeadingChange]);
}

TEST_F(ModelFileTest, AFileOfAnOlderBuildWithAWorldSideTargetSpeedReadsAsATargetSpeedModel) {
  ModelInfo info = model_info_for(envs::EnvConfig{}, "sddpg", SpeedAction::change, 1, 1);
  info.env["speed_action"] = "target";  // before the speed action was the policy's
  core::TensorFile file = model_to_tensor_file(actor_, info);
  drop_entry(file, "speed_action");
  EXPECT_EQ(model_from_tensor_file(file).info.speed_action, SpeedAction::target);
  info.env["speed_action"] = "change";
  file = model_to_tensor_file(actor_, info);
  drop_entry(file, "speed_action");
  EXPECT_EQ(model_from_tensor_file(file).info.speed_action, SpeedAction::change);
  file.metadata["speed_action"] = "fast";
  EXPECT_THAT([&] { model_from_tensor_file(file); },
              ThrowsMessage<core::FormatError>(HasSubstr("'speed_action' must be change, target or stoppable_target, got 'fast'")));
}

// A goal distance limit is the policy's view of the world: recorded in the model file, applied by
// every policy made from it, absent (none) in files written before it was recorded.
TEST_F(ModelFileTest, TheGoalDistanceLimitTravelsWithTheModel) {
  const envs::EnvConfig world = envs::EnvConfig::preset("ENV-III");
  ModelInfo info = model_info_for(world, "td3", SpeedAction::change, 1, 1);
  info.goal_distance_limit = 1800;
  save_model(path("clipped.safetensors"), actor_, info);
  save_model(path("plain.safetensors"), actor_, model_info_for(world, "td3", SpeedAction::change, 1, 1));
  const LoadedModel clipped = load_model(path("clipped.safetensors"));
  EXPECT_EQ(clipped.info.goal_distance_limit, 1800);
  EXPECT_EQ(clipped.inputs.goal_distance_limit(), 1800);
  EXPECT_EQ(load_model(path("plain.safetensors")).info.goal_distance_limit, 0);

  // A goal 5 km away flies as one at the limit: the same actions as the plain model's at 1800 m.
  envs::Observation far{}, at_limit{};
  far[envs::kGoalDistance] = static_cast<float>(5000 / world.target_distance_scale);
  at_limit[envs::kGoalDistance] = static_cast<float>(1800 / world.target_distance_scale);
  far[envs::kGoalBearing] = at_limit[envs::kGoalBearing] = 0.25f;
  const auto plain = load_model_policy(path("plain.safetensors"), world);
  EXPECT_EQ(load_model_policy(path("clipped.safetensors"), world)->act(far), plain->act(at_limit));
  EXPECT_NE(plain->act(far), plain->act(at_limit));  // the plain model sees the difference

  core::TensorFile file = model_to_tensor_file(actor_, info);
  drop_entry(file, "goal_distance_limit");  // as a file of a build before the entry
  EXPECT_EQ(model_from_tensor_file(file).info.goal_distance_limit, 0);
  for (const char* bad : {"-5", "\"far\"", "1e999"}) {
    file.metadata["goal_distance_limit"] = bad;
    EXPECT_THAT([&] { model_from_tensor_file(file); },
                ThrowsMessage<core::FormatError>(HasSubstr("metadata malformed: 'goal_distance_limit'"))) << bad;
  }
}

// The network description is covered by a checksum of its own: an edit that every rule accepts
// (the obstacle branch reading columns [5, 17) instead of the range finders' [4, 16)) is refused.
TEST_F(ModelFileRules, AnEditedNetworkThatPassesEveryRuleIsRefusedByTheMetadataChecksum) {
  nlohmann::json spec = actor_.spec().to_json();
  ASSERT_EQ(spec["blocks"][0]["inputs"][0]["begin"], 4);
  spec["blocks"][0]["inputs"][0]["begin"] = 5;
  spec["blocks"][0]["inputs"][0]["end"] = 17;
  file_.metadata["network"] = spec.dump();
  expect_rejected("metadata checksum mismatch: metadata_checksum says 'fnv1a64:");
  // Nor does the edit pass with the key deleted: an sdnav model without it is refused, naming it.
  file_.metadata.erase(std::string(kMetadataChecksumKey));
  expect_rejected("missing metadata key 'metadata_checksum': every sdnav-model file carries it");
}

TEST_F(ModelFileRules, EveryOtherEntryIsCoveredToo) {
  const core::TensorFile saved = file_;
  for (const char* key : {"env", "action_scale", "algorithm", "seed", "source_revision", "speed_action", "actor_memory"}) {
    file_ = saved;
    file_.metadata[key] = key == std::string("seed")           ? "8"
                          : key == std::string("speed_action") ? "target"
                          : key == std::string("actor_memory") ? "previous_action"
                          : key == std::string("env") || key == std::string("action_scale") ? "{}"
                                                                                            : "edited";
    if (key == std::string("actor_memory")) file_.metadata["actor_memory_width"] = "3";  // a consistent edit
    expect_rejected("metadata checksum mismatch");
  }
  file_ = saved;
  file_.metadata["added_by_a_tool"] = "x";
  expect_rejected("metadata checksum mismatch");
  file_ = saved;
  EXPECT_NO_THROW(model_from_tensor_file(file_));
}

// A width or column written past int's range, as a fraction or as text is refused by name, never
// wrapped (2^32 + 8 once read as 8) or truncated (12.5 once read as 12).
TEST_F(ModelFileRules, NetworkNumbersAreReadStrictly) {
  const nlohmann::json good = actor_.spec().to_json();
  auto rejected_with = [&](auto edit, const std::string& message) {
    nlohmann::json spec = good;
    edit(spec);
    file_.metadata["network"] = spec.dump();
    expect_rejected("metadata malformed: 'network': network spec: " + message);
  };
  rejected_with([](nlohmann::json& j) { j["blocks"][0]["inputs"][0]["begin"] = (1ull << 32) + 4; },
                "config key network.blocks[0].inputs[0].begin must be a whole number in [-2147483648, 2147483647], "
                "got 4294967300");
  rejected_with([](nlohmann::json& j) { j["blocks"][0]["sizes"][1] = 12.5; },
                "config key network.blocks[0].sizes must be a list of whole numbers, got [12,12.5,16,3]");
  rejected_with([](nlohmann::json& j) { j["inputs"][0][1] = "20"; },
                "config key network.inputs[0].width must be a whole number, got \"20\"");
  rejected_with([](nlohmann::json& j) { j["blocks"][1]["inputs"][0]["end"] = -1; },
                "network.blocks[1].inputs[0].end must be >= 0, got -1");
  rejected_with([](nlohmann::json& j) { j["blocks"][2]["dropout"] = 0.5; }, "unknown config key network.blocks[2].dropout");
  rejected_with([](nlohmann::json& j) { j["kind"] = "transformer"; },
                "config key network.kind must be \"sddpg_actor\", \"mlp_actor\" or \"critic\", got \"transformer\"");
  rejected_with([](nlohmann::json& j) { j["inputs"][0][1] = 1 << 20; }, "input \"obs\" has width 1048576");
}

// The model files under data/<folder> (and its folders), in name order.
std::vector<std::string> shipped_models(const std::string& folder) {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(SDNAV_SOURCE_DIR) + "/data/" + folder))
    if (entry.path().extension() == ".safetensors") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

// data/models/ ships trained actors: every one carries both checksums, valid, and loads (the
// loader requires metadata_checksum; checked here by name too, so that the test says why).
TEST(ShippedModels, EveryFileCarriesValidChecksumsAndLoads) {
  const std::vector<std::string> paths = shipped_models("models");
  for (const std::string& path : paths) {
    const core::TensorFile file = core::read_safetensors(path);  // verifies data_checksum
    ASSERT_TRUE(file.metadata.count(std::string(core::kChecksumKey))) << path;
    ASSERT_TRUE(file.metadata.count(std::string(kMetadataChecksumKey))) << path;
    EXPECT_EQ(file.meta(std::string(kMetadataChecksumKey)), metadata_checksum(file.metadata)) << path;
    EXPECT_NO_THROW(load_model(path)) << path;
  }
  EXPECT_GE(paths.size(), 3u);
}

// The seed-0 actors of every algorithm: their metadata says what they are (layout, format, the
// recipe's policy settings: the stoppable target speed and goal-distance limit of sdnav-4 on).
TEST(ShippedModels, LoadWithTheirMetadata) {
  for (const std::string& algo : algorithm_words()) {
    const std::string path = std::string(SDNAV_SOURCE_DIR) + "/data/models/" + algo + "-ENV-I-seed0.safetensors";
    const LoadedModel model = load_model(path);
    EXPECT_EQ(model.info.algorithm, algo);
    EXPECT_EQ(model.info.episodes, 2000);
    const bool decomposed = algo == "sddpg" || algo == "sddpg-twin";
    EXPECT_EQ(model.network->spec().kind, decomposed ? NetworkKind::sddpg_actor : NetworkKind::mlp_actor);
    EXPECT_EQ(model.info.actor_memory, "none") << path;
    EXPECT_EQ(model.info.speed_action, SpeedAction::stoppable_target) << path;
    EXPECT_EQ(model.info.goal_distance_limit, 1800.0) << path;
    EXPECT_EQ(observation_scale_mismatch(model.info, envs::EnvConfig::preset("ENV-I")), "") << path;
  }
}

// data/models/walls/ ships SDDPG-NAV actors trained in WALLS-SPARSE with a local map: each says so,
// and fits every walls world's scales (reproduce --walls-models flies them in all three).
TEST(ShippedModels, WallsModelsRememberALocalMapAndFitEveryWallsWorld) {
  const std::vector<std::string> paths = shipped_models("models/walls");
  for (const std::string& path : paths) {
    EXPECT_TRUE(std::filesystem::path(path).filename().string().starts_with("sddpg-WALLS-SPARSE-seed")) << path;
    const LoadedModel model = load_model(path);
    EXPECT_EQ(model.info.algorithm, "sddpg") << path;
    EXPECT_EQ(model.info.actor_memory, "local_map") << path;
    EXPECT_EQ(model.network->spec().kind, NetworkKind::sddpg_actor) << path;
    for (const std::string_view world : envs::kWallEnvPresets)
      EXPECT_EQ(observation_scale_mismatch(model.info, envs::EnvConfig::preset(world)), "") << path << " in " << world;
  }
  EXPECT_GE(paths.size(), 5u);
}

}  // namespace
}  // namespace sdnav::nets
