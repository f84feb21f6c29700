#include "nets/policies/model_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/base/files.h"
#include "core/base/json_file.h"
#include "core/base/settings_reader.h"
#include "core/isa.h"
#include "core/state_dict.h"
#include "envs/observation.h"

#ifndef SDNAV_GIT_REVISION
#define SDNAV_GIT_REVISION "unknown"
#endif

namespace sdnav::nets {
namespace {

using core::FormatError;
using nlohmann::json;

[[noreturn]] void fail(const std::string& message) { throw FormatError(message); }

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string out = "[";
  for (size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
  return out + "]";
}

json json_entry(const core::TensorFile& file, const std::string& key) {
  const std::string& text = file.meta(key);
  try {
    return base::parse_json_strict(text);
  } catch (const base::JsonError& e) {
    fail("metadata malformed: '" + key + "' is not JSON (" + e.what() + "): " + text.substr(0, 80));
  }
}

json json_object_entry(const core::TensorFile& file, const std::string& key) {
  json j = json_entry(file, key);
  if (!j.is_object()) fail("metadata malformed: '" + key + "' must be a JSON object, got " + j.type_name());
  return j;
}

template <class Int>
Int integer_entry(const core::TensorFile& file, const std::string& key) {
  const std::string& text = file.meta(key);
  Int value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty() || value < 0) {
    fail("metadata malformed: '" + key + "' must be a non-negative integer, got '" + text.substr(0, 40) + "'");
  }
  return value;
}

// Last of the model rules, so that a file breaking a named rule gets that rule's message.
void verify_metadata_checksum(const core::TensorFile& file) {
  const auto it = file.metadata.find(std::string(kMetadataChecksumKey));
  if (it == file.metadata.end())
    fail("missing metadata key '" + std::string(kMetadataChecksumKey) + "': every " + kModelFormat +
         " file carries it, so this one was edited or written before it was required "
         "(tools/add_metadata_checksum.py adds it to such a file, docs/model-format.md)");
  const std::string actual = metadata_checksum(file.metadata);
  if (it->second != actual)
    fail("metadata checksum mismatch: " + std::string(kMetadataChecksumKey) + " says '" + it->second.substr(0, 40) +
         "', the metadata hashes to " + actual + " (an entry was edited)");
}

void check_format(const core::TensorFile& file) {
  if (file.meta("format") != kModelFormat) {
    fail("metadata 'format' is '" + file.meta("format").substr(0, 40) + "', expected '" + kModelFormat + "'");
  }
  if (file.meta("format_version") != std::to_string(kModelFormatVersion)) {
    fail("unsupported format_version '" + file.meta("format_version").substr(0, 40) + "' (this build reads " +
         std::to_string(kModelFormatVersion) + ")");
  }
}

NetworkSpec network_entry(const core::TensorFile& file) {
  const json j = json_entry(file, "network");
  try {
    return NetworkSpec::from_json(j);  // validated as it is read
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    fail(std::string("metadata malformed: 'network': ") + e.what());
  }
}

// A network on the observation must have been laid out on the same blocks as this build's env,
// or its column slices would feed it the wrong features without any error.
void check_observation_layout(const NetworkSpec& spec, const json& layout, const std::string& memory) {
  const int width = actor_input_width(memory) + spec.state_width();
  const bool reads_observation =
      std::any_of(spec.inputs.begin(), spec.inputs.end(), [width](const auto& in) { return in.second == width; });
  if (reads_observation && layout != observation_layout_json()) {
    fail("observation_layout " + layout.dump() + " differs from this build's " + observation_layout_json().dump());
  }
}

// The parameters the spec implies, layer by layer (nets/agent/network.h, block_layers: a Linear's
// <block>.<i>.weight [out, in] and .bias [out], a LayerNorm's .weight and .bias [width]). Checked
// against the file BEFORE the network is built: a few bytes of hostile metadata may claim layers
// of 65536 x 65536, and only a file that really holds that much data may make the loader allocate it.
std::vector<std::pair<std::string, std::vector<int64_t>>> expected_parameters(const NetworkSpec& spec) {
  std::vector<std::pair<std::string, std::vector<int64_t>>> out;
  for (const BlockSpec& block : spec.blocks) {
    for (const LayerSpec& layer : block_layers(block)) {
      const std::string prefix = block.name + "." + std::to_string(layer.index);
      if (layer.kind == LayerSpec::Kind::linear) {
        out.push_back({prefix + ".weight", {layer.width, layer.in_width}});
        out.push_back({prefix + ".bias", {layer.width}});
      } else if (layer.kind == LayerSpec::Kind::layer_norm) {
        out.push_back({prefix + ".weight", {layer.width}});
        out.push_back({prefix + ".bias", {layer.width}});
      } else if (layer.kind == LayerSpec::Kind::gru) {  // torch.nn.GRUCell's names, under the block
        out.push_back({block.name + ".weight_ih", {3 * layer.width, layer.in_width}});
        out.push_back({block.name + ".weight_hh", {3 * layer.width, layer.width}});
        out.push_back({block.name + ".bias_ih", {3 * layer.width}});
        out.push_back({block.name + ".bias_hh", {3 * layer.width}});
      }
    }
  }
  return out;
}

void check_tensors_match(const core::TensorFile& file, const NetworkSpec& spec) {
  std::set<std::string> expected;
  for (const auto& [name, shape] : expected_parameters(spec)) {
    expected.insert(name);
    const core::TensorRecord* record = file.find(name);
    if (record == nullptr) fail("missing tensor '" + name + "' required by the network");
    if (record->shape != shape) {
      fail("tensor '" + name + "' has shape " + shape_text(record->shape) + ", the network needs " + shape_text(shape));
    }
  }
  for (const core::TensorRecord& t : file.tensors) {
    if (!expected.count(t.name)) fail("unexpected tensor '" + t.name + "' is not a parameter of the network");
  }
}

SpeedAction speed_action_entry(const core::TensorFile& file, const json& env) {
  if (!file.metadata.count("speed_action")) {
    // Before it was the policy's, a target speed was a world setting, env.speed_action.
    const auto old = env.find("speed_action");
    return old != env.end() && *old == "target" ? SpeedAction::target : SpeedAction::change;
  }
  const std::string& word = file.meta("speed_action");
  if (const auto speed = base::mode_named(kSpeedActionNames, word)) return *speed;
  fail("metadata malformed: 'speed_action' must be " + base::joined_names(kSpeedActionNames, ", ", " or ") + ", got '" +
       word.substr(0, 40) + "'");
}

// The memory kind, known to this build, and as wide as the file says (a file written before the
// width was recorded says nothing; one before the kind was, none).
std::string actor_memory_entry(const core::TensorFile& file) {
  if (!file.metadata.count("actor_memory")) return "none";
  const std::string& word = file.meta("actor_memory");
  const MemoryKind* kind = find_memory_kind(word);
  if (!kind)
    fail("metadata 'actor_memory' is '" + word.substr(0, 40) + "', a memory kind this build does not know (it knows " +
         memory_kind_choices() + ")");
  if (file.metadata.count("actor_memory_width") && integer_entry<int64_t>(file, "actor_memory_width") != kind->width)
    fail("metadata 'actor_memory_width' is " + file.meta("actor_memory_width").substr(0, 20) + ", but this build's '" +
         word + "' memory is " + std::to_string(kind->width) + " columns wide");
  return word;
}

double goal_distance_limit_entry(const core::TensorFile& file) {
  if (!file.metadata.count("goal_distance_limit")) return 0;  // written before it was recorded: none
  const json limit = json_entry(file, "goal_distance_limit");
  if (!limit.is_number() || !std::isfinite(limit.get<double>()) || limit.get<double>() < 0)
    fail("metadata malformed: 'goal_distance_limit' must be a number >= 0, got " + limit.dump().substr(0, 40));
  return limit.get<double>();
}

// The world's scales the model was trained with (the paper's where the file has none), read one
// key at a time: a file's env may hold keys of another build. The action mapping reads the
// speeds, the observation mapping the goal distance's scale, a memory (nets/memory/actor_memory.h) the
// rest that decodes an observation.
envs::EnvConfig trained_scales(const json& env) {
  envs::EnvConfig c;
  for (auto [key, field] : {std::pair{"max_speed", &c.max_speed}, {"min_speed", &c.min_speed},
                            {"max_speed_change", &c.max_speed_change},
                            {"range_finder_max_range", &c.range_finder_max_range},
                            {"target_distance_scale", &c.target_distance_scale}, {"ceiling", &c.ceiling},
                            {"max_climb_rate", &c.max_climb_rate}}) {
    const auto it = env.find(key);
    if (it == env.end()) continue;
    if (!it->is_number() || !std::isfinite(it->get<double>()))
      fail(std::string("metadata malformed: env.") + key + " must be a number, got " + it->dump());
    *field = it->get<double>();
  }
  if (const auto angles = env.find("range_finder_angles"); angles != env.end()) {
    if (!angles->is_array() || angles->size() != c.range_finder_angles.size())
      fail("metadata malformed: env.range_finder_angles must be " + std::to_string(c.range_finder_angles.size()) +
           " numbers");
    for (size_t i = 0; i < c.range_finder_angles.size(); ++i) {
      if (!(*angles)[i].is_number()) fail("metadata malformed: env.range_finder_angles must be numbers");
      c.range_finder_angles[i] = (*angles)[i].get<double>();
    }
  }
  return c;
}

}  // namespace

const std::vector<ModelInfoKey>& model_info_keys() {
  using I = ModelInfo;
  using F = core::TensorFile;
  static const std::vector<ModelInfoKey> keys = {
      {"action_scale", [](const I& i) { return i.action_scale.dump(); },
       [](const F& f, I& i) { i.action_scale = json_object_entry(f, "action_scale"); }, {}},
      {"env", [](const I& i) { return i.env.dump(); }, [](const F& f, I& i) { i.env = json_object_entry(f, "env"); }, {}},
      {"algorithm", [](const I& i) { return i.algorithm; }, [](const F& f, I& i) { i.algorithm = f.meta("algorithm"); },
       [](const I& i) { return json(i.algorithm); }},
      {"speed_action", [](const I& i) { return std::string(base::name_of(kSpeedActionNames, i.speed_action)); },
       [](const F& f, I& i) { i.speed_action = speed_action_entry(f, i.env); },
       [](const I& i) { return json(base::name_of(kSpeedActionNames, i.speed_action)); }},
      {"goal_distance_limit", [](const I& i) { return base::json_text(i.goal_distance_limit); },
       [](const F& f, I& i) { i.goal_distance_limit = goal_distance_limit_entry(f); },
       [](const I& i) { return json(i.goal_distance_limit); }},
      {"actor_memory", [](const I& i) { return i.actor_memory; },
       [](const F& f, I& i) { i.actor_memory = actor_memory_entry(f); }, [](const I& i) { return json(i.actor_memory); }},
      {"actor_memory_width",  // read with actor_memory, which it must fit
       [](const I& i) { return std::to_string(memory_width(i.actor_memory)); }, [](const F&, I&) {},
       [](const I& i) { return json(memory_width(i.actor_memory)); }},
      {"seed", [](const I& i) { return std::to_string(i.seed); },
       [](const F& f, I& i) { i.seed = integer_entry<uint64_t>(f, "seed"); }, [](const I& i) { return json(i.seed); }},
      {"episodes", [](const I& i) { return std::to_string(i.episodes); },
       [](const F& f, I& i) { i.episodes = integer_entry<int64_t>(f, "episodes"); },
       [](const I& i) { return json(i.episodes); }},
      {"source_revision", [](const I& i) { return i.source_revision.empty() ? source_revision() : i.source_revision; },
       [](const F& f, I& i) { i.source_revision = f.meta("source_revision"); },
       [](const I& i) { return json(i.source_revision); }},
      {"isa_level", [](const I& i) { return i.isa_level.empty() ? core::isa_level() : i.isa_level; },
       [](const F& f, I& i) {
         if (f.metadata.count("isa_level")) i.isa_level = f.meta("isa_level");  // written before levels were recorded: ""
       },
       [](const I& i) { return json(i.isa_level.empty() ? "unknown" : i.isa_level); }},
  };
  return keys;
}

nlohmann::json describe_model_info(const ModelInfo& info) {
  json j = json::object();
  for (const ModelInfoKey& k : model_info_keys())
    if (k.describe) j[k.key] = k.describe(info);
  return j;
}

std::string metadata_checksum(const std::map<std::string, std::string>& metadata) {
  std::string covered;
  for (const auto& [key, value] : metadata) {  // a std::map: in byte order of the keys
    if (key == kMetadataChecksumKey || key == core::kChecksumKey) continue;
    covered.append(key).push_back('\0');
    covered.append(value).push_back('\0');
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(core::fnv1a64(covered)));
  return std::string(core::kChecksumPrefix) + hex;
}

nlohmann::json action_scale_json(const envs::EnvConfig& env) {
  return {{"speed_change", env.max_speed_change},
          {"heading_change", env.max_heading_change},
          {"climb_rate_change", env.max_climb_rate_change}};
}

nlohmann::json observation_layout_json() {
  const auto range = [](const envs::Block& b) { return json::array({b.begin, b.end}); };
  return {{"internal", range(envs::kInternal)}, {"ranges", range(envs::kRanges)}, {"target", range(envs::kTarget)}};
}

std::string source_revision() { return SDNAV_GIT_REVISION; }

std::string observation_scale_mismatch(const ModelInfo& info, const envs::EnvConfig& world) {
  // The settings that give an observation or an action its meaning in metres and radians.
  static const char* const kScaleKeys[] = {"max_speed",         "max_climb_rate",        "ceiling",
                                           "range_finder_max_range", "range_finder_angles", "target_distance_scale",
                                           "max_speed_change",  "max_heading_change",    "max_climb_rate_change",
                                           // what the rays and a target speed mean
                                           "range_finder_beam_depth", "min_speed"};
  if (!info.env.is_object() || info.env.empty()) return "";  // a model without env metadata
  const nlohmann::json here = world.to_json();
  // A key the model's metadata lacks was added after it was trained, with the paper's value.
  static const nlohmann::json paper = envs::EnvConfig{}.to_json();
  for (const char* key : kScaleKeys) {
    const nlohmann::json& trained = info.env.contains(key) ? info.env.at(key) : paper.at(key);
    if (trained == here.at(key)) continue;
    return std::string(key) + " was " + trained.dump() + " in training but is " + here.at(key).dump() +
           " in this world";
  }
  return "";
}

ModelInfo model_info_for(const envs::EnvConfig& env, std::string algorithm, SpeedAction speed_action, uint64_t seed,
                         int64_t episodes) {
  ModelInfo info;
  info.action_scale = action_scale_json(env);
  info.env = env.to_json();
  info.algorithm = std::move(algorithm);
  info.speed_action = speed_action;
  info.seed = seed;
  info.episodes = episodes;
  return info;
}

core::TensorFile model_to_tensor_file(const Network& network, const ModelInfo& info) {
  core::TensorFile file;
  file.metadata = {
      {"format", kModelFormat},
      {"format_version", std::to_string(kModelFormatVersion)},
      {"network", network.spec().to_json().dump()},
      {"observation_layout", observation_layout_json().dump()},
  };
  for (const ModelInfoKey& k : model_info_keys()) file.metadata[k.key] = k.write(info);
  file.metadata[std::string(kMetadataChecksumKey)] = metadata_checksum(file.metadata);
  core::save_state_dict(network, file, "");
  return file;
}

LoadedModel model_from_tensor_file(const core::TensorFile& file) {
  check_format(file);
  LoadedModel model;
  NetworkSpec spec = network_entry(file);
  model.info.actor_memory = actor_memory_entry(file);  // read first: the layout check needs it
  model.observation_layout = json_object_entry(file, "observation_layout");
  check_observation_layout(spec, model.observation_layout, model.info.actor_memory);
  for (const ModelInfoKey& k : model_info_keys()) k.read(file, model.info);
  check_tensors_match(file, spec);
  try {
    model.network = Network::zeros(std::move(spec));  // filled by load_parameters below
  } catch (const std::invalid_argument& e) {  // e.g. a block name the module tree cannot hold
    fail(std::string("metadata malformed: 'network': ") + e.what());
  }
  core::load_state_dict(*model.network, file, "");  // the tensors are exactly its parameters (checked above)
  model.scales = trained_scales(model.info.env);
  model.mapping = ActionMapping(model.info.speed_action, model.scales);
  model.inputs = ObservationMapping(model.info.goal_distance_limit, model.scales);
  verify_metadata_checksum(file);
  return model;
}

void save_model(const std::string& path, const Network& network, const ModelInfo& info) {
  core::write_safetensors_atomic(path, model_to_tensor_file(network, info));
}

LoadedModel load_model(const std::string& path) { return load_model_bytes(base::read_file_bytes(path), path); }

LoadedModel load_model_bytes(std::string_view bytes, const std::string& path) {
  try {
    return model_from_tensor_file(core::parse_safetensors(bytes));
  } catch (const FormatError& e) {
    throw FormatError(path + ": " + e.what());
  }
}

}  // namespace sdnav::nets
