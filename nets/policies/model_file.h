// Model files: one network's parameters plus everything needed to rebuild and use it, in one
// safetensors file (docs/model-format.md). `sdnav act` / `sdnav eval` need nothing else, and
// tools/read_model.py reads the same file with numpy alone.
//
// Tensor names are Network::named_parameters() ("sub_obstacle.0.weight"), stored as checkpoints
// store them (core/state_dict.h): weights [out, in], biases [out], PyTorch's shapes.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/safetensors.h"
#include "envs/env_config.h"
#include "nets/agent/action_mapping.h"
#include "nets/memory/actor_memory.h"
#include "nets/agent/observation_mapping.h"
#include "nets/agent/network.h"

namespace sdnav::nets {

inline constexpr const char* kModelFormat = "sdnav-model";
inline constexpr int kModelFormatVersion = 1;
// The metadata key of the checksum over the other metadata entries (the container's data_checksum
// covers only the tensors): "fnv1a64:<16 hex digits>" of every entry but the two checksums, in key
// order, each as key, NUL, value, NUL. Written by every save and required by every load: an edit
// that every other rule accepts (a network reading other observation columns, say) is refused,
// and so is a file that says it is an sdnav model but lost the key.
inline constexpr std::string_view kMetadataChecksumKey = "metadata_checksum";
// The value of that key for `metadata` (its own entry and data_checksum are not covered).
std::string metadata_checksum(const std::map<std::string, std::string>& metadata);

// How the network was made: the metadata besides the network and the observation layout.
struct ModelInfo {
  nlohmann::json action_scale = nlohmann::json::object();  // per-step maxima of the env's actions
  nlohmann::json env = nlohmann::json::object();           // the EnvConfig trained on
  std::string algorithm;                                   // agent.algorithm: "sddpg", "ddpg", "td3"
  // What the actor's speed output commands (agent.speed_action). Files written before it was
  // recorded carry none: "change", or "target" when their env says the world took target speeds.
  SpeedAction speed_action = SpeedAction::change;
  // m, the goal distance the actor saw clipped at (agent.goal_distance_limit); 0 = none, also in
  // files written before it was recorded.
  double goal_distance_limit = 0;
  // What the actor reads besides the observation (agent.actor_memory, a kind of
  // nets/memory/actor_memory.h); "none" also in files written before it was recorded.
  std::string actor_memory = "none";
  uint64_t seed = 0;
  int64_t episodes = 0;                                    // episodes trained
  std::string source_revision;  // empty: save_model writes this build's git revision
  // The instruction-set level of the build that trained it (core::isa_level()). Empty: save_model
  // writes this build's; read as empty from files written before levels were recorded. A model
  // loads and flies on any level; only bit-identical replays need the same one.
  std::string isa_level;
};

// One metadata key of a model file that ModelInfo holds, named once: model_to_tensor_file writes
// it, model_from_tensor_file reads it (with the value a file written before the key was recorded
// means) and, when `describe` is set, a model policy's describe() shows it (sdnav eval's "policy").
// A test checks that every key is written, read back and either described or named as too large to be.
struct ModelInfoKey {
  std::string key;
  std::function<std::string(const ModelInfo&)> write;
  std::function<void(const core::TensorFile&, ModelInfo&)> read;  // throws core::FormatError naming the key
  std::function<nlohmann::json(const ModelInfo&)> describe;       // empty: not described (env, action_scale)
};
// In the order they are read (env before speed_action, whose old files' value the env gives).
const std::vector<ModelInfoKey>& model_info_keys();
// Every described key of `info`, as a policy's describe() shows it.
nlohmann::json describe_model_info(const ModelInfo& info);

// action_scale and env filled from the env config trained on.
ModelInfo model_info_for(const envs::EnvConfig& env, std::string algorithm, SpeedAction speed_action, uint64_t seed,
                         int64_t episodes);
// Empty when `world` gives observations and actions the meaning they had in training; else names
// the first differing scale (a model trained with another target_distance_scale, say, would be fed
// numbers that mean something else). Models without env metadata are not checked.
std::string observation_scale_mismatch(const ModelInfo& info, const envs::EnvConfig& world);
// {"speed_change": .., "heading_change": .., "climb_rate_change": ..}: what an action of 1 means.
nlohmann::json action_scale_json(const envs::EnvConfig& env);
// {"internal":[0,4],"ranges":[4,16],"target":[16,20]}, from envs/observation.h.
nlohmann::json observation_layout_json();
// The git revision this binary was built from (SDNAV_GIT_REVISION), "unknown" outside git.
std::string source_revision();

struct LoadedModel {
  std::shared_ptr<Network> network;
  ModelInfo info;
  nlohmann::json observation_layout;
  // The actor's outputs -> the world's action, with the speed scales it was trained with (a world
  // it flies in has the same ones: observation_scale_mismatch).
  ActionMapping mapping;
  // The world's observation -> what the actor sees (its recorded goal_distance_limit).
  ObservationMapping inputs;
  // The scales of the world it was trained in (the paper's where the file has none), with which
  // its memory decodes an observation (nets/memory/actor_memory.h).
  envs::EnvConfig scales;

  // The columns of the rows its network reads: the observation, its memory's, a recurrent actor's state.
  int input_width() const { return actor_input_width(info.actor_memory) + network->spec().state_width(); }
  // What one flight of it keeps between steps (its memory and state), fresh.
  FlightMemory flight_memory() const { return FlightMemory(info.actor_memory, scales, network->spec().state_width()); }
};

// The container image of a model, and back. from_tensor_file checks every metadata key and that
// the tensors are exactly the parameters the described network has (a missing, extra or
// mis-shaped tensor is named); it throws core::FormatError.
core::TensorFile model_to_tensor_file(const Network& network, const ModelInfo& info);
LoadedModel model_from_tensor_file(const core::TensorFile& file);

// Atomic write (temporary file, fsync, rename). Errors name the path.
void save_model(const std::string& path, const Network& network, const ModelInfo& info);
LoadedModel load_model(const std::string& path);
// The model of a file's bytes (read earlier, or kept in memory); errors name `path`.
LoadedModel load_model_bytes(std::string_view bytes, const std::string& path);

}  // namespace sdnav::nets
