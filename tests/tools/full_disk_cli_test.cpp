// A full disk and a read-only folder under `sdnav train`, `eval`, `figures` and `reproduce`: one
// line naming the file, a non-zero exit, the last good checkpoint / result left loadable, and a
// resume after space is freed that ends bit for bit like a run that never stopped. The test mounts
// its own small tmpfs (root only; skipped, saying so, where mounting is not allowed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/base/files.h"
#include "core/safetensors.h"
#include "nets/training/run_directory.h"
#include "tests/nets/episodes_csv.h"
#include "tests/tools/cli_run.h"
#include "tests/tools/tmpfs.h"
#include "tools/eval/missions.h"

namespace sdnav {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliRun;
using testing_cli::run_sdnav;
using testing_cli::slurp;
using testing_cli::Tmpfs;

class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a tmpfs";
    fs::remove_all(work_);
    fs::create_directories(work_);
    disk_ = std::make_unique<Tmpfs>(work_ / "disk");
    if (!disk_->mount(8192)) GTEST_SKIP() << "mount -t tmpfs is not allowed here";
    for (const auto& [path, keep] : {std::pair{config_, 1}, std::pair{keep_all_config_, 2}})
      std::ofstream(path) << R"({"env": {"max_steps": 40},
        "agent": {"sddpg_actor": {"global_hidden": [16, 16]}, "critic_hidden": [16, 16], "batch_size": 16, "learning_starts": 16},
        "train": {"episodes": 6, "seed": 5, "checkpoint_every": 3, "keep_checkpoints": )"
                          << keep << "}}";
  }
  void TearDown() override {
    disk_.reset();
    fs::remove_all(work_);
  }
  CliRun train(const fs::path& out, bool resume = false, bool keep_all = false) const {
    std::vector<std::string> args = {"train", "--config", (keep_all ? keep_all_config_ : config_).string(),
                                     "--out", out.string(), "--quiet"};
    if (resume) args.push_back("--resume");
    return run_sdnav(args);
  }
  static void expect_one_line_naming(const CliRun& r, const std::string& what, const std::string& file) {
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  }

  const fs::path work_ = fs::temp_directory_path() / ("sdnav_full_disk_" + std::to_string(::getpid()));
  const fs::path config_ = work_ / "tiny.json";                    // keeps the newest checkpoint
  const fs::path keep_all_config_ = work_ / "tiny_keep_all.json";  // the same run, keeping both
  std::unique_ptr<Tmpfs> disk_;
};

TEST_F(FullDisk, TrainingStopsNamingTheFileAndResumesExactlyOnceSpaceIsFreed) {
  const fs::path uncut_run = work_ / "uncut";
  ASSERT_EQ(train(uncut_run, /*resume=*/false, /*keep_all=*/true).status, 0);
  const std::string uncut = nets::testing_support::episodes_without_wall_seconds(uncut_run / "episodes.csv");
  const fs::path run = disk_->path() / "run";
  // A checkpoint is written beside the one before it, then that one is deleted. Sized for the
  // small files (each in 4 KiB pages, 8 KiB to spare), the checkpoint after episode 6 and half the
  // one after episode 3, the disk takes the first checkpoint and not the second beside it.
  const auto kib_pages = [](std::uintmax_t bytes) { return (bytes + 4095) / 4096 * 4; };
  std::uintmax_t small_kib = 8;
  for (const char* name : {"build.json", "config.json", "episodes.csv"}) small_kib += kib_pages(fs::file_size(uncut_run / name));
  const auto c = [&](int episode) { return fs::file_size(nets::RunDirectory(uncut_run.string()).checkpoint_path(episode)); };
  ASSERT_GT(c(3) / 2, 2 * 8 * 1024u) << "half a checkpoint must be more than the spare room";
  disk_->remount("size=" + std::to_string(small_kib + (c(6) + c(3) / 2) / 1024) + "k");
  const CliRun full = train(run);
  expect_one_line_naming(full, "No space left on device", run.string());
  // The newest checkpoint on the disk is whole, and episodes.csv holds whole rows only.
  std::vector<fs::path> left;
  for (const auto& e : fs::directory_iterator(run / "checkpoints")) left.push_back(e.path());
  ASSERT_EQ(left.size(), 1u) << full.err;
  EXPECT_NO_THROW(core::read_safetensors(left[0].string()));
  EXPECT_EQ(slurp(run / "episodes.csv").back(), '\n');

  disk_->remount("size=8192k");
  const CliRun resumed = train(run, /*resume=*/true);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(nets::testing_support::episodes_without_wall_seconds(run / "episodes.csv"), uncut);
}

TEST_F(FullDisk, EvalFiguresAndReproduceStopNamingTheFileAndKeepEarlierResults) {
  const fs::path result = disk_->path() / "result.json";
  const std::vector<std::string> eval = {"eval", "--policy", "straight", "--scenes", "1", "--missions", "3", "--quiet", "--out", result.string()};
  ASSERT_EQ(run_sdnav(eval).status, 0);
  const std::string earlier = slurp(result);
  // A folder of runs for the figures: one short training run.
  ASSERT_EQ(train(work_ / "runs" / "runs" / "sddpg" / "seed_0").status, 0);
  disk_->fill();

  expect_one_line_naming(run_sdnav(eval), "No space left on device", result.string());
  EXPECT_EQ(slurp(result), earlier);
  expect_one_line_naming(run_sdnav({"eval", "--policy", "straight", "--scenes", "1", "--missions", "1", "--quiet",
                                    "--trajectories", (disk_->path() / "flights").string()}),
                         "No space left on device", "scene.json");
  expect_one_line_naming(run_sdnav({"figures", "--runs", (work_ / "runs").string(), "--out", (disk_->path() / "figs").string()}),
                         "No space left on device", (disk_->path() / "figs").string());
  const CliRun reproduce = run_sdnav({"reproduce", "--budget", "tiny", "--jobs", "1", "--quiet", "--out", (disk_->path() / "rep").string()});
  EXPECT_NE(reproduce.status, 0);
  EXPECT_EQ(reproduce.err_lines(), 1) << reproduce.err;
  EXPECT_NE(reproduce.err.find(disk_->path().string()), std::string::npos) << reproduce.err;
  EXPECT_NE(reproduce.err.find("No space left on device"), std::string::npos) << reproduce.err;
  disk_->unfill();
  EXPECT_EQ(tools::read_eval_json(result.string()).rows.size(), 3u);
}

TEST_F(FullDisk, AReadOnlyFolderIsRefusedInOneLineAndNothingThereChanges) {
  const fs::path result = disk_->path() / "result.json";
  const std::vector<std::string> eval = {"eval", "--policy", "straight", "--scenes", "1", "--missions", "2", "--quiet", "--out", result.string()};
  ASSERT_EQ(run_sdnav(eval).status, 0);
  ASSERT_EQ(train(disk_->path() / "run").status, 0);
  const std::string earlier = slurp(result), episodes = slurp(disk_->path() / "run" / "episodes.csv");
  disk_->remount("ro");
  expect_one_line_naming(run_sdnav(eval), "Read-only file system", result.string());
  expect_one_line_naming(train(disk_->path() / "run", /*resume=*/true), "Read-only file system",
                         (disk_->path() / "run").string());
  expect_one_line_naming(train(disk_->path() / "new_run"), "Read-only file system", (disk_->path() / "new_run").string());
  expect_one_line_naming(run_sdnav({"figures", "--runs", disk_->path().string(), "--out", (disk_->path() / "figs").string()}),
                         "Read-only file system", (disk_->path() / "figs").string());
  expect_one_line_naming(run_sdnav({"reproduce", "--budget", "tiny", "--quiet", "--out", (disk_->path() / "rep").string()}),
                         "Read-only file system", (disk_->path() / "rep").string());
  EXPECT_EQ(slurp(result), earlier);
  EXPECT_EQ(slurp(disk_->path() / "run" / "episodes.csv"), episodes);
  disk_->remount("rw");
}

}  // namespace
}  // namespace sdnav
