// Test helper for tests/tools/read_model_compare.sh: writes a model file with seeded random
// weights and a CSV of seeded random observations, so `sdnav act` and tools/read_model.py can be
// compared on the same inputs without training anything.
//   read_model_fixture KIND MODEL_OUT STATES_OUT ROWS SEED [CEILING]
// KIND: sddpg_actor | mlp_actor | critic | mapped_actor (an SDDPG-NAV actor whose file records a
// stoppable target speed and a 900 m goal distance limit, so both mappings are compared) |
// memory_actor (an SDDPG-NAV actor with actor_memory previous_action and a target speed: its states
// carry a previous action in [-1, 1]^3 after the observation) | layer_norm_actor (an SDDPG-NAV actor
// with a LayerNorm after every hidden layer) | recurrent_actor (an SDDPG-NAV actor with a GRU state of
// kStateWidth: its states carry a state in [-1, 1] after the observation).
// CEILING (m) writes the model as trained in a world of that ceiling: other observation scales.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/files.h"
#include "core/base/rng.h"
#include "core/safetensors.h"
#include "envs/env_config.h"
#include "envs/observation.h"
#include "nets/policies/model_file.h"
#include "nets/agent/network.h"

namespace {

using namespace sdnav;

constexpr int kStateWidth = 8;

// Each block of the observation in its documented range, and now and then well outside it,
// so the comparison also covers saturated tanh units; then the `extra` columns (a memory's or a
// state's) in [-1, 1].
std::string random_states_csv(base::Rng& rng, int rows, const std::vector<std::string>& extra) {
  std::string out = "v,theta,omega,z";
  for (int i = 0; i < envs::kRangeFinderCount; ++i) out += ",range" + std::to_string(i);
  out += ",d_h,d_v,bearing,elevation";
  for (const std::string& name : extra) out += "," + name;
  out += "\n";
  char number[32];
  for (int r = 0; r < rows; ++r) {
    const double spread = (r % 10 == 9) ? 20.0 : 1.0;
    for (int c = 0; c < envs::kObservationSize; ++c) {
      const bool speed_or_altitude = c == envs::kSpeed || c == envs::kAltitude;
      const bool unit = speed_or_altitude || (c >= envs::kRanges.begin && c < envs::kRanges.end) || c == envs::kGoalDistance;
      const double v = unit ? rng.uniform(0.0, spread) : rng.uniform(-spread, spread);
      std::snprintf(number, sizeof number, "%.9g", v);
      if (c) out += ",";
      out += number;
    }
    for (size_t c = 0; c < extra.size(); ++c) {
      std::snprintf(number, sizeof number, ",%.9g", rng.uniform(-1.0, 1.0));
      out += number;
    }
    out += '\n';
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6 && argc != 7) {
    std::fprintf(stderr, "usage: read_model_fixture KIND MODEL_OUT STATES_OUT ROWS SEED [CEILING]\n");
    return 2;
  }
  try {
    const std::string kind = argv[1];
    if (kind != "mlp_actor" && kind != "sddpg_actor" && kind != "critic" && kind != "mapped_actor" &&
        kind != "memory_actor" && kind != "layer_norm_actor" && kind != "recurrent_actor")
      throw std::runtime_error("unknown kind '" + kind + "'");
    const bool memory = kind == "memory_actor";
    const int state_width = kind == "recurrent_actor" ? kStateWidth : 0;
    const int input_width = nets::actor_input_width(memory ? "previous_action" : "none") + state_width;
    base::Rng rng(std::strtoull(argv[5], nullptr, 10));
    // A critic is a valid model file that no policy may fly: the refusal is tested.
    const nets::HiddenNorm norm = kind == "layer_norm_actor" ? nets::HiddenNorm::layer_norm : nets::HiddenNorm::none;
    const nets::NetworkSpec spec = kind == "mlp_actor" ? nets::mlp_actor_spec({64, 64})
                                   : kind == "critic"  ? nets::critic_spec({16, 16})
                                                       : nets::sddpg_actor_spec(nets::SddpgActorSizes{}, input_width, norm, state_width);
    nets::Network network(spec, rng);
    envs::EnvConfig trained_in;
    if (argc == 7) trained_in.ceiling = std::strtod(argv[6], nullptr);
    const bool mapped = kind == "mapped_actor";
    const nets::SpeedAction speed = mapped   ? nets::SpeedAction::stoppable_target
                                    : memory ? nets::SpeedAction::target
                                             : nets::SpeedAction::change;
    nets::ModelInfo info = nets::model_info_for(trained_in, "none (random init)", speed, 0, 0);
    if (mapped) info.goal_distance_limit = 900;  // half of target_distance_scale: most states are clipped
    if (memory) info.actor_memory = "previous_action";
    nets::save_model(argv[2], network, info);
    std::vector<std::string> extra;
    if (memory) extra = {"a_speed", "a_heading", "a_climb"};
    for (int i = 0; i < state_width; ++i) extra.push_back(std::string("h").append(std::to_string(i)));
    base::write_file_atomic(argv[3], random_states_csv(rng, std::atoi(argv[4]), extra));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "read_model_fixture: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
