// sdnav act --model FILE --input states.csv --output actions.csv [--episodes]
//
// Batch inference with a model file and nothing else: one observation per CSV row (20 numbers in
// envs/observation.h's order), one action row out (3 numbers in [-1, 1], header
// speed_change,heading_change,climb_rate_change). The input may start with a header line of
// column names (each a word, none a number or nan/inf); it is skipped. Blank lines are skipped.
// Any other bad row, a first row of data with a bad value included, is an error naming the file,
// line and column.
//
// Rows are independent states by default: a controller starts afresh at each, and a model with a
// memory (its `actor_memory` metadata, nets/memory/actor_memory.h) keeps none between rows, so each row
// is its whole input, the observation followed by what it remembers (23 numbers for
// previous_action) and a recurrent actor's state. With --episodes the rows are the steps of missions in order, each starting
// with its episode's number: the policy goes through the seam every flight does (reset where the
// number changes, its memory kept between an episode's rows), so a row is the number and the
// observation alone, whatever the memory. See docs/model-format.md.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/csv.h"
#include "core/base/files.h"
#include "core/tensor.h"
#include "envs/observation.h"
#include "nets/controllers/controller_registry.h"
#include "nets/policies/model_file.h"
#include "nets/policies/policy.h"
#include "nets/training/run_config.h"
#include "tools/cli/commands.h"
#include "tools/cli/flags.h"

namespace sdnav::cli {
namespace {

struct ActOptions {
  std::string model;
  std::string policy;  // a controller (nets/controllers/controller_registry.h) instead of a model
  // The world whose scales a controller reads the observation with, and a model must have been
  // trained with: a preset, or the env section of a config file.
  std::string env = "ENV-I";
  std::string config_path;
  std::string input;
  std::string output;
  bool episodes = false;  // the first column numbers the episode; the policy keeps its state through one
};

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The whole field must be one finite number that is also a finite float ("1e3" yes, "1e3x", "",
// "nan", "1e39" no).
bool parse_number(const std::string& field, float& value) {
  const std::optional<double> v = base::number_field(field);
  if (!v || !std::isfinite(*v)) return false;
  value = static_cast<float>(*v);
  return std::isfinite(value);
}

// A column name: a letter or '_' first, then letters, digits and _ . [ ] -; never a number's
// spelling (nan, inf, infinity in any case), so a data row with a bad first value is not taken
// for a header and dropped.
bool is_column_name(const std::string& field) {
  if (field.empty() || !(std::isalpha(static_cast<unsigned char>(field[0])) || field[0] == '_')) return false;
  std::string lower;
  for (char ch : field) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && std::string("_.[]-").find(ch) == std::string::npos) return false;
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return lower != "nan" && lower != "inf" && lower != "infinity";
}

bool is_header(const std::vector<std::string>& fields) {
  return std::all_of(fields.begin(), fields.end(), is_column_name);
}

core::Matrix read_states_csv(const std::string& path, int width) {
  std::vector<float> values;
  for (base::CsvLine& line : base::csv_lines(base::read_file_bytes(path))) {
    for (std::string& field : line.fields) field = trim(field);
    const std::vector<std::string>& fields = line.fields;
    if (values.empty() && line.number == 1 && is_header(fields)) {
      if (static_cast<int>(fields.size()) != width)
        throw std::runtime_error(path + " line 1: a header of " + std::to_string(fields.size()) + " column names, expected " +
                                 std::to_string(width));
      continue;
    }
    const std::string where = path + " line " + std::to_string(line.number);
    if (static_cast<int>(fields.size()) != width)
      throw std::runtime_error(where + ": " + std::to_string(fields.size()) + " columns, expected " + std::to_string(width));
    for (int c = 0; c < width; ++c) {
      float v = 0.0f;
      if (!parse_number(fields[c], v))
        throw std::runtime_error(where + " column " + std::to_string(c + 1) + ": '" + fields[c].substr(0, 40) +
                                 "' is not a finite number");
      values.push_back(v);
    }
  }
  if (values.empty()) throw std::runtime_error(path + ": no state rows");
  core::Matrix states(static_cast<core::Index>(values.size() / width), width);
  std::copy(values.begin(), values.end(), states.data());
  return states;
}

// nets::load_actor_model refuses what eval refuses (a critic, other widths, other scales); act
// also refuses an actor whose output is not tanh, so that no action it writes was clamped.
void check_tanh_output(const std::string& path, const nets::NetworkSpec& spec) {
  for (const nets::BlockSpec& b : spec.blocks)
    if (b.name == spec.output && b.output_activation != "tanh")
      throw std::runtime_error(path + ": the actor's output activation is '" + b.output_activation + "', expected 'tanh'");
}

std::string actions_csv(const core::Matrix& actions) {
  std::string out = "speed_change,heading_change,climb_rate_change\n";
  char number[32];
  for (core::Index r = 0; r < actions.rows(); ++r) {
    for (core::Index c = 0; c < actions.cols(); ++c) {
      // %.9g: enough digits that the float read back is the float written.
      std::snprintf(number, sizeof number, "%.9g", actions(r, c));
      if (c) out += ',';
      out += number;
    }
    out += '\n';
  }
  return out;
}

// A controller acts on each row as the first observation of a mission (reset before every row),
// since the rows of a CSV are independent states.
core::Matrix controller_actions(nets::Policy& policy, const core::Matrix& states) {
  core::Matrix actions(states.rows(), envs::kActionSize);
  for (core::Index r = 0; r < states.rows(); ++r) {
    policy.reset();
    nets::act_on_row(policy, states.row(r).data(), actions.row(r).data());
  }
  return actions;
}

// --episodes: each row's first column is its episode's number, a whole number; the policy is
// reset where it changes and acts on the rest of the row, as a flight's steps in order.
core::Matrix episode_actions(nets::Policy& policy, const core::Matrix& rows, const std::string& path) {
  core::Matrix actions(rows.rows(), envs::kActionSize);
  for (core::Index r = 0; r < rows.rows(); ++r) {
    const float episode = rows(r, 0);
    if (episode != std::floor(episode))
      throw std::runtime_error(path + ": row " + std::to_string(r + 1) + "'s episode number " + std::to_string(episode) +
                               " is not a whole number");
    if (r == 0 || episode != rows(r - 1, 0)) policy.reset();
    nets::act_on_row(policy, rows.row(r).data() + 1, actions.row(r).data());
  }
  return actions;
}

// The model act flies: refused, as eval refuses it, when trained with other observation or action
// scales (it would read these states as something else), and when its output is not tanh.
nets::LoadedModel actor_model(const ActOptions& options, const envs::EnvConfig& world) {
  nets::LoadedModel model = nets::load_actor_model(options.model, &world);
  check_tanh_output(options.model, model.network->spec());
  return model;
}

void run_act(const ActOptions& options) {
  if (options.model.empty() == options.policy.empty())
    throw UsageError("give exactly one of --model FILE and --policy NAME");
  const envs::EnvConfig world = options.config_path.empty() ? envs::EnvConfig::preset(options.env)
                                                            : nets::RunConfig::load(options.config_path).env;
  if (options.episodes) {  // a model or a controller, through the Policy seam
    const std::unique_ptr<nets::Policy> policy =
        options.policy.empty() ? nets::make_model_policy(options.model, actor_model(options, world))
                               : nets::make_policy(options.model, options.policy, world);
    const core::Matrix rows = read_states_csv(options.input, 1 + envs::kObservationSize);
    base::write_file_atomic(options.output, actions_csv(episode_actions(*policy, rows, options.input)));
    return;
  }
  if (!options.policy.empty()) {
    auto policy = nets::make_policy(options.model, options.policy, world);
    const core::Matrix states = read_states_csv(options.input, envs::kObservationSize);
    base::write_file_atomic(options.output, actions_csv(controller_actions(*policy, states)));
    return;
  }
  const nets::LoadedModel model = actor_model(options, world);
  const core::Matrix states = read_states_csv(options.input, model.input_width());
  // The world actions, as eval flies them: the actor's outputs through its action mapping.
  core::Matrix actions(states.rows(), envs::kActionSize);
  nets::act_rows(model, states.data(), static_cast<int>(states.rows()), actions.data());
  base::write_file_atomic(options.output, actions_csv(actions));
}

}  // namespace

void add_act_command(CLI::App& app) {
  auto options = std::make_shared<ActOptions>();
  CLI::App* act = app.add_subcommand("act", "Actions of a model file's actor for a CSV of observations");
  act->add_option("--model", options->model, "model file (.safetensors) written by sdnav train");
  act->add_option("--policy", options->policy, "a non-learning controller instead of a model: " + nets::controller_choices())
      ->check(baseline_policy_name());
  CLI::Option* env = act->add_option("--env", options->env,
                                     "the world preset whose scales the policy reads the states with (ENV-I); "
                                     "a model trained with other scales is refused")
                          ->check(env_preset_name());
  act->add_option("--config", options->config_path, "a config file (e.g. a run's config.json): its env section is the world")
      ->excludes(env);
  act->add_option("--input", options->input,
                  "CSV of states: 20 columns per row (a model with actor_memory previous_action: 23, the "
                  "observation then the previous action), optional header line")
      ->required();
  act->add_option("--output", options->output, "CSV of actions to write (3 columns, with header)")->required();
  act->add_flag("--episodes", options->episodes,
                "the rows are missions' steps in order, each first numbering its episode (21 columns): the policy "
                "keeps its state (a model's memory, a controller's) through an episode and starts afresh where the "
                "number changes");
  act->callback([options] { run_act(*options); });
}

}  // namespace sdnav::cli
