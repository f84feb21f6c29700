// The Policy of a trained actor loaded from a model file.
#include <algorithm>
#include <stdexcept>

#include "core/no_grad.h"
#include "nets/model_file.h"
#include "nets/policy.h"

namespace sdnav::nets {
namespace {

class ModelPolicy : public Policy {
 public:
  ModelPolicy(std::string path, LoadedModel model) : path_(std::move(path)), model_(std::move(model)) {}

  envs::Action act(const envs::Observation& observation) override {
    core::NoGradGuard no_grad;
    core::Matrix row(1, envs::kObservationSize);
    std::copy(observation.begin(), observation.end(), row.data());
    const core::Matrix a = model_.network->forward({core::Tensor(std::move(row))}).value();
    envs::Action action;
    for (int i = 0; i < envs::kActionSize; ++i) action[i] = std::clamp(a(0, i), -1.0f, 1.0f);
    return action;
  }

  std::string series() const override { return model_.info.algorithm; }

  nlohmann::json describe() const override {
    return {{"kind", "model"},
            {"path", path_},
            {"algorithm", model_.info.algorithm},
            {"seed", model_.info.seed},
            {"episodes", model_.info.episodes},
            {"source_revision", model_.info.source_revision},
            {"isa_level", model_.info.isa_level.empty() ? "unknown" : model_.info.isa_level}};
  }

 private:
  std::string path_;
  LoadedModel model_;
};

std::unique_ptr<Policy> actor_policy(const std::string& path, LoadedModel model) {
  if (model.network->spec().kind == "critic")
    throw std::runtime_error(path + ": holds a critic, not an actor; a policy needs an actor model");
  return std::make_unique<ModelPolicy>(path, std::move(model));
}

}  // namespace

std::unique_ptr<Policy> load_model_policy(const std::string& path) { return actor_policy(path, load_model(path)); }

std::unique_ptr<Policy> load_model_policy(const std::string& path, const envs::EnvConfig& world) {
  LoadedModel model = load_model(path);
  const std::string mismatch = observation_scale_mismatch(model.info, world);
  if (!mismatch.empty())
    throw std::runtime_error(path + ": " + mismatch +
                             "; its inputs would mean something else here");
  return actor_policy(path, std::move(model));
}

std::unique_ptr<Policy> make_policy(const std::string& model_path, const std::string& policy_name,
                                    const envs::EnvConfig& env) {
  if (model_path.empty() == policy_name.empty())
    throw std::runtime_error("give exactly one of --model FILE and --policy straight|apf");
  return model_path.empty() ? make_baseline_policy(policy_name, env) : load_model_policy(model_path);
}

}  // namespace sdnav::nets
