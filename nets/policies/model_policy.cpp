// The Policy of a trained actor loaded from a model file, and the batched form of the same actor.
#include <algorithm>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/files.h"
#include "core/base/settings_reader.h"
#include "core/no_grad.h"
#include "nets/policies/model_file.h"
#include "nets/policies/policy.h"

namespace sdnav::nets {
namespace {

class ModelPolicy : public Policy {
 public:
  ModelPolicy(std::string path, LoadedModel model)
      : path_(std::move(path)), model_(std::move(model)), memory_(model_.flight_memory()) {}

  envs::Action act(const envs::Observation& observation) override {
    envs::Action action;
    act_remembering(model_, observation.data(), std::span(&memory_, 1), action.data());
    return action;
  }

  void reset() override { memory_.reset(); }

  // A model with a memory or a recurrent state is a variant of its algorithm, so its rows never
  // join the memoryless ones.
  std::string series() const override {
    std::string series = model_.info.algorithm;
    if (model_.info.actor_memory != "none") series += "+" + model_.info.actor_memory;
    if (model_.network->spec().state_width() > 0) series += "+gru";
    return series;
  }

  nlohmann::json describe() const override {
    nlohmann::json j = describe_model_info(model_.info);  // every key nets/policies/model_file.h describes
    j["kind"] = "model";
    j["path"] = path_;
    return j;
  }

 private:
  std::string path_;
  LoadedModel model_;
  FlightMemory memory_;
};

}  // namespace

LoadedModel load_actor_model(const std::string& path, const envs::EnvConfig* world) {
  return load_actor_model_bytes(base::read_file_bytes(path), path, world);
}

LoadedModel load_actor_model_bytes(std::string_view bytes, const std::string& path, const envs::EnvConfig* world) {
  LoadedModel model = load_model_bytes(bytes, path);
  if (world) {
    const std::string mismatch = observation_scale_mismatch(model.info, *world);
    if (!mismatch.empty())
      throw std::runtime_error(path + ": " + mismatch + "; its inputs would mean something else here");
  }
  if (!model.network->spec().is_actor())
    throw std::runtime_error(path + ": holds a critic, not an actor; a policy needs an actor model");
  const NetworkSpec& spec = model.network->spec();
  const int width = model.input_width();
  if (spec.inputs.size() != 1 || spec.inputs[0].second != width || spec.output_size() != envs::kActionSize)
    throw std::runtime_error(path + ": the actor must map one input of " + std::to_string(width) +
                             " columns (the observation, then actor_memory " + model.info.actor_memory +
                             (spec.state_width() > 0 ? ", then its recurrent state" : "") + ") to " +
                             std::to_string(envs::kActionSize) + " actions");
  return model;
}

void actor_outputs(const LoadedModel& actor, const float* inputs, int rows, float* outputs, float* states) {
  core::NoGradGuard no_grad;
  const int width = actor.input_width();
  core::Matrix batch(rows, width);
  std::copy(inputs, inputs + static_cast<std::ptrdiff_t>(rows) * width, batch.data());
  for (int r = 0; r < rows; ++r) actor.inputs.to_actor(batch.row(r).data());  // the observation's columns
  const Network::Step step = actor.network->step({core::Tensor(std::move(batch))});
  const core::Matrix& a = step.output.value();
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < envs::kActionSize; ++i) outputs[r * envs::kActionSize + i] = clamp_unit(a(r, i));
  if (states && step.state.defined()) std::copy_n(step.state.value().data(), step.state.value().size(), states);
}

void act_rows(const LoadedModel& actor, const float* inputs, int rows, float* actions) {
  actor_outputs(actor, inputs, rows, actions);
  const int width = actor.input_width();
  for (int r = 0; r < rows; ++r) actor.mapping.to_world(inputs + r * width, actions + r * envs::kActionSize);
}

void act_remembering(const LoadedModel& actor, const float* observations, std::span<FlightMemory> memories,
                     float* actions) {
  const int rows = static_cast<int>(memories.size());
  std::vector<envs::Observation> seen(rows);
  std::vector<float> inputs;
  for (int r = 0; r < rows; ++r) {
    std::copy_n(observations + r * envs::kObservationSize, envs::kObservationSize, seen[r].begin());
    const std::vector<float> row = memories[r].input_row(seen[r]);
    inputs.insert(inputs.end(), row.begin(), row.end());
  }
  const int state_width = actor.network->spec().state_width();
  std::vector<float> states(static_cast<size_t>(rows) * state_width);
  actor_outputs(actor, inputs.data(), rows, actions, states.data());
  for (int r = 0; r < rows; ++r) {
    envs::Action sent;
    std::copy_n(actions + r * envs::kActionSize, envs::kActionSize, sent.begin());
    memories[r].remember(seen[r], sent, std::span<const float>(states).subspan(r * state_width, state_width));
    actor.mapping.to_world(observations + r * envs::kObservationSize, actions + r * envs::kActionSize);
  }
}

void act_on_row(Policy& policy, const float* observation, float* action) {
  envs::Observation o;
  std::copy(observation, observation + envs::kObservationSize, o.begin());
  const envs::Action a = policy.act(o);
  std::copy(a.begin(), a.end(), action);
}

std::unique_ptr<Policy> make_model_policy(const std::string& path, LoadedModel actor) {
  return std::make_unique<ModelPolicy>(path, std::move(actor));
}

std::unique_ptr<Policy> load_model_policy(const std::string& path) {
  return make_model_policy(path, load_actor_model(path, nullptr));
}

std::unique_ptr<Policy> load_model_policy(const std::string& path, const envs::EnvConfig& world) {
  return make_model_policy(path, load_actor_model(path, &world));
}

}  // namespace sdnav::nets
