// The run folder (nets/training/run_directory.h): episodes.csv written and read back through one column
// table (nets/training/episode_record.h), layout 1 read from its fixture, checkpoints kept and pruned. The
// resume itself is exercised through the trainer (trainer_test.cpp, train_kill_resume_test.cpp).
#include "nets/training/run_directory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/base/files.h"

namespace sdnav::nets {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_run_dir_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

EpisodeRecord record(int episode) {
  EpisodeRecord r;
  r.episode = episode;
  r.episode_return = -12.5 * episode;
  r.return_terms.step = -1.0 * episode;
  r.steps = 10 + episode;
  r.outcome = episode % 2 ? envs::Outcome::collision : envs::Outcome::success;
  r.final_distance = 0.1;
  r.epsilon = 0.7;
  r.critic_loss = 0.30000000000000004;
  r.wall_seconds = 1.25;
  return r;
}

TEST(RunDirectory, EpisodesAreWrittenAndReadBackByOneType) {
  const RunDirectory run(fresh_dir("episodes").string());
  run.create();
  EXPECT_EQ(run.episode_rows(), 0);
  run.start_episodes();
  for (int e = 1; e <= 3; ++e) run.append_episode(record(e));
  EXPECT_EQ(run.episode_rows(), 3);
  const std::vector<EpisodeRecord> back = run.episodes();
  ASSERT_EQ(back.size(), 3u);
  for (int e = 1; e <= 3; ++e) EXPECT_EQ(back[e - 1].csv_row(), record(e).csv_row()) << e;
  EXPECT_EQ(back[1].return_terms.step, -2.0);
}

// Every column of the table goes out and comes back: the return's terms each to their own member.
TEST(RunDirectory, EveryColumnOfTheTableIsWrittenAndReadBack) {
  EpisodeRecord r = record(4);
  double value = 0.125;
  for (const auto& [name, term] : envs::kRewardTerms) r.return_terms.*term = (value *= -3);
  const RunDirectory run(fresh_dir("columns").string());
  run.create();
  run.start_episodes();
  run.append_episode(r);
  const EpisodeRecord back = run.episodes().at(0);
  EXPECT_EQ(back.csv_row(), r.csv_row());
  for (const auto& [name, term] : envs::kRewardTerms) EXPECT_EQ(back.return_terms.*term, r.return_terms.*term) << name;
  std::string header;
  for (const EpisodeColumn& column : episode_columns()) header += (header.empty() ? "" : ",") + column.name;
  EXPECT_EQ(base::read_file_bytes(run.episodes_path()), header + "\n" + r.csv_row() + "\n");
  EXPECT_EQ(episode_columns().size(), 9 + envs::kRewardTerms.size());
}

// Layout 1, the file of runs trained before the return was split into terms (a fixture of it).
TEST(RunDirectory, AnEpisodesCsvOfLayout1IsReadWithItsTermsZero) {
  const fs::path dir = fresh_dir("older");
  fs::create_directories(dir);
  fs::copy_file(fs::path(SDNAV_TEST_DATA_DIR) / "runs" / "episodes-layout1.csv", dir / "episodes.csv");
  const std::vector<EpisodeRecord> back = RunDirectory(dir.string()).episodes();
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].episode_return, -5.5);
  EXPECT_EQ(back[0].outcome, envs::Outcome::stray);
  EXPECT_EQ(back[1].steps, 31);
  EXPECT_EQ(back[1].actor_loss, -2.25);
  EXPECT_EQ(back[1].wall_seconds, 1.75);
  for (const auto& [name, term] : envs::kRewardTerms) EXPECT_EQ(back[1].return_terms.*term, 0.0) << name;
}

TEST(RunDirectory, ABadRowIsNamedByFileAndLine) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  const std::string csv = (dir / "episodes.csv").string();
  base::write_file_atomic(csv, EpisodeRecord::csv_header() + "\n" + record(1).csv_row() + "\n\n" + "2,abc" + "\n");
  EXPECT_THAT([&] { RunDirectory(dir.string()).episodes(); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(csv + " line 4: the row has 2 fields")));
  base::write_file_atomic(csv, "episode,steps\n1,2\n");
  EXPECT_THAT([&] { RunDirectory(dir.string()).episodes(); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("line 1: no 'return' column in the header")));
  EXPECT_THAT([] { EpisodeRecord::from_csv_row("1,2,3"); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("fields, not")));
}

TEST(RunDirectory, KeepsTheNewestCheckpointsWithTheFoldersOwnEntries) {
  const RunDirectory run(fresh_dir("checkpoints").string());
  run.create();
  run.start_episodes();
  for (int e = 1; e <= 3; ++e) {
    run.append_episode(record(e));
    core::TensorFile state;
    state.metadata["mine"] = std::to_string(e);
    run.write_checkpoint(state, e, 2);
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(run.checkpoint_dir())) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"episode-0000002.ckpt", "episode-0000003.ckpt"}));
  const core::TensorFile newest = core::read_safetensors(run.checkpoint_dir() + "/episode-0000003.ckpt");
  EXPECT_EQ(newest.meta("mine"), "3");
  EXPECT_EQ(newest.meta("format"), "sdnav-checkpoint");
  EXPECT_EQ(newest.meta("episodes_done"), "3");
  EXPECT_EQ(newest.meta("episodes_csv").rfind("fnv1a64:", 0), 0u);

  // Resuming from it cuts nothing (the file is as the checkpoint recorded it) and hands back the rows.
  int restored = 0;
  const auto resumed = run.resume([&](const core::TensorFile& file) { restored = std::stoi(file.meta("mine")); });
  ASSERT_TRUE(resumed);
  EXPECT_EQ(restored, 3);
  EXPECT_EQ(resumed->episodes, 3);
  ASSERT_EQ(resumed->records.size(), 3u);
  EXPECT_EQ(resumed->records[2].csv_row(), record(3).csv_row());
}

// The early version-1 checkpoints without the level or episodes.csv's checksum are refused by name,
// and the folder is left as it was.
TEST(RunDirectory, ACheckpointOfAnEarlyBuildIsRefusedNamingTheEntryItLacks) {
  for (const char* key : {"isa_level", "episodes_csv"}) {
    const RunDirectory run(fresh_dir(std::string("early_") + key).string());
    run.create();
    run.start_episodes();
    run.append_episode(record(1));
    run.write_checkpoint(core::TensorFile{}, 1, 2);
    const std::string path = run.checkpoint_path(1);
    core::TensorFile file = core::read_safetensors(path);
    file.metadata.erase(key);
    core::write_safetensors_atomic(path, file);
    const std::string episodes = base::read_file_bytes(run.episodes_path());
    EXPECT_THAT([&] { run.resume([](const core::TensorFile&) { FAIL() << "nothing to restore"; }); },
                testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(
                    std::string("no '") + key + "' entry: a checkpoint of an early version-1 build")))
        << key;
    EXPECT_EQ(base::read_file_bytes(run.episodes_path()), episodes) << key;
  }
}

TEST(RunDirectory, ResumeWithoutCheckpointsIsAFreshStart) {
  const RunDirectory run(fresh_dir("none").string());
  run.create();
  EXPECT_FALSE(run.resume([](const core::TensorFile&) { FAIL() << "nothing to restore"; }));
}

}  // namespace
}  // namespace sdnav::nets
