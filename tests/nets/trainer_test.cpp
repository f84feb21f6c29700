#include "nets/training/trainer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "core/base/files.h"
#include "core/base/folder_lock.h"
#include "core/isa.h"
#include "core/safetensors.h"
#include "nets/policies/model_file.h"
#include "nets/agent/recipe.h"
#include "nets/policies/policy.h"
#include "tests/nets/episodes_csv.h"
#include "tests/nets/tiny_run.h"

namespace sdnav::nets {
namespace {

namespace fs = std::filesystem;

RunConfig tiny(const std::string& algorithm, int episodes) {
  RunConfig c = testing_support::tiny_run(algorithm, episodes, /*seed=*/5, /*max_steps=*/40, /*checkpoint_every=*/2);
  c.train.keep_checkpoints = 100;
  return c;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("sdnav_trainer_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string deterministic_columns(const fs::path& dir) {
  return testing_support::episodes_without_wall_seconds(dir / "episodes.csv");
}

int rows(const fs::path& dir) {
  std::ifstream in(dir / "episodes.csv");
  std::string line;
  int n = -1;  // header
  while (std::getline(in, line)) ++n;
  return n;
}

std::string train(const RunConfig& c, const fs::path& dir, bool resume = false) {
  Trainer(c, dir.string(), resume ? Trainer::Start::resume : Trainer::Start::fresh).run();
  return deterministic_columns(dir);
}

TEST(Trainer, WritesTheRunDirectory) {
  const fs::path dir = fresh_dir("files");
  train(tiny("sddpg", 3), dir);
  EXPECT_EQ(rows(dir), 3);
  EXPECT_TRUE(fs::exists(dir / "config.json"));
  EXPECT_EQ(RunConfig::load((dir / "config.json").string()).to_json(), tiny("sddpg", 3).to_json());
  const LoadedModel model = load_model((dir / "model.safetensors").string());
  EXPECT_EQ(model.network->spec().kind, NetworkKind::sddpg_actor);
  EXPECT_EQ(model.info.episodes, 3);
  std::ifstream in(dir / "episodes.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, EpisodeRecord::csv_header());
}

TEST(Trainer, SavesTheTargetActorUnlessToldOtherwise) {
  for (const char* which : {"target", "online"}) {
    RunConfig c = tiny("sddpg", 2);
    c.train.saved_actor = std::string(which) == "target" ? SavedActor::target : SavedActor::online;
    const fs::path dir = fresh_dir(std::string("saved_") + which);
    Trainer trainer(c, dir.string(), Trainer::Start::fresh);
    trainer.run();
    const Network& expected = std::string(which) == "target" ? trainer.agent().actor_target() : trainer.agent().actor();
    const Network& other = std::string(which) == "target" ? trainer.agent().actor() : trainer.agent().actor_target();
    const LoadedModel model = load_model((dir / "model.safetensors").string());
    const auto saved = model.network->named_parameters();
    const auto want = expected.named_parameters(), differ = other.named_parameters();
    ASSERT_EQ(saved.size(), want.size());
    bool any_difference = false;
    for (size_t i = 0; i < saved.size(); ++i) {
      EXPECT_EQ(saved[i].second.value(), want[i].second.value()) << which << " " << saved[i].first;
      any_difference |= saved[i].second.value() != differ[i].second.value();
    }
    EXPECT_TRUE(any_difference) << "online and target actors coincide, so the test shows nothing";
  }
}

TEST(Trainer, TheHelperFliesTheEarlyEpisodesAndItsShareDecays) {
  // In an empty world the apf controller arrives; an untrained actor does not.
  RunConfig c = tiny("sddpg", 6);
  c.env.density = 0;
  c.env.max_steps = 300;
  c.train.helper = "apf";
  c.train.helper_episodes = 3;  // share 1, 2/3, 1/3, then never
  const fs::path dir = fresh_dir("helper");
  train(c, dir);
  std::ifstream in(dir / "episodes.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> outcomes;
  while (std::getline(in, line)) outcomes.push_back(EpisodeRecord::from_csv_row(line).outcome == envs::Outcome::success ? "s" : "f");
  ASSERT_EQ(outcomes.size(), 6u);
  EXPECT_EQ(outcomes[0], "s");  // share 1: the helper always flies the first episode
  EXPECT_EQ(outcomes[3] + outcomes[4] + outcomes[5], "fff");  // past helper_episodes the actor flies alone
  EXPECT_EQ(train(c, fresh_dir("helper_again")), deterministic_columns(dir));
}

// Any controller may help: the wall-follower flies the first episode in an empty world as apf
// would (it is apf until it is stuck) and arrives; a name no controller has is refused in one line.
TEST(Trainer, AnyControllerMayHelpAndAnUnknownHelperIsRefused) {
  RunConfig c = tiny("sddpg", 1);
  c.env.density = 0;
  c.env.max_steps = 300;
  c.train.helper = "wallfollow";
  c.train.helper_episodes = 1;  // share 1 in episode 1
  const fs::path dir = fresh_dir("helper_wallfollow");
  train(c, dir);
  EXPECT_EQ(RunDirectory(dir.string()).episodes().at(0).outcome, envs::Outcome::success);
  c.train.helper = "nosuch";
  c.train.helper_episodes = 0;  // checked even when it would never fly
  EXPECT_THAT([&] { train(c, fresh_dir("helper_nosuch")); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(
                  "config key train.helper must be none or one of straight, apf, wallfollow, got 'nosuch'")));
}

TEST(Trainer, SameSeedSameCurveBitForBit) {
  for (const char* algo : {"sddpg", "ddpg", "td3"}) {
    const std::string a = train(tiny(algo, 4), fresh_dir(std::string("det_a_") + algo));
    const std::string b = train(tiny(algo, 4), fresh_dir(std::string("det_b_") + algo));
    EXPECT_EQ(a, b) << algo;
    RunConfig other = tiny(algo, 4);
    other.train.seed = 6;
    EXPECT_NE(a, train(other, fresh_dir(std::string("det_c_") + algo))) << algo;
  }
}

// A run cut off after any checkpoint, with a half-written row, ends identical to an uncut one.
TEST(Trainer, ResumeFromAMidRunCheckpointIsExact) {
  const std::string uncut = train(tiny("td3", 6), fresh_dir("uncut"));
  const fs::path dir = fresh_dir("cut");
  train(tiny("td3", 6), dir);
  fs::remove(dir / "checkpoints" / "episode-0000006.ckpt");
  fs::remove(dir / "checkpoints" / "episode-0000004.ckpt");
  std::ofstream(dir / "episodes.csv", std::ios::app) << "7,12.5,3";  // a row cut by the kill
  EXPECT_EQ(train(tiny("td3", 6), dir, /*resume=*/true), uncut);
}

// A curriculum flies its world first: over every episode it is a plain run in that world, bit for
// bit; over two of four, the first two rows are that run's and the rest the config's world's; and
// a run cut after its curriculum resumes exactly; revisited, its world flies again every n-th episode.
TEST(Trainer, ACurriculumFliesItsWorldFirstThenTheConfigsAndResumesExactly) {
  RunConfig plain = tiny("td3", 4);  // ENV-I's training world, as the preset gives it
  plain.env = recipe_training_world(plain.recipe, "ENV-I");
  RunConfig walls = plain;
  walls.env_preset = "WALLS-SPARSE";
  walls.env = recipe_training_world(walls.recipe, "WALLS-SPARSE");
  walls.train.curriculum_world = "ENV-I";
  walls.train.curriculum_episodes = 4;
  const std::string in_env_i = train(plain, fresh_dir("curriculum_plain"));
  EXPECT_EQ(train(walls, fresh_dir("curriculum_all")), in_env_i);
  auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  walls.train.curriculum_episodes = 2;
  const fs::path dir = fresh_dir("curriculum_half");
  const std::string half = train(walls, dir);
  const std::vector<std::string> a = lines(in_env_i), b = lines(half);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::vector<std::string>(a.begin(), a.begin() + 3), std::vector<std::string>(b.begin(), b.begin() + 3));
  EXPECT_NE(a[3], b[3]);  // episode 3 flies the walls world
  fs::remove(dir / "checkpoints" / "episode-0000004.ckpt");
  EXPECT_EQ(train(walls, dir, /*resume=*/true), half);
  // Revisited every episode after the first, ENV-I flies throughout: the plain run again; every
  // second episode, episodes 1 and 3 fly ENV-I and 2 and 4 the walls world.
  walls.train.curriculum_episodes = 1;
  walls.train.curriculum_revisit_every = 1;
  EXPECT_EQ(train(walls, fresh_dir("curriculum_revisited_always")), in_env_i);
  walls.train.curriculum_revisit_every = 2;
  EXPECT_TRUE(walls.train.flies_curriculum_world(3));
  EXPECT_FALSE(walls.train.flies_curriculum_world(4));
  const std::vector<std::string> revisited = lines(train(walls, fresh_dir("curriculum_revisited")));
  ASSERT_EQ(revisited.size(), a.size());
  EXPECT_EQ(revisited[1], a[1]);
  EXPECT_NE(revisited[2], a[2]);  // episode 2 flies the walls world
  walls.train.curriculum_world = "ENV-IX";
  EXPECT_THROW(walls.validate(), std::runtime_error);
}

TEST(Trainer, ADamagedCheckpointIsSkippedForAnOlderOne) {
  const std::string uncut = train(tiny("sddpg", 4), fresh_dir("uncut2"));
  const fs::path dir = fresh_dir("damaged");
  train(tiny("sddpg", 4), dir);
  const fs::path newest = dir / "checkpoints" / "episode-0000004.ckpt";
  std::string bytes = base::read_file_bytes(newest.string());
  bytes[bytes.size() / 2] ^= 0x5a;
  base::write_file_atomic(newest.string(), bytes);
  EXPECT_EQ(train(tiny("sddpg", 4), dir, /*resume=*/true), uncut);
}

// The trainer's state as bytes, without the wall time (which moves while it is read).
std::string state_bytes(const Trainer& trainer) {
  core::TensorFile state = trainer.state();
  state.metadata.erase("wall_seconds");
  return core::serialize_safetensors(state);
}

// A checkpoint whose agent and replay buffer read but whose replay random state (read after the
// world's) or step total is malformed changes nothing of the trainer it is restored into.
TEST(Trainer, ARestoreThatFailsHalfWayLeavesTheTrainerAsItWas) {
  const fs::path source = fresh_dir("halfway_source");
  train(tiny("sddpg", 4), source);
  const core::TensorFile good = core::read_safetensors((source / "checkpoints" / "episode-0000004.ckpt").string());
  Trainer trainer(tiny("sddpg", 4), fresh_dir("halfway").string(), Trainer::Start::fresh);
  ASSERT_NE(good.meta("env_rng"), trainer.state().meta("env_rng"));  // a restore that got that far would show
  const std::string before = state_bytes(trainer);
  for (const auto& [key, text] : std::vector<std::pair<std::string, std::string>>{
           {"replay_rng", "xoshiro256ss 0 0 0 0 0 0"}, {"total_steps", "12.5"}}) {
    core::TensorFile bad = good;
    bad.metadata[key] = text;
    EXPECT_THROW(trainer.restore(bad), std::runtime_error) << key;
    EXPECT_EQ(state_bytes(trainer), before) << key;
  }
  trainer.restore(good);
  EXPECT_EQ(trainer.state().meta("env_rng"), good.meta("env_rng"));
}

// Damaged run folders: what a resume finds and does.
std::string file_text(const fs::path& p) { return base::read_file_bytes(p.string()); }

TEST(Trainer, AShortenedEpisodesCsvResumesFromTheNewestCheckpointItStillCovers) {
  const std::string uncut = train(tiny("sddpg", 6), fresh_dir("short_uncut"));
  const fs::path dir = fresh_dir("short");
  train(tiny("sddpg", 6), dir);
  const std::string csv = file_text(dir / "episodes.csv");
  size_t end = 0;
  for (int line = 0; line < 4; ++line) end = csv.find('\n', end) + 1;  // the header and 3 rows
  base::write_file_atomic((dir / "episodes.csv").string(), csv.substr(0, end));
  // Checkpoints 6 and 4 need rows the file lost; checkpoint 2 restores, and episodes 3..6 run again.
  EXPECT_EQ(train(tiny("sddpg", 6), dir, /*resume=*/true), uncut);
}

TEST(Trainer, AnEditedEpisodesCsvIsRefusedAndTheFolderLeftAsItWas) {
  const fs::path dir = fresh_dir("edited");
  train(tiny("sddpg", 4), dir);
  std::string csv = file_text(dir / "episodes.csv");
  const size_t row1 = csv.find('\n') + 1;
  csv.replace(csv.find(',', row1) + 1, 1, "9");  // episode 1's return, changed by hand
  base::write_file_atomic((dir / "episodes.csv").string(), csv);
  const std::string newest = file_text(dir / "checkpoints" / "episode-0000004.ckpt");
  EXPECT_THAT([&] { Trainer(tiny("sddpg", 4), dir.string(), Trainer::Start::resume); },
              testing::ThrowsMessage<std::runtime_error>(testing::AllOf(
                  testing::HasSubstr("none of its 2 checkpoints restores"),
                  testing::HasSubstr("episodes.csv's first 4 rows are not the ones it recorded"))));
  EXPECT_EQ(file_text(dir / "episodes.csv"), csv);
  EXPECT_EQ(file_text(dir / "checkpoints" / "episode-0000004.ckpt"), newest);
}

TEST(Trainer, ACheckpointOfAnotherRunIsSkippedForTheRunsOwn) {
  const std::string uncut = train(tiny("sddpg", 4), fresh_dir("foreign_uncut"));
  const fs::path dir = fresh_dir("foreign");
  train(tiny("sddpg", 4), dir);
  RunConfig other = tiny("sddpg", 4);
  other.train.seed = 6;
  const fs::path other_dir = fresh_dir("foreign_other");
  train(other, other_dir);
  fs::copy_file(other_dir / "checkpoints" / "episode-0000004.ckpt", dir / "checkpoints" / "episode-0000004.ckpt",
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(train(tiny("sddpg", 4), dir, /*resume=*/true), uncut);
}

TEST(Trainer, ResumeRefusesADifferentConfigNamingTheSettingWithBothValues) {
  const fs::path dir = fresh_dir("mismatch");
  const std::string before = train(tiny("sddpg", 2), dir);
  RunConfig other = tiny("sddpg", 2);
  const double recorded_lr = other.agent.actor_lr;
  other.agent.actor_lr = 1e-3;
  EXPECT_THAT([&] { Trainer(other, dir.string(), Trainer::Start::resume); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(
                  "its config.json has agent.actor_lr " + nlohmann::json(recorded_lr).dump() +
                  " and this run's settings " + nlohmann::json(1e-3).dump())));
  EXPECT_EQ(deterministic_columns(dir), before);
}

// A run folder is never replaced by accident: a fresh start into a finished or an interrupted
// run's folder is refused, naming what it holds, and every file stays as it was; --overwrite
// starts over on purpose and ends as a run into an empty folder.
std::map<std::string, std::string> folder_bytes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != base::FolderLock::kFileName) {
      std::ifstream in(entry.path(), std::ios::binary);
      out[fs::relative(entry.path(), dir).string()] = std::string(std::istreambuf_iterator<char>(in), {});
    }
  return out;
}

TEST(Trainer, AFreshStartIntoAFinishedRunIsRefusedAndTouchesNothing) {
  const fs::path dir = fresh_dir("finished");
  train(tiny("td3", 4), dir);
  const auto before = folder_bytes(dir);
  EXPECT_THAT([&] { Trainer(tiny("ddpg", 2), dir.string(), Trainer::Start::fresh); },
              testing::ThrowsMessage<std::runtime_error>(testing::AllOf(
                  testing::HasSubstr(dir.string() + " holds a finished run of 4 episodes"),
                  testing::HasSubstr("--resume"), testing::HasSubstr("--overwrite"))));
  EXPECT_TRUE(folder_bytes(dir) == before) << "a refused start changed a file of the run";
}

TEST(Trainer, AFreshStartIntoAnInterruptedRunIsRefusedAndTouchesNothing) {
  const fs::path dir = fresh_dir("interrupted");
  train(tiny("td3", 4), dir);
  fs::remove(dir / "model.safetensors");  // as if killed before the end
  fs::remove(dir / "checkpoints" / "episode-0000004.ckpt");
  const auto before = folder_bytes(dir);
  EXPECT_THAT([&] { Trainer(tiny("td3", 4), dir.string(), Trainer::Start::fresh); },
              testing::ThrowsMessage<std::runtime_error>(
                  testing::HasSubstr(dir.string() + " holds an interrupted run: 4 episodes, checkpoints up to episode 2")));
  EXPECT_TRUE(folder_bytes(dir) == before) << "a refused start changed a file of the run";
}

TEST(Trainer, OverwriteStartsOverAsIntoAnEmptyFolder) {
  const std::string alone = train(tiny("ddpg", 2), fresh_dir("overwrite_alone"));
  const fs::path dir = fresh_dir("overwrite");
  train(tiny("td3", 4), dir);
  Trainer(tiny("ddpg", 2), dir.string(), Trainer::Start::overwrite).run();
  EXPECT_EQ(deterministic_columns(dir), alone);
  EXPECT_FALSE(fs::exists(dir / "checkpoints" / "episode-0000004.ckpt"));  // the old run's
}

// A run of a build before a setting existed recorded no key for it; resumed by this build, the
// absent key takes its recipe's default, as config.json's do, and the run goes on bit for bit.
TEST(Trainer, ResumesARunWhoseRecordedConfigLacksANewerKey) {
  const std::string uncut = train(tiny("sddpg", 4), fresh_dir("older_uncut"));
  const fs::path dir = fresh_dir("older");
  train(tiny("sddpg", 4), dir);
  fs::remove(dir / "checkpoints" / "episode-0000004.ckpt");  // as if killed after episode 4's row
  const std::string path = (dir / "checkpoints" / "episode-0000002.ckpt").string();
  core::TensorFile file = core::read_safetensors(path);
  nlohmann::json recorded = nlohmann::json::parse(file.meta("config"));
  ASSERT_EQ(recorded["agent"].erase("actor_memory"), 1u);
  file.metadata["config"] = recorded.dump();
  core::write_safetensors_atomic(path, file);
  std::ofstream(dir / "config.json") << recorded.dump(2) << "\n";
  EXPECT_EQ(train(tiny("sddpg", 4), dir, /*resume=*/true), uncut);
}

TEST(Trainer, RecordsTheBuildLevelInTheRunDirectoryAndCheckpoints) {
  const fs::path dir = fresh_dir("level");
  train(tiny("sddpg", 2), dir);
  std::ifstream in(dir / "build.json");
  const nlohmann::json build = nlohmann::json::parse(in);
  EXPECT_EQ(build.at("isa_level"), core::isa_level());
  EXPECT_EQ(build.at("source_revision"), source_revision());
  EXPECT_EQ(core::read_safetensors((dir / "checkpoints" / "episode-0000002.ckpt").string()).meta("isa_level"),
            core::isa_level());
}

// Another level's checkpoint is intact, so it is not skipped like a damaged one (that would start
// afresh and cut episodes.csv): the resume stops, naming both levels, and nothing is lost.
TEST(Trainer, ResumeRefusesACheckpointOfAnotherLevel) {
  const fs::path dir = fresh_dir("other_level");
  const std::string before = train(tiny("sddpg", 4), dir);
  for (const char* name : {"episode-0000002.ckpt", "episode-0000004.ckpt"}) {
    const std::string path = (dir / "checkpoints" / name).string();
    core::TensorFile file = core::read_safetensors(path);
    file.metadata["isa_level"] = "x86-64-v1-other";
    core::write_safetensors_atomic(path, file);
  }
  RunConfig longer = tiny("sddpg", 4);
  EXPECT_THAT([&] { Trainer(longer, dir.string(), Trainer::Start::resume); },
              testing::ThrowsMessage<std::runtime_error>(testing::AllOf(
                  testing::HasSubstr("instruction-set level x86-64-v1-other"), testing::HasSubstr(core::isa_level()))));
  EXPECT_EQ(deterministic_columns(dir), before);
}

TEST(Trainer, DivergenceStopsWithTheEpisodeAndKeepsTheCheckpoint) {
  const fs::path dir = fresh_dir("nan");
  RunConfig c = tiny("sddpg", 30);
  c.agent.critic_lr = 1e30;
  c.agent.actor_lr = 1e30;
  c.agent.learning_starts = 100;  // no update, so no divergence, before the episode-2 checkpoint
  try {
    Trainer(c, dir.string(), Trainer::Start::fresh).run();
    FAIL() << "expected divergence";
  } catch (const TrainingDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("episode"), std::string::npos) << e.what();
  }
  int checkpoints = 0;
  for (const auto& entry : fs::directory_iterator(dir / "checkpoints")) {
    EXPECT_NO_THROW(core::read_safetensors(entry.path().string())) << entry.path();
    ++checkpoints;
  }
  EXPECT_GE(checkpoints, 1);
  EXPECT_FALSE(fs::exists(dir / "model.safetensors"));
}

RunConfig with_memory(RunConfig c) {
  c.agent.actor_memory = "previous_action";
  return c;
}

std::vector<int> episode_steps(const fs::path& dir) {
  std::ifstream in(dir / "episodes.csv");
  std::string line;
  std::getline(in, line);
  std::vector<int> steps;
  while (std::getline(in, line)) steps.push_back(EpisodeRecord::from_csv_row(line).steps);
  return steps;
}

// The replay buffer holds what the agent saw: each row's observation followed by the action the
// policy sent at the step before, zeros at an episode's first step; its next row carries the
// action of the row itself.
TEST(Trainer, WithMemoryTheAgentSeesTheActionOfTheStepBeforeAndZerosAtAnEpisodesStart) {
  RunConfig c = with_memory(tiny("sddpg", 4));
  c.agent.n_step = 1;  // one-step rows: a row's next observation is the following step's
  const fs::path dir = fresh_dir("memory_rows");
  train(c, dir);
  ReplayBuffer buffer(c.agent.replay_capacity, actor_input_width("previous_action"), envs::kActionSize);
  buffer.load_state(core::read_safetensors((dir / "checkpoints" / "episode-0000004.ckpt").string()), "replay.");
  const ReplayBuffer::Contents rows = buffer.contents();
  const int width = envs::kObservationSize + envs::kActionSize, act = envs::kActionSize;
  const auto memory = [&](const std::vector<float>& block, int64_t row, int i) {
    return block[row * width + envs::kObservationSize + i];
  };
  int64_t row = 0;
  bool some_memory_nonzero = false;
  for (int steps : episode_steps(dir)) {
    for (int t = 0; t < steps; ++t, ++row) {
      ASSERT_LT(row, rows.size);
      for (int i = 0; i < act; ++i) {
        const float previous = t == 0 ? 0.0f : rows.actions[(row - 1) * act + i];
        EXPECT_EQ(memory(rows.observations, row, i), previous) << "row " << row << " step " << t;
        EXPECT_EQ(memory(rows.next_observations, row, i), rows.actions[row * act + i]) << "row " << row;
        some_memory_nonzero |= memory(rows.observations, row, i) != 0.0f;
      }
    }
  }
  EXPECT_EQ(row, rows.size);
  EXPECT_TRUE(some_memory_nonzero);
  // The saved actor reads the observation and the previous action, and its file says so.
  const LoadedModel model = load_model((dir / "model.safetensors").string());
  EXPECT_EQ(model.info.actor_memory, "previous_action");
  EXPECT_EQ(model.network->spec().inputs.at(0).second, width);
}

// A 6-episode run of `config` into `dir`, its checkpoints of episodes 4 and 6 removed, then resumed
// (from episode 2's): what the resumed run's episodes say.
std::string resumed_from_episode_2(const RunConfig& config, const fs::path& dir) {
  train(config, dir);
  fs::remove(dir / "checkpoints" / "episode-0000006.ckpt");
  fs::remove(dir / "checkpoints" / "episode-0000004.ckpt");
  return train(config, dir, /*resume=*/true);
}

TEST(Trainer, WithMemoryResumeFromAMidRunCheckpointIsExact) {
  for (const char* algo : {"sddpg", "td3"}) {
    const std::string uncut = train(with_memory(tiny(algo, 6)), fresh_dir(std::string("memory_uncut_") + algo));
    EXPECT_EQ(resumed_from_episode_2(with_memory(tiny(algo, 6)), fresh_dir(std::string("memory_cut_") + algo)), uncut)
        << algo;
    EXPECT_NE(uncut, train(tiny(algo, 6), fresh_dir(std::string("memoryless_") + algo))) << algo;
  }
}

// n-step returns change what is learned from the same flights and resume as exactly as one-step.
TEST(Trainer, WithNStepReturnsResumeFromAMidRunCheckpointIsExact) {
  auto n_step = [](RunConfig c, int n = 3) {
    c.agent.n_step = n;
    return c;
  };
  const std::string uncut = train(n_step(tiny("sddpg", 6)), fresh_dir("n_step_uncut"));
  EXPECT_EQ(resumed_from_episode_2(n_step(tiny("sddpg", 6)), fresh_dir("n_step_cut")), uncut);
  EXPECT_NE(uncut, train(n_step(tiny("sddpg", 6), 1), fresh_dir("one_step")));
}

// A recurrent actor's state travels with the rows (the replay's episode starts, its histories) and
// through the checkpoint: a resumed run is the uncut one, and its model carries the state.
TEST(Trainer, ARecurrentActorResumesExactlyAndItsModelHasTheState) {
  RunConfig recurrent = tiny("sddpg", 6);
  recurrent.agent.actor_recurrent_width = 4;
  recurrent.agent.actor_sequence_length = 3;
  const std::string uncut = train(recurrent, fresh_dir("recurrent_uncut"));
  const fs::path dir = fresh_dir("recurrent_cut");
  EXPECT_EQ(resumed_from_episode_2(recurrent, dir), uncut);
  EXPECT_NE(uncut, train(tiny("sddpg", 6), fresh_dir("not_recurrent")));
  EXPECT_EQ(load_model((dir / "model.safetensors").string()).network->spec().state_width(), 4);
}

// A validator that scores a policy by its first output at one fixed observation (deterministic
// in the network's bits), and remembers what it scored.
struct FirstOutputValidator {
  std::vector<double> scores;
  Trainer::Validator fn() {
    return [this](Policy& policy, const TrainSettings&, const envs::EnvConfig&) {
      envs::Observation o{};
      o[envs::kGoalDistance] = 0.5f;
      policy.reset();
      const double score = (policy.act(o)[0] + 1.0) / 2.0;
      scores.push_back(score);
      return ValidationScore{score, 1.0 - score, 0.0};
    };
  }
};

RunConfig validated(RunConfig c, int every) {
  c.train.validate_every = every;
  return c;
}

TEST(Trainer, ValidatesEveryKEpisodesAndKeepsTheBestSavedActor) {
  const fs::path dir = fresh_dir("validated");
  FirstOutputValidator v;
  Trainer(validated(tiny("td3", 6), 2), dir.string(), Trainer::Start::fresh, v.fn()).run();
  const std::vector<RunDirectory::Validation> rows = RunDirectory(dir.string()).validations();
  ASSERT_EQ(rows.size(), 3u);
  ASSERT_EQ(v.scores.size(), 3u);
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].episode, 2 * static_cast<int>(i + 1));
    EXPECT_EQ(rows[i].success, v.scores[i]);
  }
  // best.safetensors scores what the best row did; the last model what the last row did.
  const size_t best = static_cast<size_t>(std::max_element(v.scores.begin(), v.scores.end()) - v.scores.begin());
  auto best_policy = load_model_policy((dir / "best.safetensors").string());
  auto last_policy = load_model_policy((dir / "model.safetensors").string());
  FirstOutputValidator again;
  again.fn()(*best_policy, {}, {});
  again.fn()(*last_policy, {}, {});
  EXPECT_EQ(again.scores[0], v.scores[best]);
  EXPECT_EQ(again.scores[1], v.scores.back());
}

TEST(Trainer, AResumedValidatedRunEndsWithTheUncutRunsValidationsAndBestModel) {
  FirstOutputValidator uncut_v, cut_v, resumed_v;
  const fs::path uncut = fresh_dir("validated_uncut"), cut = fresh_dir("validated_cut");
  Trainer(validated(tiny("sddpg", 6), 2), uncut.string(), Trainer::Start::fresh, uncut_v.fn()).run();
  Trainer(validated(tiny("sddpg", 6), 2), cut.string(), Trainer::Start::fresh, cut_v.fn()).run();
  // As if killed after episode 5: the checkpoints of 6 and 4 never written, the row of 5 written.
  fs::remove(cut / "checkpoints" / "episode-0000006.ckpt");
  fs::remove(cut / "checkpoints" / "episode-0000004.ckpt");
  fs::remove(cut / "model.safetensors");
  Trainer(validated(tiny("sddpg", 6), 2), cut.string(), Trainer::Start::resume, resumed_v.fn()).run();
  EXPECT_EQ(resumed_v.scores.size(), 2u);  // episodes 4 and 6 again
  const auto bytes = [](const fs::path& p) { return base::read_file_bytes(p.string()); };
  EXPECT_EQ(bytes(cut / "validation.csv"), bytes(uncut / "validation.csv"));
  EXPECT_EQ(bytes(cut / "best.safetensors"), bytes(uncut / "best.safetensors"));
  EXPECT_EQ(deterministic_columns(cut), deterministic_columns(uncut));
}

TEST(Trainer, ValidationNeedsAValidatorAndASeedOfItsOwn) {
  EXPECT_THAT([&] { Trainer(validated(tiny("sddpg", 2), 1), fresh_dir("no_validator").string(), Trainer::Start::fresh); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("train.validate_every is 1")));
  for (const uint64_t seed : {1000u, 777u}) {
    RunConfig c = validated(tiny("sddpg", 2), 1);
    c.train.validation_seed = seed;
    EXPECT_THAT([&] { c.validate(); }, testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(
                                           "train.validation_seed must be neither the evaluation protocol's seed 1000")));
  }
}

}  // namespace
}  // namespace sdnav::nets
