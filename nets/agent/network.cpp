#include "nets/agent/network.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/activation.h"
#include "core/base/settings_reader.h"
#include "core/layer_norm.h"
#include "core/linear.h"
#include "core/ops.h"
#include "envs/observation.h"

namespace sdnav::nets {
namespace {

// The widest layer or input a spec may describe (a model file's tensors are checked against the
// spec before anything of this size is allocated: nets/policies/model_file.cpp).
constexpr int kMaxWidth = 1 << 16;

// block_layers() made into modules, so parameter indices match nn.Sequential's. Each Linear is
// drawn from `rng`, or all zero without one; a Linear directly followed by its activation is one
// fused step of the chain.
std::shared_ptr<core::Sequential> make_mlp(const BlockSpec& block, base::Rng* rng) {
  auto seq = std::make_shared<core::Sequential>();
  const std::vector<LayerSpec> layers = block_layers(block);
  for (size_t i = 0; i < layers.size(); ++i) {
    const LayerSpec& layer = layers[i];
    switch (layer.kind) {
      case LayerSpec::Kind::linear: {
        auto linear = rng ? std::make_shared<core::Linear>(layer.in_width, layer.width, *rng)
                          : core::Linear::zeros(layer.in_width, layer.width);
        const bool fuse = i + 1 < layers.size() && layers[i + 1].kind == LayerSpec::Kind::activation;
        if (!fuse) {
          seq->push_back(linear);
          break;
        }
        seq->push_back(linear, core::activation_named(layers[++i].activation));
        break;
      }
      case LayerSpec::Kind::layer_norm:
        seq->push_back(rng ? std::make_shared<core::LayerNorm>(layer.width) : core::LayerNorm::zeros(layer.width));
        break;
      case LayerSpec::Kind::activation:
        seq->push_back(std::make_shared<core::ActivationModule>(core::activation_named(layer.activation)));
        break;
      case LayerSpec::Kind::gru:  // a GRU block is its cell, never an MLP (Network::add_block)
        throw std::logic_error("make_mlp: block \"" + block.name + "\" is a GRU cell");
    }
  }
  return seq;
}

void fail(const std::string& what) { throw std::runtime_error("network spec: " + what); }

// The spec is read with the strict settings reader (core/base/settings_reader.h): a width or a
// column written 2^32 + 8, 12.5 or "8" is refused, never wrapped, truncated or converted, and a key
// that nothing reads is an error. Its messages name the entry: network.blocks[0].inputs[1].end.
template <class T>
T required(base::SettingsReader& r, const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) fail(where + " has no \"" + key + "\"");
  T value{};
  r.read(key, value);
  return value;
}

// A column of an input slice: absent (-1, all columns) or a whole number >= 0.
int column(base::SettingsReader& r, const nlohmann::json& j, const char* key, const std::string& where) {
  int value = -1;
  if (!j.contains(key)) return value;
  r.read(key, value);
  if (value < 0) fail(where + "." + key + " must be >= 0, got " + std::to_string(value));
  return value;
}

InputRef input_from_json(const nlohmann::json& j, const std::string& where) {
  base::SettingsReader r(j, where);
  InputRef ref;
  ref.from = required<std::string>(r, j, "from", where);
  ref.begin = column(r, j, "begin", where);
  ref.end = column(r, j, "end", where);
  r.finish();
  return ref;
}

BlockSpec block_from_json(const nlohmann::json& j, const std::string& where) {
  base::SettingsReader r(j, where);
  BlockSpec block;
  block.name = required<std::string>(r, j, "name", where);
  if (j.contains("kind")) r.read_choice("kind", block.kind, kBlockKindNames);
  const nlohmann::json& inputs = r.child("inputs");
  if (!inputs.is_array()) fail(where + ".inputs must be a list, got " + inputs.dump());
  for (size_t i = 0; i < inputs.size(); ++i)
    block.inputs.push_back(input_from_json(inputs[i], where + ".inputs[" + std::to_string(i) + "]"));
  block.sizes = required<std::vector<int>>(r, j, "sizes", where);
  if (block.kind == BlockKind::mlp) {
    block.hidden_activation = required<std::string>(r, j, "hidden_activation", where);
    block.output_activation = required<std::string>(r, j, "output_activation", where);
    if (j.contains("hidden_norm")) r.read_choice("hidden_norm", block.hidden_norm, kHiddenNormNames);
  }
  r.finish();
  return block;
}

std::pair<int, int> columns(const envs::Block& b) { return {b.begin, b.end}; }

}  // namespace

std::string_view to_string(NetworkKind kind) { return base::name_of(kNetworkKindNames, kind); }

std::vector<LayerSpec> block_layers(const BlockSpec& block) {
  std::vector<LayerSpec> layers;
  if (block.kind == BlockKind::gru) return {{LayerSpec::Kind::gru, 0, block.sizes.front(), block.sizes.back(), {}}};
  auto add = [&layers](LayerSpec::Kind kind, int in, int width, std::string activation = {}) {
    layers.push_back({kind, static_cast<int>(layers.size()), in, width, std::move(activation)});
  };
  const size_t linears = block.sizes.size() - 1;
  for (size_t i = 0; i < linears; ++i) {
    const int in = block.sizes[i], out = block.sizes[i + 1];
    const bool last = i + 1 == linears;
    add(LayerSpec::Kind::linear, in, out);
    if (!last && block.hidden_norm == HiddenNorm::layer_norm) add(LayerSpec::Kind::layer_norm, out, out);
    add(LayerSpec::Kind::activation, out, out, last ? block.output_activation : block.hidden_activation);
  }
  return layers;
}

nlohmann::json NetworkSpec::to_json() const {
  nlohmann::json j;
  j["kind"] = to_string(kind);
  j["inputs"] = nlohmann::json::array();
  for (const auto& [name, width] : inputs) j["inputs"].push_back({name, width});
  j["output"] = output;
  if (!state.empty()) j["state"] = state;  // written only when there is one, as hidden_norm
  j["blocks"] = nlohmann::json::array();
  for (const BlockSpec& b : blocks) {
    nlohmann::json refs = nlohmann::json::array();
    for (const InputRef& r : b.inputs) {
      nlohmann::json ref = {{"from", r.from}};
      if (r.begin >= 0) ref["begin"] = r.begin;
      if (r.end >= 0) ref["end"] = r.end;
      refs.push_back(ref);
    }
    nlohmann::json block = {{"name", b.name}, {"inputs", refs}, {"sizes", b.sizes}};
    if (b.kind == BlockKind::gru) {
      block["kind"] = base::name_of(kBlockKindNames, b.kind);
      j["blocks"].push_back(block);
      continue;
    }
    block["hidden_activation"] = b.hidden_activation;
    block["output_activation"] = b.output_activation;
    // Written only when there is one, so the specs of networks without it stay as they were.
    if (b.hidden_norm != HiddenNorm::none) block["hidden_norm"] = base::name_of(kHiddenNormNames, b.hidden_norm);
    j["blocks"].push_back(block);
  }
  return j;
}

NetworkSpec NetworkSpec::from_json(const nlohmann::json& j) {
  NetworkSpec spec;
  try {
    base::SettingsReader r(j, "network");
    if (!j.contains("kind")) fail("network has no \"kind\"");
    r.read_choice("kind", spec.kind, kNetworkKindNames);
    spec.output = required<std::string>(r, j, "output", "network");
    if (j.contains("state")) r.read("state", spec.state);
    const nlohmann::json& inputs = r.child("inputs");
    if (!inputs.is_array()) fail("network.inputs must be a list of [name, width], got " + inputs.dump());
    for (size_t i = 0; i < inputs.size(); ++i) {
      const nlohmann::json& in = inputs[i];
      if (!in.is_array() || in.size() != 2) fail("network.inputs entries must be [name, width], got " + in.dump());
      // As an object, so that the width is read as strictly as every other number.
      const nlohmann::json named = {{"name", in[0]}, {"width", in[1]}};
      base::SettingsReader entry(named, "network.inputs[" + std::to_string(i) + "]");
      auto& [name, width] = spec.inputs.emplace_back();
      entry.read("name", name);
      entry.read("width", width);
    }
    const nlohmann::json& blocks = r.child("blocks");
    if (!blocks.is_array()) fail("network.blocks must be a list, got " + blocks.dump());
    for (size_t i = 0; i < blocks.size(); ++i)
      spec.blocks.push_back(block_from_json(blocks[i], "network.blocks[" + std::to_string(i) + "]"));
    r.finish();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("network spec: ", 0) == 0) throw;
    fail(what);  // the settings reader's message, as one of the spec's own
  }
  spec.validate();
  return spec;
}

void NetworkSpec::validate() const {
  std::map<std::string, int> widths;  // every name a block may read, with its width
  for (const auto& [name, width] : inputs) {
    if (width <= 0 || width > kMaxWidth) fail("input \"" + name + "\" has width " + std::to_string(width));
    if (!widths.emplace(name, width).second) fail("duplicate input name \"" + name + "\"");
  }
  if (blocks.empty()) fail("no blocks");
  for (const BlockSpec& b : blocks) {
    if (widths.count(b.name)) fail("duplicate name \"" + b.name + "\"");
    if (b.sizes.size() < 2) fail("block \"" + b.name + "\" needs at least an input and an output size");
    for (int s : b.sizes)
      if (s <= 0 || s > kMaxWidth) fail("block \"" + b.name + "\" has layer size " + std::to_string(s));
    const bool gru = b.kind == BlockKind::gru;
    if (gru && (b.sizes.size() != 2 || b.inputs.size() < 2))
      fail("GRU block \"" + b.name + "\" needs sizes {in, hidden} and inputs x..., state");
    if (!gru && !core::find_activation(b.hidden_activation)) fail("unknown activation \"" + b.hidden_activation + "\"");
    if (!gru && !core::find_activation(b.output_activation)) fail("unknown activation \"" + b.output_activation + "\"");
    int width = 0;
    for (const InputRef& r : b.inputs) {
      auto it = widths.find(r.from);
      if (it == widths.end()) fail("block \"" + b.name + "\" reads unknown \"" + r.from + "\"");
      const int begin = r.begin < 0 ? 0 : r.begin, end = r.end < 0 ? it->second : r.end;
      if (begin >= end || end > it->second)
        fail("block \"" + b.name + "\" slices [" + std::to_string(begin) + ", " + std::to_string(end) +
             ") of \"" + r.from + "\" of width " + std::to_string(it->second));
      const bool state_input = gru && &r == &b.inputs.back();  // not part of sizes[0]
      if (state_input && end - begin != b.sizes.back())
        fail("GRU block \"" + b.name + "\" reads a state of " + std::to_string(end - begin) +
             " columns but its hidden size is " + std::to_string(b.sizes.back()));
      if (!state_input) width += end - begin;
    }
    if (width != b.sizes.front())
      fail("block \"" + b.name + "\" receives " + std::to_string(width) + " columns but sizes[0] is " +
           std::to_string(b.sizes.front()));
    widths.emplace(b.name, b.sizes.back());
  }
  bool found = false;
  for (const BlockSpec& b : blocks) found = found || b.name == output;
  if (!found) fail("output \"" + output + "\" is not a block");
  if (state.empty()) return;
  // The state block feeds itself through the input row's last columns, where a flight puts it.
  const auto is_state = [this](const BlockSpec& b) { return b.name == state && b.kind == BlockKind::gru; };
  const auto block = std::find_if(blocks.begin(), blocks.end(), is_state);
  if (block == blocks.end()) fail("state \"" + state + "\" is not a GRU block");
  const InputRef& fed = block->inputs.back();
  const int row = inputs.front().second;
  if (fed.from != inputs.front().first || fed.end != row || fed.begin != row - block->sizes.back())
    fail("state block \"" + state + "\" must read its state from the last " + std::to_string(block->sizes.back()) +
         " columns of \"" + inputs.front().first + "\"");
}

int NetworkSpec::state_width() const {
  for (const BlockSpec& b : blocks)
    if (!state.empty() && b.name == state) return b.sizes.back();
  return 0;
}

int NetworkSpec::output_size() const {
  for (const BlockSpec& b : blocks)
    if (b.name == output) return b.sizes.back();
  fail("output \"" + output + "\" is not a block");
  return 0;
}

Network::Network(NetworkSpec spec, base::Rng& rng) : Network(std::move(spec), Uninitialised{}) {
  for (const BlockSpec& block : spec_.blocks) add_block(block, &rng);
}

std::shared_ptr<Network> Network::zeros(NetworkSpec spec) {
  auto network = std::shared_ptr<Network>(new Network(std::move(spec), Uninitialised{}));
  for (const BlockSpec& block : network->spec_.blocks) network->add_block(block, nullptr);
  return network;
}

void Network::add_block(const BlockSpec& block, base::Rng* rng) {
  if (block.kind == BlockKind::mlp) {
    blocks_.push_back({register_module(block.name, make_mlp(block, rng)), nullptr});
    return;
  }
  const int in = block.sizes.front(), hidden = block.sizes.back();
  blocks_.push_back({nullptr, register_module(block.name, rng ? std::make_shared<core::GruCell>(in, hidden, *rng)
                                                              : core::GruCell::zeros(in, hidden))});
}

Network::Network(NetworkSpec spec, Uninitialised) : spec_(std::move(spec)) { spec_.validate(); }


core::Tensor Network::gather(const std::vector<InputRef>& refs, const std::vector<core::Tensor>& inputs,
                             const std::vector<core::Tensor>& outputs) const {
  std::vector<core::Tensor> parts;
  for (const InputRef& ref : refs) {
    core::Tensor source;
    for (size_t i = 0; i < spec_.inputs.size() && !source.defined(); ++i)
      if (spec_.inputs[i].first == ref.from) source = inputs[i];
    for (size_t i = 0; i < outputs.size() && !source.defined(); ++i)
      if (spec_.blocks[i].name == ref.from) source = outputs[i];
    const bool whole = (ref.begin <= 0) && (ref.end < 0 || ref.end == source.cols());
    parts.push_back(whole ? source : core::slice_cols(source, ref.begin < 0 ? 0 : ref.begin,
                                                      ref.end < 0 ? source.cols() : ref.end));
  }
  return parts.size() == 1 ? parts.front() : core::concat(parts);
}

std::vector<core::Tensor> Network::run(const std::vector<core::Tensor>& inputs, const std::string& until) {
  if (inputs.size() != spec_.inputs.size())
    throw std::invalid_argument("Network::forward: expected " + std::to_string(spec_.inputs.size()) +
                                " inputs, got " + std::to_string(inputs.size()));
  for (size_t i = 0; i < inputs.size(); ++i)
    if (inputs[i].cols() != spec_.inputs[i].second)
      throw std::invalid_argument("Network::forward: input \"" + spec_.inputs[i].first + "\" has " +
                                  std::to_string(inputs[i].cols()) + " columns, expected " +
                                  std::to_string(spec_.inputs[i].second));
  std::vector<core::Tensor> outputs;
  for (size_t i = 0; i < blocks_.size(); ++i) {
    const std::vector<InputRef>& refs = spec_.blocks[i].inputs;
    if (blocks_[i].mlp) {
      outputs.push_back(blocks_[i].mlp->forward(gather(refs, inputs, outputs)));
    } else {  // the last input is the state
      const std::vector<InputRef> x(refs.begin(), refs.end() - 1);
      outputs.push_back(blocks_[i].gru->forward(gather(x, inputs, outputs), gather({refs.back()}, inputs, outputs)));
    }
    if (spec_.blocks[i].name == until) break;
  }
  return outputs;  // validate() guarantees the output and state blocks exist
}

core::Tensor Network::forward(const std::vector<core::Tensor>& inputs) { return run(inputs, spec_.output).back(); }

Network::Step Network::step(const std::vector<core::Tensor>& inputs) {
  if (spec_.state.empty()) return {forward(inputs), {}};
  const std::vector<core::Tensor> outputs = run(inputs, spec_.output);
  for (size_t i = 0; i < outputs.size(); ++i)
    if (spec_.blocks[i].name == spec_.state) return {outputs.back(), outputs[i]};
  throw std::logic_error("Network::step: the state block runs after the output");
}

core::Tensor Network::next_state(const std::vector<core::Tensor>& inputs) {
  if (spec_.state.empty()) throw std::logic_error("Network::next_state: the network has no state");
  return run(inputs, spec_.state).back();
}

namespace {

// A recurrent actor's first block: a GRU cell on the observation's columns, and the state, the
// row's last. (On the memory's columns too it would cost its GEMMs 3.5 times as much for a local
// map, whose columns the global network reads anyway.)
BlockSpec recurrent_block(int input_width, int state_width) {
  BlockSpec cell{"recurrent",
                 {{"obs", 0, envs::kObservationSize}, {"obs", input_width - state_width, input_width}},
                 {envs::kObservationSize, state_width}};
  cell.kind = BlockKind::gru;
  return cell;
}

}  // namespace

NetworkSpec sddpg_actor_spec(const SddpgActorSizes& sizes, int input_width, HiddenNorm norm, int state_width) {
  const auto [r0, r1] = columns(envs::kRanges);
  const auto [t0, t1] = columns(envs::kTarget);
  const auto [i0, i1] = columns(envs::kInternal);
  auto mlp = [](int in, const std::vector<int>& hidden, int out) {
    std::vector<int> s{in};
    s.insert(s.end(), hidden.begin(), hidden.end());
    s.push_back(out);
    return s;
  };
  BlockSpec obstacle{"sub_obstacle", {{"obs", r0, r1}}, mlp(r1 - r0, sizes.obstacle_hidden, sizes.branch_output)};
  BlockSpec target{"sub_target", {{"obs", t0, t1}}, mlp(t1 - t0, sizes.target_hidden, sizes.branch_output)};
  if (sizes.target_branch_sees_internal) {
    target.inputs.insert(target.inputs.begin(), InputRef{"obs", i0, i1});
    target.sizes.front() += i1 - i0;
  }
  std::vector<BlockSpec> blocks{obstacle, target};
  // What the global network reads of the row: all of it, or the columns before a recurrent state,
  // whose next value it reads instead.
  const int seen = input_width - state_width;
  BlockSpec global{"global", {{"sub_obstacle"}, {"sub_target"}, {"obs", 0, seen}}, {}};
  int global_in = 2 * sizes.branch_output + seen;
  if (state_width == 0) global.inputs.back() = {"obs"};  // as before recurrent actors, in the spec too
  if (!sizes.memory_hidden.empty() && seen > envs::kObservationSize) {
    const int memory_in = seen - envs::kObservationSize;
    blocks.push_back({"sub_memory", {{"obs", envs::kObservationSize, seen}},
                      mlp(memory_in, sizes.memory_hidden, sizes.memory_output)});
    global.inputs = {{"sub_obstacle"}, {"sub_target"}, {"sub_memory"}, {"obs", 0, envs::kObservationSize}};
    global_in += sizes.memory_output - memory_in;
  }
  if (state_width > 0) {
    blocks.insert(blocks.begin(), recurrent_block(input_width, state_width));
    global.inputs.push_back({"recurrent"});
    global_in += state_width;
  }
  global.sizes = mlp(global_in, sizes.global_hidden, envs::kActionSize);
  blocks.push_back(global);
  for (BlockSpec& b : blocks) b.hidden_norm = norm;
  return {NetworkKind::sddpg_actor, {{"obs", input_width}}, blocks, "global", state_width > 0 ? "recurrent" : ""};
}

NetworkSpec mlp_actor_spec(const std::vector<int>& hidden, int input_width, HiddenNorm norm, int state_width) {
  std::vector<int> sizes{input_width};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(envs::kActionSize);
  BlockSpec actor{"actor", {{"obs"}}, sizes};
  actor.hidden_norm = norm;
  if (state_width == 0) return {NetworkKind::mlp_actor, {{"obs", input_width}}, {actor}, "actor", ""};
  // The MLP reads the row's columns before the state, then the next state.
  actor.inputs = {{"obs", 0, input_width - state_width}, {"recurrent"}};
  return {NetworkKind::mlp_actor, {{"obs", input_width}}, {recurrent_block(input_width, state_width), actor}, "actor",
          "recurrent"};
}

NetworkSpec critic_spec(const std::vector<int>& hidden, int input_width, HiddenNorm norm, int unread) {
  std::vector<int> sizes{input_width - unread + envs::kActionSize};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(1);
  BlockSpec q{"q", {{"obs"}, {"action"}}, sizes, "relu", "identity", norm};
  if (unread > 0) q.inputs.front() = {"obs", 0, input_width - unread};
  return {NetworkKind::critic, {{"obs", input_width}, {"action", envs::kActionSize}}, {q}, "q", ""};
}

}  // namespace sdnav::nets
