// A policy maps what the UAV observes to an action: a trained actor from a model file, or one of
// the non-learning controllers (straight, apf, wallfollow) that use the same observations. Evaluation, `act`,
// sweeps, figures and reproduction take any of them, so a baseline stands wherever a model does.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "envs/env_config.h"
#include "envs/observation.h"
#include "nets/memory/actor_memory.h"
#include "nets/policies/model_file.h"

namespace sdnav::nets {

class Policy {
 public:
  virtual ~Policy() = default;
  // Deterministic: the same observation sequence since reset() gives the same actions.
  virtual envs::Action act(const envs::Observation& observation) = 0;
  // Called at the start of every mission (for controllers that keep state between steps).
  virtual void reset() {}
  // The series key used for colours and table rows: sddpg, ddpg, td3, straight, apf, wallfollow, ...
  virtual std::string series() const = 0;
  // What a results file records about where the policy came from (model path and metadata, or
  // the controller's settings).
  virtual nlohmann::json describe() const = 0;
};

// A model file's actor (nets/policies/model_file.h); throws core::FormatError naming what is wrong.
std::unique_ptr<Policy> load_model_policy(const std::string& path);
// The same, to fly in `world`: also throws when the model was trained with other observation or
// action scales (nets::observation_scale_mismatch), since its inputs would mean something else.
std::unique_ptr<Policy> load_model_policy(const std::string& path, const envs::EnvConfig& world);

// What both load_model_policy overloads build on, for callers that act on many observations at once
// (the Python module's batched policies): the model file's actor, refused with a message naming
// the path when it is a critic, has another input or output width, or (when `world` is given)
// was trained with other observation or action scales.
LoadedModel load_actor_model(const std::string& path, const envs::EnvConfig* world);
// The same from the file's bytes (errors name `path`): the Python module keeps a model's bytes
// so that a policy can be pickled.
LoadedModel load_actor_model_bytes(std::string_view bytes, const std::string& path, const envs::EnvConfig* world);
// The Policy of an actor load_actor_model returned (it shares the network).
std::unique_ptr<Policy> make_model_policy(const std::string& path, LoadedModel actor);
// The actor's outputs, clamped to [-1, 1], for `rows` input rows (row-major, each
// actor.input_width() floats: the world's observation, then what the policy remembers,
// nets/memory/actor_memory.h, then a recurrent actor's state) into `outputs` (rows x kActionSize):
// the actions in the actor's terms, before its action mapping; a recurrent actor's next states
// into `states` (rows x its state width) when given.
void actor_outputs(const LoadedModel& actor, const float* inputs, int rows, float* outputs, float* states = nullptr);
// The world actions for those input rows into `actions` (rows x kActionSize): the actor's outputs
// through its action mapping (LoadedModel::mapping), clamped to [-1, 1]. For an actor without
// memory the rows are observations, and one row is exactly what a model Policy's act() returns.
void act_rows(const LoadedModel& actor, const float* inputs, int rows, float* actions);
// The world actions of memories.size() flights at their observations (row-major, kObservationSize
// each) into `actions`: each flight's memory completes its input row and is then told the action
// sent (and a recurrent actor's next state). One flight is what a model Policy's act() does; make
// each flight's memory with actor.flight_memory() and reset it at its mission's start.
void act_remembering(const LoadedModel& actor, const float* observations, std::span<FlightMemory> memories,
                     float* actions);

// One observation row (kObservationSize floats) through policy.act() into its action row
// (kActionSize floats): how a row of a batch becomes an action wherever a policy flies rows
// (`sdnav act`, the Python module's controllers).
void act_on_row(Policy& policy, const float* observation, float* action);

// A controller by name, and the policy of --model or --policy: nets/controllers/controller_registry.h.

}  // namespace sdnav::nets
