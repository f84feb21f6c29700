// A network described by data: a small DAG of MLP blocks and, in a recurrent actor, one GRU cell.
//
// Every network of sdnav — the SDDPG-NAV actor (two sub-networks feeding a global network), the plain
// DDPG/TD3 actor, their recurrent forms and the critics — is one NetworkSpec. The same spec builds the module for training,
// is written into a model file's metadata, and rebuilds the module (or a numpy forward pass) from
// that file alone, so there is exactly one description of each architecture.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/names.h"
#include "core/base/rng.h"
#include "core/gru.h"
#include "core/module.h"
#include "core/sequential.h"
#include "core/tensor.h"
#include "envs/observation.h"

namespace sdnav::nets {

// One input of a block: a named network input or an earlier block's output, optionally a column
// slice [begin, end) of it (-1 = all columns).
struct InputRef {
  std::string from;
  int begin = -1;
  int end = -1;
};

// The normalisation after each hidden Linear of a block, before its activation.
enum class HiddenNorm { none, layer_norm };
// The words of a spec's "hidden_norm" (absent in a spec means none: model files without it read as before).
inline constexpr base::NameTable<HiddenNorm, 2> kHiddenNormNames{
    {{"none", HiddenNorm::none}, {"layer_norm", HiddenNorm::layer_norm}}};

// What a block computes: an MLP, or one step of a GRU cell (core/gru.h) whose last input is the
// previous step's state (absent in a spec means mlp: model files without it read as before).
enum class BlockKind { mlp, gru };
inline constexpr base::NameTable<BlockKind, 2> kBlockKindNames{{{"mlp", BlockKind::mlp}, {"gru", BlockKind::gru}}};

// An MLP: sizes[0] is the width of the concatenated inputs, sizes.back() the output width. A GRU
// block: sizes {x, H}, x the width of every input but the last, which is the H-wide state; its
// activations and norm are the cell's own (the fields are not read).
struct BlockSpec {
  std::string name;
  std::vector<InputRef> inputs;
  std::vector<int> sizes;
  std::string hidden_activation = "relu";  // relu | tanh | sigmoid | identity
  std::string output_activation = "tanh";
  HiddenNorm hidden_norm = HiddenNorm::none;
  BlockKind kind = BlockKind::mlp;
};

// One layer of a block as nn.Sequential would hold it: its index is its state-dict name
// ("<block>.<index>.weight"). A layer with parameters has a weight and a bias: a Linear's
// [width, in_width], a LayerNorm's [width] each. A GRU block is one layer, the cell itself, whose
// parameters are named as torch.nn.GRUCell's under the block ("<block>.weight_ih" [3 width, in_width],
// "<block>.weight_hh" [3 width, width], "<block>.bias_ih" and "<block>.bias_hh" [3 width]).
struct LayerSpec {
  enum class Kind { linear, layer_norm, activation, gru };
  Kind kind;
  int index;
  int in_width;
  int width;
  std::string activation;  // the activation's word (Kind::activation)
};
// The block's layers in order: Linear, [LayerNorm,] activation, ..., the last Linear and the output
// activation. The one place that turns a block's description into layers: Network builds them,
// the model-file check expects their parameters (tools/read_model.py mirrors it).
std::vector<LayerSpec> block_layers(const BlockSpec& block);

enum class NetworkKind { sddpg_actor, mlp_actor, critic };
// The words a model file's "network.kind" uses (read and written only in network.cpp).
inline constexpr base::NameTable<NetworkKind, 3> kNetworkKindNames{
    {{"sddpg_actor", NetworkKind::sddpg_actor}, {"mlp_actor", NetworkKind::mlp_actor}, {"critic", NetworkKind::critic}}};
std::string_view to_string(NetworkKind kind);

struct NetworkSpec {
  NetworkKind kind = NetworkKind::mlp_actor;
  std::vector<std::pair<std::string, int>> inputs;   // named inputs and their widths, in call order
  std::vector<BlockSpec> blocks;                     // in evaluation order
  std::string output;                                // the block whose output the network returns
  // The GRU block whose output is the next step's state, for a recurrent actor: its state input is
  // the last columns of the input row, and a flight feeds its output back there (Network::step).
  // Empty: none (absent in a spec, as in every file written before recurrent actors).
  std::string state;

  nlohmann::json to_json() const;
  static NetworkSpec from_json(const nlohmann::json& j);  // throws naming the malformed field
  void validate() const;                                  // widths, references, activations
  int output_size() const;
  int state_width() const;  // the state block's width, 0 without one
  bool is_actor() const { return kind != NetworkKind::critic; }
};

// A NetworkSpec made into parameters. Parameter names follow PyTorch's nn.Sequential of block_layers():
// "<block>.0.weight", "<block>.0.bias", "<block>.2.weight", ... (a LayerNorm, where there is one, at 1, 4, ...).
class Network : public core::Cloneable<Network> {
 public:
  Network(NetworkSpec spec, base::Rng& rng);
  // The spec's shape with every parameter zero, for a loader to fill (nets/policies/model_file.h).
  static std::shared_ptr<Network> zeros(NetworkSpec spec);

  // One tensor per spec input, in spec order, each batch x width.
  core::Tensor forward(const std::vector<core::Tensor>& inputs);
  // A recurrent actor's step: the output and the next state (the spec's state block).
  struct Step {
    core::Tensor output, state;
  };
  Step step(const std::vector<core::Tensor>& inputs);
  // The next state alone: only the blocks up to the state block run.
  core::Tensor next_state(const std::vector<core::Tensor>& inputs);
  const NetworkSpec& spec() const { return spec_; }
  std::shared_ptr<core::Module> empty_like() const override { return zeros(spec_); }

 private:
  struct Uninitialised {};
  Network(NetworkSpec spec, Uninitialised);
  std::vector<core::Tensor> run(const std::vector<core::Tensor>& inputs, const std::string& until);
  core::Tensor gather(const std::vector<InputRef>& refs, const std::vector<core::Tensor>& inputs,
                      const std::vector<core::Tensor>& outputs) const;
  void add_block(const BlockSpec& block, base::Rng* rng);  // drawn from rng, or zeros without one

  // One module per block: an MLP, or a GRU block's cell.
  struct Block {
    std::shared_ptr<core::Sequential> mlp;
    std::shared_ptr<core::GruCell> gru;
  };
  NetworkSpec spec_;
  std::vector<Block> blocks_;
};

// SDDPG-NAV's actor (Fig. 4): sub-network 1 on the range finders, sub-network 2 on the target
// state (optionally with the internal state), global network on [a_o, a_g, s].
struct SddpgActorSizes {
  std::vector<int> obstacle_hidden{32, 16};
  std::vector<int> target_hidden{32, 16};
  int branch_output = 3;
  std::vector<int> global_hidden{64, 64};
  bool target_branch_sees_internal = false;
  // A third sub-network on what the policy remembers (nets/memory/actor_memory.h), beside the paper's
  // two: the global network then reads [a_o, a_g, a_m, s] instead of [a_o, a_g, s, memory]. Empty
  // (the default, and the only choice without a memory): the memory's columns enter the global
  // network as they are.
  std::vector<int> memory_hidden{};
  int memory_output = 8;
};
// The specs below are laid out on envs/observation.h's blocks and action size (Network validates
// a spec when it is built from one). Their input "obs" is `input_width` columns wide: the
// observation, then what the policy remembers (nets/memory/actor_memory.h), which the SDDPG-NAV actor's
// global network reads, or its memory sub-network when SddpgActorSizes::memory_hidden is set, then,
// for a recurrent actor (`state_width` > 0), its previous state. A recurrent actor's first block,
// "recurrent", is a GRU cell of state_width on the observation's columns (what a memory kind adds
// reaches the global network as before); its output takes the state's place in what the global
// network (or the MLP) reads, and is the spec's state.
NetworkSpec sddpg_actor_spec(const SddpgActorSizes& sizes, int input_width = envs::kObservationSize,
                             HiddenNorm norm = HiddenNorm::none, int state_width = 0);
// DDPG's and TD3's actor: one MLP on the whole state, tanh output.
NetworkSpec mlp_actor_spec(const std::vector<int>& hidden, int input_width = envs::kObservationSize,
                           HiddenNorm norm = HiddenNorm::none, int state_width = 0);
// Q(s, a): one MLP on [s, a] with the global network's structure, linear output. s is the row
// but its last `unread` columns (a recurrent actor's state, when the critic is not to read it).
NetworkSpec critic_spec(const std::vector<int>& hidden, int input_width = envs::kObservationSize,
                        HiddenNorm norm = HiddenNorm::none, int unread = 0);

}  // namespace sdnav::nets
