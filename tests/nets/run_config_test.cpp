#include "nets/training/run_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace sdnav::nets {
namespace {

std::string message_of(const nlohmann::json& j) {
  try {
    RunConfig::from_json(j);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// data/configs/<algo>.json is what `sdnav train` uses without --config; they must not drift apart.
TEST(RunConfig, ShippedConfigFilesEqualTheBuiltInDefaults) {
  for (const Recipe recipe : {kDefaultRecipe, Recipe::paper}) {
    const std::string folder = recipe == kDefaultRecipe ? "/data/configs/" : "/data/configs/paper/";
    const std::string flag = recipe == kDefaultRecipe ? "" : " --recipe paper";
    for (const std::string& algo : algorithm_words()) {
      const std::string path = std::string(SDNAV_SOURCE_DIR) + folder + algo + ".json";
      const nlohmann::json defaults = RunConfig::defaults(algo, recipe).to_json();
      EXPECT_EQ(RunConfig::load(path).to_json(), defaults)
          << path << " differs from the defaults: regenerate it with `sdnav config --algo " << algo << flag << "`";
      std::ifstream in(path);  // and it lists every key, so the file documents the whole config
      EXPECT_EQ(nlohmann::json::parse(in), defaults)
          << path << " lacks a key: regenerate it with `sdnav config --algo " << algo << flag << "`";
    }
  }
}

TEST(RunConfig, ThePaperRecipeKeepsEveryPaperValueAndTheDefaultRecipeDeparts) {
  const RunConfig paper = RunConfig::defaults("sddpg", Recipe::paper);
  EXPECT_EQ(paper.env.to_json(), envs::EnvConfig::preset("ENV-I").to_json());
  EXPECT_EQ(paper.agent.to_json(), AgentConfig::defaults("sddpg").to_json());
  const RunConfig recipe = RunConfig::defaults("sddpg");
  EXPECT_EQ(recipe.recipe, kDefaultRecipe);
  EXPECT_NE(recipe.agent.to_json(), paper.agent.to_json());
  EXPECT_EQ(recipe.agent.epsilon_min, 0.05);
  // A file names its recipe; the absent keys take that recipe's defaults.
  const RunConfig from_file = RunConfig::from_json({{"recipe", "paper"}, {"agent", {{"algorithm", "td3"}}}});
  EXPECT_EQ(from_file.to_json(), RunConfig::defaults("td3", Recipe::paper).to_json());
  EXPECT_EQ(message_of({{"recipe", "tuned"}}), "unknown recipe 'tuned' (known: paper, sdnav-1, sdnav-2, sdnav-3, sdnav-4, sdnav-5, sdnav-6)");
}

// sdnav-2 departs from the paper in the reward and in what the actor's speed output commands,
// never in the world: its models fly in the presets as they are.
TEST(RunConfig, Sdnav2ChangesOnlyTheRewardAndTheActorsSpeedCommand) {
  for (const auto preset : envs::kEnvPresets) {
    const nlohmann::json paper = envs::EnvConfig::preset(preset).to_json();
    const nlohmann::json sdnav2 = recipe_world(Recipe::sdnav2, preset).to_json();
    std::vector<std::string> moved;
    for (const auto& [key, value] : paper.items())
      if (sdnav2.at(key) != value) moved.push_back(key);
    EXPECT_EQ(moved, (std::vector<std::string>{"approach_gain_limit", "obstacle_penalty_scale", "step_reward"})) << preset;
  }
  for (const char* algo : {"sddpg", "ddpg", "td3"}) {
    const AgentConfig paper = recipe_agent(Recipe::paper, algo), sdnav2 = recipe_agent(Recipe::sdnav2, algo);
    EXPECT_EQ(sdnav2.speed_action, SpeedAction::target) << algo;
    EXPECT_EQ(sdnav2.epsilon_min, 0.05) << algo;
    // The three ingredients the paper claims for SDDPG-NAV stay its own.
    EXPECT_EQ(sdnav2.decomposed_actor, paper.decomposed_actor) << algo;
    EXPECT_EQ(sdnav2.critic_loss, paper.critic_loss) << algo;
    EXPECT_EQ(sdnav2.decay_epsilon, paper.decay_epsilon) << algo;
    EXPECT_EQ(sdnav2.noise, paper.noise) << algo;
  }
}

// sdnav-3 adds a cheaper collision to the presets' reward; its training world of the paper's family
// is also at least ENV-II's density, the only geometry it moves: the world a preset names keeps the preset's.
TEST(RunConfig, Sdnav3MovesTheCollisionRewardAndOnlyItsTrainingWorldsDensity) {
  for (const auto preset : envs::kEnvPresets) {
    const nlohmann::json sdnav2 = recipe_world(Recipe::sdnav2, preset).to_json();
    const nlohmann::json world = recipe_world(Recipe::sdnav3, preset).to_json();
    const nlohmann::json training = recipe_training_world(Recipe::sdnav3, preset).to_json();
    std::vector<std::string> moved_in_world, moved_in_training;
    for (const auto& [key, value] : sdnav2.items()) {
      if (world.at(key) != value) moved_in_world.push_back(key);
      if (training.at(key) != world.at(key)) moved_in_training.push_back(key);
    }
    EXPECT_EQ(moved_in_world, std::vector<std::string>{"collision_reward"}) << preset;
    EXPECT_EQ(world.at("collision_reward"), -100.0) << preset;
    const bool walls = envs::EnvConfig::preset(preset).layout == "walls";
    const double density = envs::EnvConfig::preset(preset).density;
    // ENV-II and ENV-IV fly at 0.8 already; a walls world trains as its preset flies.
    const bool denser = !walls && density < 0.8;
    EXPECT_EQ(moved_in_training, denser ? std::vector<std::string>{"density"} : std::vector<std::string>{}) << preset;
    EXPECT_EQ(training.at("density"), walls ? density : std::max(density, 0.8)) << preset;
    // An older recipe trains where its preset flies.
    EXPECT_EQ(recipe_training_world(Recipe::sdnav2, preset).to_json(), sdnav2) << preset;
  }
  for (const char* algo : {"sddpg", "ddpg", "td3"}) {
    const AgentConfig sdnav2 = recipe_agent(Recipe::sdnav2, algo), sdnav3 = recipe_agent(Recipe::sdnav3, algo);
    EXPECT_EQ(sdnav3.speed_action, SpeedAction::stoppable_target) << algo;
    EXPECT_EQ(sdnav3.replay_capacity, 50'000) << algo;
    nlohmann::json rest = sdnav3.to_json();
    rest["speed_action"] = sdnav2.to_json()["speed_action"];
    rest["replay_capacity"] = sdnav2.replay_capacity;
    EXPECT_EQ(rest, sdnav2.to_json()) << algo << ": sdnav-3 moves another agent setting";
  }
  EXPECT_EQ(RunConfig::defaults("td3").env.density, 0.8);  // the default trains in the denser world
}

// sdnav-4 moves three agent settings of every algorithm and nothing of the worlds.
TEST(RunConfig, Sdnav4MovesTheCriticsFitAndTheGoalDistanceLimitOnly) {
  for (const std::string& algo : algorithm_words()) {
    const AgentConfig sdnav3 = recipe_agent(Recipe::sdnav3, algo), sdnav4 = recipe_agent(Recipe::sdnav4, algo);
    EXPECT_EQ(sdnav4.smooth_l1_beta, 100.0) << algo;
    EXPECT_EQ(sdnav4.critic_lr, 1e-3) << algo;
    EXPECT_EQ(sdnav4.goal_distance_limit, 1800.0) << algo;
    nlohmann::json rest = sdnav4.to_json();
    for (const char* key : {"smooth_l1_beta", "critic_lr", "goal_distance_limit"}) rest[key] = sdnav3.to_json()[key];
    EXPECT_EQ(rest, sdnav3.to_json()) << algo << ": sdnav-4 moves another agent setting";
  }
  for (const char* preset : {"ENV-I", "ENV-III", "WALLS-SPARSE"}) {
    EXPECT_EQ(recipe_world(Recipe::sdnav4, preset).to_json(), recipe_world(Recipe::sdnav3, preset).to_json()) << preset;
    EXPECT_EQ(recipe_training_world(Recipe::sdnav4, preset).to_json(),
              recipe_training_world(Recipe::sdnav3, preset).to_json())
        << preset;
  }
}

// sdnav-5 moves n_step of every algorithm and nothing else, of the agents or the worlds.
TEST(RunConfig, Sdnav5MovesTheStepsPerTransitionOnly) {
  for (const std::string& algo : algorithm_words()) {
    const AgentConfig sdnav4 = recipe_agent(Recipe::sdnav4, algo), sdnav5 = recipe_agent(Recipe::sdnav5, algo);
    EXPECT_EQ(sdnav4.n_step, 1) << algo;
    EXPECT_EQ(sdnav5.n_step, 3) << algo;
    nlohmann::json rest = sdnav5.to_json();
    rest["n_step"] = sdnav4.n_step;
    EXPECT_EQ(rest, sdnav4.to_json()) << algo << ": sdnav-5 moves another agent setting";
  }
  for (const char* preset : {"ENV-I", "ENV-III", "WALLS-SPARSE"})
    EXPECT_EQ(recipe_training_world(Recipe::sdnav5, preset).to_json(),
              recipe_training_world(Recipe::sdnav4, preset).to_json())
        << preset;
}

// sdnav-6 widens the decomposed actor's two sub-networks and moves nothing else; DDPG's and TD3's
// plain actors are not decomposed, so their settings stay sdnav-5's.
TEST(RunConfig, Sdnav6WidensTheDecomposedActorsSubNetworksOnly) {
  for (const std::string& algo : algorithm_words()) {
    const AgentConfig sdnav5 = recipe_agent(Recipe::sdnav5, algo), sdnav6 = recipe_agent(Recipe::sdnav6, algo);
    nlohmann::json rest = sdnav6.to_json();
    if (sdnav6.decomposed_actor) {
      EXPECT_EQ(sdnav6.sddpg_actor.obstacle_hidden, (std::vector<int>{64, 64})) << algo;
      EXPECT_EQ(sdnav6.sddpg_actor.target_hidden, (std::vector<int>{64, 64})) << algo;
      EXPECT_EQ(sdnav5.sddpg_actor.target_hidden, (std::vector<int>{32, 16})) << algo;
      rest["sddpg_actor"] = sdnav5.to_json()["sddpg_actor"];
    }
    EXPECT_EQ(rest, sdnav5.to_json()) << algo << ": sdnav-6 moves another agent setting";
  }
  EXPECT_TRUE(recipe_agent(Recipe::sdnav6, "sddpg").decomposed_actor);
  EXPECT_FALSE(recipe_agent(Recipe::sdnav6, "td3").decomposed_actor);
  for (const char* preset : {"ENV-I", "ENV-III", "WALLS-SPARSE"})
    EXPECT_EQ(recipe_training_world(Recipe::sdnav6, preset).to_json(),
              recipe_training_world(Recipe::sdnav5, preset).to_json())
        << preset;
}

TEST(RunConfig, WholeNumberSettingsRefuseFractionsAndNegativeSeeds) {
  EXPECT_EQ(message_of({{"train", {{"seed", -1}}}}), "config key train.seed must be a whole number >= 0, got -1");
  EXPECT_EQ(message_of({{"agent", {{"batch_size", 12.5}}}}), "config key agent.batch_size must be a whole number, got 12.5");
  EXPECT_EQ(message_of({{"train", {{"episodes", 1000000000000}}}}),
            "config key train.episodes must be a whole number in [-2147483648, 2147483647], got 1000000000000");
  EXPECT_EQ(message_of({{"train", {{"episodes", -3}}}}), "config key train.episodes must be a whole number > 0, got -3");
  EXPECT_EQ(message_of({{"agent", {{"batch_size", "many"}}}}), "config key agent.batch_size must be a whole number, got \"many\"");
  EXPECT_EQ(message_of({{"train", {{"saved_actor", "best"}}}}),
            "config key train.saved_actor must be \"target\" or \"online\", got \"best\"");
  EXPECT_EQ(message_of(nlohmann::json::parse(R"({"train": {"seed": 3}, "agent": {"batch_size": 64}})")), "");
}

// A memory sub-network needs a memory to read: refused in one line naming the setting otherwise.
TEST(RunConfig, AMemorySubNetworkNeedsAMemory) {
  const nlohmann::json branch = {{"sddpg_actor", {{"memory_hidden", {32}}}}};
  EXPECT_EQ(message_of({{"agent", branch}}),
            "config key agent.sddpg_actor.memory_hidden must be [] unless the decomposed actor has a memory "
            "(agent.actor_memory), got a memory sub-network with actor_memory 'none'");
  nlohmann::json with_map = branch;
  with_map["actor_memory"] = "local_map";
  EXPECT_EQ(message_of({{"agent", with_map}}), "");
  with_map["sddpg_actor"]["memory_hidden"] = {0};
  EXPECT_EQ(message_of({{"agent", with_map}}),
            "config key agent.sddpg_actor.memory_hidden must be layer sizes in 1..4096, got 0");
}

TEST(RunConfig, TableTwoValuesAreTheSddpgDefaultsOfThePaperRecipe) {
  const RunConfig c = RunConfig::defaults("sddpg", Recipe::paper);
  EXPECT_EQ(c.agent.actor_lr, 4e-4);
  EXPECT_EQ(c.agent.critic_lr, 4e-3);
  EXPECT_EQ(c.agent.gamma, 0.99);
  EXPECT_EQ(c.agent.batch_size, 128);
  EXPECT_EQ(c.agent.replay_capacity, 1'000'000);
  EXPECT_EQ(c.agent.tau, 1e-3);
  EXPECT_EQ(c.agent.epsilon_start, 0.7);
  EXPECT_EQ(c.env.stray_distance, 10'000.0);
  EXPECT_EQ(c.env.obstacle_penalty_scale, 50.0);
  EXPECT_EQ(c.env.step_reward, -5.0);
  EXPECT_EQ(c.env.range_finder_max_range, 100.0);
  EXPECT_EQ(c.train.episodes, 2000);
  EXPECT_EQ(c.agent.critic_loss, CriticLoss::smooth_l1);
  EXPECT_TRUE(c.agent.decomposed_actor);
}

TEST(RunConfig, JsonRoundTripKeepsEverySetting) {
  for (const char* algo : {"sddpg", "ddpg", "td3"}) {
    const RunConfig c = RunConfig::defaults(algo);
    EXPECT_EQ(RunConfig::from_json(c.to_json()).to_json(), c.to_json()) << algo;
  }
}

TEST(RunConfig, UnknownKeysAreNamed) {
  EXPECT_EQ(message_of({{"agent", {{"actor_lrr", 1e-3}}}}), "unknown config key agent.actor_lrr");
  EXPECT_EQ(message_of({{"trian", {}}}), "unknown config key config.trian");
  EXPECT_EQ(message_of({{"agent", {{"ou", {{"thta", 0.1}}}}}}), "unknown config key agent.ou.thta");
  EXPECT_NE(message_of({{"env", {{"densty", 0.5}}}}).find("densty"), std::string::npos);
}

TEST(RunConfig, BadValuesAreNamed) {
  EXPECT_NE(message_of({{"agent", {{"gamma", 1.5}}}}).find("agent.gamma"), std::string::npos);
  EXPECT_NE(message_of({{"agent", {{"batch_size", "many"}}}}).find("agent.batch_size"), std::string::npos);
  EXPECT_NE(message_of({{"agent", {{"critic_loss", "huber"}}}}).find("agent.critic_loss"), std::string::npos);
  EXPECT_NE(message_of({{"train", {{"episodes", 0}}}}).find("train.episodes"), std::string::npos);
  EXPECT_NE(message_of({{"agent", {{"algorithm", "ppo"}}}}).find("ppo"), std::string::npos);
  EXPECT_NE(message_of({{"env_preset", "ENV-IX"}}).find("ENV-IX"), std::string::npos);
}

TEST(RunConfig, AlgorithmDefaultsDifferOnlyInTheirIngredients) {
  const AgentConfig td3 = RunConfig::from_json({{"agent", {{"algorithm", "td3"}}}}).agent;
  EXPECT_TRUE(td3.twin_critics);
  EXPECT_EQ(td3.policy_delay, 2);
  EXPECT_EQ(td3.noise, ExplorationNoise::gaussian);
  EXPECT_FALSE(td3.decomposed_actor);
  EXPECT_EQ(td3.actor_lr, 4e-4);  // shared Table II optimisation settings
}

TEST(RunConfig, MissingFileAndBrokenJsonNameTheFile) {
  try {
    RunConfig::load("/nonexistent/x.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.json"), std::string::npos);
  }
  const std::string path = testing::TempDir() + "/broken_" + std::to_string(::getpid()) + ".json";
  std::ofstream(path) << "{\"agent\": ";
  EXPECT_THROW(RunConfig::load(path), std::runtime_error);
}

}  // namespace
}  // namespace sdnav::nets
