#include "nets/run_config.h"

#include <fstream>
#include <sstream>
#include <tuple>

#include "nets/settings_reader.h"

namespace sdnav::nets {

RunConfig RunConfig::defaults(const std::string& algorithm) {
  RunConfig c;
  c.agent = AgentConfig::defaults(algorithm);
  return c;
}

nlohmann::json RunConfig::to_json() const {
  return {{"env_preset", env_preset},
          {"env", env.to_json()},
          {"agent", agent.to_json()},
          {"train",
           {{"episodes", train.episodes},
            {"seed", train.seed},
            {"checkpoint_every", train.checkpoint_every},
            {"keep_checkpoints", train.keep_checkpoints},
            {"saved_actor", train.saved_actor}}}};
}

RunConfig RunConfig::from_json(const nlohmann::json& j) {
  SettingsReader r(j, "config");
  std::string algorithm = "sddpg";
  const nlohmann::json& agent = r.child("agent");
  if (agent.is_object() && agent.contains("algorithm") && agent["algorithm"].is_string())
    algorithm = agent["algorithm"].get<std::string>();
  RunConfig c = defaults(algorithm);
  r.read("env_preset", c.env_preset);
  c.env = envs::EnvConfig::from_json(r.child("env"), envs::EnvConfig::preset(c.env_preset));
  c.agent = AgentConfig::from_json(agent, c.agent);
  SettingsReader t(r.child("train"), "train");
  t.read("episodes", c.train.episodes);
  t.read("seed", c.train.seed);
  t.read("checkpoint_every", c.train.checkpoint_every);
  t.read("keep_checkpoints", c.train.keep_checkpoints);
  t.read("saved_actor", c.train.saved_actor);
  t.finish();
  r.finish();
  c.validate();
  return c;
}

RunConfig RunConfig::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read config file " + path);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw std::runtime_error("config file " + path + " is not valid JSON");
  try {
    return from_json(j);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void RunConfig::validate() const {
  env.validate();
  agent.validate();
  for (auto [key, range, value] : {std::tuple{"train.episodes", kEpisodesRange, train.episodes},
                                   {"train.checkpoint_every", kCheckpointEveryRange, train.checkpoint_every}})
    if (!range.contains(value)) throw std::runtime_error(range.violation("config key " + std::string(key), std::to_string(value)));
  require_setting(train.saved_actor == "target" || train.saved_actor == "online", "train.saved_actor",
                  "target or online", train.saved_actor);
  require_setting(train.keep_checkpoints >= 1, "train.keep_checkpoints", ">= 1", std::to_string(train.keep_checkpoints));
}

}  // namespace sdnav::nets
