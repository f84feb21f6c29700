// Many runs at once, through the CLI: a second `sdnav train` (or `--resume`, or `reproduce`) into a
// folder that another process writes is refused at once in one line naming the folder and its
// owner, and the first run ends as if alone; readers (eval, figures) work while a run is in
// progress. Progress in a log file is whole lines; on a terminal it stays one updating line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/base/folder_lock.h"
#include "core/base/progress_line.h"
#include "nets/training/run_directory.h"
#include "tests/nets/episodes_csv.h"
#include "tests/tools/cli_run.h"
#include "tests/tools/stepped_child.h"

namespace sdnav {
namespace {

namespace fs = std::filesystem;
using nets::testing_support::run_folder_without_wall_time;
using testing_cli::CliRun;
using testing_cli::run_sdnav;
using testing_cli::slurp;
using testing_cli::start_sdnav;
using testing_cli::SteppedChild;
using testing_cli::wait_exit;

class RunFolderOwner : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(work_);
    fs::create_directories(work_);
    std::ofstream(config_) << R"({"env": {"max_steps": 60},
      "agent": {"sddpg_actor": {"global_hidden": [16, 16]}, "critic_hidden": [16, 16], "batch_size": 16, "learning_starts": 16},
      "train": {"episodes": 12, "seed": 3, "checkpoint_every": 4}})";
  }
  void TearDown() override { fs::remove_all(work_); }

  std::vector<std::string> train_args(const fs::path& out) const {
    return {"train", "--config", config_.string(), "--out", out.string(), "--quiet"};
  }
  // Whether `folder` has an owner record (its writer holds it) and, for a run folder, `rows` episodes.
  static bool owned(const fs::path& folder, int rows = 0) {
    const fs::path record = folder / base::FolderLock::kFileName;
    return fs::exists(record) && fs::file_size(record) > 0 && nets::RunDirectory(folder.string()).episode_rows() >= rows;
  }
  static void expect_refusal_naming_owner(const CliRun& r, const fs::path& folder, pid_t owner) {
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    EXPECT_NE(r.err.find("sdnav: error: " + folder.string() + " is in use by sdnav "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string("on host ") + host + ", pid " + std::to_string(owner) + ", since 20"),
              std::string::npos)
        << r.err;
  }

  const fs::path work_ = fs::temp_directory_path() / ("sdnav_owner_" + std::to_string(::getpid()));
  const fs::path config_ = work_ / "tiny.json";
};

TEST_F(RunFolderOwner, ASecondWriterIsRefusedInOneLineAndTheFirstEndsAsIfAlone) {
  ASSERT_EQ(run_sdnav(train_args(work_ / "alone")).status, 0);
  // The shared folder sits where `sdnav figures --runs` looks for a run.
  const fs::path shared = work_ / "study" / "runs" / "sddpg" / "seed_0";
  // The first is held still with its folder and 2 episodes written, for as long as the test needs.
  SteppedChild first(SDNAV_BINARY, train_args(shared), work_ / "first.log");
  ASSERT_TRUE(first.run_until([&] { return owned(shared, /*rows=*/2); })) << slurp(work_ / "first.log");
  const std::string episodes_then = slurp(shared / "episodes.csv");

  expect_refusal_naming_owner(run_sdnav(train_args(shared)), shared, first.pid());
  std::vector<std::string> resume = train_args(shared);
  resume.push_back("--resume");
  expect_refusal_naming_owner(run_sdnav(resume), shared, first.pid());
  EXPECT_EQ(slurp(shared / "episodes.csv"), episodes_then);  // the refused ones touched nothing

  // Readers take no lock.
  const CliRun eval = run_sdnav({"eval", "--config", (shared / "config.json").string(), "--policy", "straight", "--scenes",
                                 "1", "--missions", "1", "--quiet"});
  EXPECT_EQ(eval.status, 0) << eval.err;
  const CliRun figures = run_sdnav({"figures", "--runs", (work_ / "study").string(), "--out", (work_ / "figures").string()});
  EXPECT_EQ(figures.status, 0) << figures.err;
  EXPECT_TRUE(fs::exists(work_ / "figures" / "figures" / "fig5_convergence.png")) << figures.err;

  ASSERT_EQ(first.finish(), 0) << slurp(work_ / "first.log");
  EXPECT_EQ(run_folder_without_wall_time(shared), run_folder_without_wall_time(work_ / "alone"));
  EXPECT_EQ(slurp(shared / base::FolderLock::kFileName), "");  // released: the next writer is welcome
  EXPECT_EQ(run_sdnav(resume).status, 0);
}

TEST_F(RunFolderOwner, ASecondReproduceIntoTheSameFolderIsRefused) {
  const fs::path out = work_ / "reproduce";
  // Held still (reproduce and any child it started) once it owns its folder.
  SteppedChild first(SDNAV_BINARY, {"reproduce", "--budget", "tiny", "--jobs", "1", "--quiet", "--out", out.string()},
                     work_ / "first.log");
  ASSERT_TRUE(first.run_until([&] { return owned(out); })) << slurp(work_ / "first.log");
  expect_refusal_naming_owner(run_sdnav({"reproduce", "--budget", "tiny", "--quiet", "--out", out.string()}), out,
                              first.pid());
  first.finish(SIGKILL);
}

// Every file of the run under `folder` with its bytes: what a refused command must leave as it
// was. Neither the lock file (the folder's owner record) nor a killed writer's half-written
// temporary (`<file>.tmp.<pid>.<n>`) is the run's: the next process that takes the lock clears
// both, refused or not.
std::map<std::string, std::string> folder_bytes(const fs::path& folder) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name != base::FolderLock::kFileName && name.find(".tmp.") == std::string::npos)
      out[fs::relative(entry.path(), folder).string()] = slurp(entry.path());
  }
  return out;
}

// The files whose bytes differ between two folder_bytes listings (or exist in one only).
std::vector<std::string> changed_files(const std::map<std::string, std::string>& before,
                                       const std::map<std::string, std::string>& after) {
  std::vector<std::string> changed;
  for (const auto& [name, bytes] : before)
    if (!after.contains(name) || after.at(name) != bytes) changed.push_back(name);
  for (const auto& [name, bytes] : after)
    if (!before.contains(name)) changed.push_back(name);
  return changed;
}

TEST_F(RunFolderOwner, APlainTrainIntoAFinishedRunIsRefusedInOneLineAndTouchesNothing) {
  const fs::path run = work_ / "finished";
  ASSERT_EQ(run_sdnav(train_args(run)).status, 0);
  const auto before = folder_bytes(run);
  const CliRun again = run_sdnav({"train", "--algo", "ddpg", "--episodes", "3", "--out", run.string(), "--quiet"});
  EXPECT_EQ(again.status, 1) << again.err;
  EXPECT_EQ(again.err_lines(), 1) << again.err;
  EXPECT_NE(again.err.find("sdnav: error: " + run.string() +
                           " holds a finished run of 12 episodes: continue it with --resume, or start over with --overwrite"),
            std::string::npos)
      << again.err;
  EXPECT_THAT(changed_files(before, folder_bytes(run)), testing::IsEmpty());
  // Started over on purpose, it is the run an empty folder gets.
  std::vector<std::string> overwrite = train_args(run);
  overwrite.push_back("--overwrite");
  ASSERT_EQ(run_sdnav(overwrite).status, 0);
  ASSERT_EQ(run_sdnav(train_args(work_ / "alone")).status, 0);
  EXPECT_EQ(run_folder_without_wall_time(run), run_folder_without_wall_time(work_ / "alone"));
}

TEST_F(RunFolderOwner, APlainTrainIntoAKilledRunIsRefusedInOneLineAndTouchesNothing) {
  const fs::path run = work_ / "killed";
  SteppedChild first(SDNAV_BINARY, train_args(run), work_ / "first.log");
  ASSERT_TRUE(first.run_until([&] { return nets::RunDirectory(run.string()).episode_rows() >= 6; }))
      << slurp(work_ / "first.log");
  first.finish(SIGKILL);
  const auto before = folder_bytes(run);
  const CliRun again = run_sdnav(train_args(run));
  EXPECT_EQ(again.status, 1) << again.err;
  EXPECT_EQ(again.err_lines(), 1) << again.err;
  EXPECT_NE(again.err.find(run.string() + " holds an interrupted run: "), std::string::npos) << again.err;
  int newest = 0;  // the kill's moment is the scheduler's: read what it left
  for (int e = 1; e <= 12; ++e) newest = fs::exists(nets::RunDirectory(run.string()).checkpoint_path(e)) ? e : newest;
  ASSERT_GT(newest, 0);
  EXPECT_NE(again.err.find("checkpoints up to episode " + std::to_string(newest) +
                           ": continue it with --resume, or start over with --overwrite"),
            std::string::npos)
      << again.err;
  EXPECT_THAT(changed_files(before, folder_bytes(run)), testing::IsEmpty());
  // And a resume with other settings names the first that differs, with both values.
  std::vector<std::string> resume = train_args(run);
  resume.insert(resume.end(), {"--resume", "--seed", "4"});
  const CliRun other = run_sdnav(resume);
  EXPECT_EQ(other.status, 1) << other.err;
  EXPECT_NE(other.err.find("its config.json has train.seed 3 and this run's settings 4"), std::string::npos) << other.err;
  EXPECT_THAT(changed_files(before, folder_bytes(run)), testing::IsEmpty());
}

// --validate-every: validation.csv's rows every K episodes and best.safetensors, a model eval flies.
TEST_F(RunFolderOwner, ValidationWritesItsRowsAndKeepsABestModelThatFlies) {
  const fs::path run = work_ / "validated";
  std::vector<std::string> args = train_args(run);
  args.insert(args.end(), {"--validate-every", "4"});
  const CliRun trained = run_sdnav(args);
  ASSERT_EQ(trained.status, 0) << trained.err;
  std::vector<std::string> rows;
  std::stringstream in(slurp(run / "validation.csv"));
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u) << slurp(run / "validation.csv");
  EXPECT_EQ(rows[0], "episode,success,collision,stray");
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(rows[i].rfind(std::to_string(4 * i) + ",", 0), 0u) << rows[i];
  const CliRun best = run_sdnav({"eval", "--model", (run / "best.safetensors").string(), "--scenes", "1", "--missions",
                                 "2", "--quiet"});
  EXPECT_EQ(best.status, 0) << best.err;
  // Validation flies on its own tasks: the curve is the unvalidated run's.
  ASSERT_EQ(run_sdnav(train_args(work_ / "plain")).status, 0);
  EXPECT_EQ(nets::testing_support::episodes_without_wall_seconds(run / "episodes.csv"),
            nets::testing_support::episodes_without_wall_seconds(work_ / "plain" / "episodes.csv"));
}

TEST_F(RunFolderOwner, InALogFileProgressIsAFewWholeLines) {
  std::vector<std::string> args = train_args(work_ / "run");
  args.back() = "--episodes";  // progress on, and a longer run
  args.push_back("60");
  const fs::path log = work_ / "train.log";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_exit(start_sdnav(args, log)), 0) << slurp(log);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string text = slurp(log);
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), 3u) << text;
  EXPECT_EQ(lines.back(), (work_ / "run" / "model.safetensors").string());  // stdout's one line
  lines.pop_back();
  // The first episode, one per 5 % of the run (every third), and one per 10 s between them.
  EXPECT_GE(lines.size(), 21u) << text;
  EXPECT_LE(lines.size(), 21u + static_cast<size_t>(seconds / base::ProgressLine::kFileIntervalSeconds)) << text;
  for (const std::string& line : lines) EXPECT_EQ(line.rfind("episode ", 0), 0u) << line;
  EXPECT_EQ(lines.front().rfind("episode 1/60 ", 0), 0u) << text;
  EXPECT_NE(text.find("\nepisode 30/60 "), std::string::npos) << text;
  EXPECT_EQ(lines.back().rfind("episode 60/60 ", 0), 0u) << text;
}

TEST_F(RunFolderOwner, OnATerminalProgressIsOneUpdatingLine) {
  int terminal = -1;
  std::vector<std::string> args = train_args(work_ / "run");
  args.pop_back();
  std::vector<char*> argv = {const_cast<char*>(SDNAV_BINARY)};
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execv(SDNAV_BINARY, argv.data());
    ::_exit(127);
  }
  std::string seen;
  char chunk[4096];
  for (ssize_t n; (n = ::read(terminal, chunk, sizeof chunk)) > 0;) seen.append(chunk, static_cast<size_t>(n));
  ::close(terminal);
  ASSERT_EQ(wait_exit(pid), 0) << seen;
  // Twelve updates of one line, then its end and stdout's line: "\r\n" twice.
  EXPECT_EQ(std::count(seen.begin(), seen.end(), '\n'), 2) << seen;
  EXPECT_GE(std::count(seen.begin(), seen.end(), '\r'), 12 + 2) << seen;
  EXPECT_NE(seen.find("\repisode 12/12 "), std::string::npos) << seen;
}

}  // namespace
}  // namespace sdnav
