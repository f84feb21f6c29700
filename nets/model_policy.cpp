// The Policy of a trained actor loaded from a model file, and the batched form of the same actor.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/base/settings_reader.h"
#include "core/no_grad.h"
#include "nets/model_file.h"
#include "nets/policy.h"

namespace sdnav::nets {
namespace {

class ModelPolicy : public Policy {
 public:
  ModelPolicy(std::string path, LoadedModel model) : path_(std::move(path)), model_(std::move(model)) {}

  envs::Action act(const envs::Observation& observation) override {
    envs::Action action;
    act_rows(model_, observation.data(), 1, action.data());
    return action;
  }

  std::string series() const override { return model_.info.algorithm; }

  nlohmann::json describe() const override {
    return {{"kind", "model"},
            {"path", path_},
            {"algorithm", model_.info.algorithm},
            {"seed", model_.info.seed},
            {"episodes", model_.info.episodes},
            {"speed_action", base::name_of(kSpeedActionNames, model_.info.speed_action)},
            {"source_revision", model_.info.source_revision},
            {"isa_level", model_.info.isa_level.empty() ? "unknown" : model_.info.isa_level}};
  }

 private:
  std::string path_;
  LoadedModel model_;
};

}  // namespace

LoadedModel load_actor_model(const std::string& path, const envs::EnvConfig* world) {
  LoadedModel model = load_model(path);
  if (world) {
    const std::string mismatch = observation_scale_mismatch(model.info, *world);
    if (!mismatch.empty())
      throw std::runtime_error(path + ": " + mismatch + "; its inputs would mean something else here");
  }
  if (!model.network->spec().is_actor())
    throw std::runtime_error(path + ": holds a critic, not an actor; a policy needs an actor model");
  const NetworkSpec& spec = model.network->spec();
  if (spec.inputs.size() != 1 || spec.inputs[0].second != envs::kObservationSize ||
      spec.output_size() != envs::kActionSize)
    throw std::runtime_error(path + ": the actor must map one input of " + std::to_string(envs::kObservationSize) +
                             " observation columns to " + std::to_string(envs::kActionSize) + " actions");
  return model;
}

void act_rows(const LoadedModel& actor, const float* observations, int rows, float* actions) {
  core::NoGradGuard no_grad;
  core::Matrix batch(rows, envs::kObservationSize);
  std::copy(observations, observations + rows * envs::kObservationSize, batch.data());
  for (int r = 0; r < rows; ++r) actor.inputs.to_actor(batch.row(r).data());
  const core::Matrix a = actor.network->forward({core::Tensor(std::move(batch))}).value();
  for (int r = 0; r < rows; ++r) {
    float* row = actions + r * envs::kActionSize;
    for (int i = 0; i < envs::kActionSize; ++i) row[i] = a(r, i);
    actor.mapping.to_world(observations + r * envs::kObservationSize, row);  // also clamps to [-1, 1]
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

std::unique_ptr<Policy> make_policy(const std::string& model_path, const std::string& policy_name,
                                    const envs::EnvConfig& env) {
  if (model_path.empty() == policy_name.empty())
    throw std::runtime_error("give exactly one of --model FILE and --policy straight|apf");
  return model_path.empty() ? make_baseline_policy(policy_name, env) : load_model_policy(model_path, env);
}

}  // namespace sdnav::nets
