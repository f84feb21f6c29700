// `sdnav train` killed with SIGKILL at arbitrary moments and restarted with --resume ends with the
// episodes.csv of a run that never stopped (wall_seconds aside), and the resumed progress line goes
// on from the checkpoint: its episode count, and mean100 / success100 over rows of earlier processes.
// SIGTERM and SIGINT (preemption, Ctrl-C) stop it cleanly instead: a checkpoint of the episode just
// finished, exit 143 / 130 with one line, and the resumed run again ends with the same episodes.csv.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "core/safetensors.h"
#include "nets/training/run_config.h"
#include "nets/training/run_directory.h"
#include "nets/training/trainer.h"
#include "tests/nets/episodes_csv.h"
#include "tests/nets/tiny_run.h"
#include "tests/tools/stepped_child.h"

namespace sdnav::nets {
namespace {

namespace fs = std::filesystem;

constexpr int kEpisodes = 24;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("sdnav_kill_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write_config(const fs::path& dir) {
  const RunConfig c = testing_support::tiny_run("sddpg", kEpisodes, /*seed=*/11, /*max_steps=*/60, /*checkpoint_every=*/3);
  const fs::path path = dir / "config.json";
  std::ofstream(path) << c.to_json().dump(2);
  return path;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

int complete_rows(const fs::path& csv) {
  const std::string text = read(csv);
  int newlines = 0;
  for (char ch : text) newlines += ch == '\n';
  return newlines - 1;  // the header
}

pid_t start_train(const fs::path& config, const fs::path& out, bool resume, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(fd, STDERR_FILENO);
    ::dup2(fd, STDOUT_FILENO);
    const char* args[] = {SDNAV_BINARY, "train",   "--algo",     "sddpg",
                          "--config",   config.c_str(), "--out", out.c_str(),
                          resume ? "--resume" : nullptr, nullptr};
    ::execv(SDNAV_BINARY, const_cast<char* const*>(args));
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// The same run held (tests/tools/stepped_child.h), so that it stands still wherever the test
// looks at it.
std::unique_ptr<testing_cli::SteppedChild> held_train(const fs::path& config, const fs::path& out, bool resume,
                                                      const fs::path& log) {
  std::vector<std::string> args = {"train", "--algo", "sddpg", "--config", config.string(), "--out", out.string()};
  if (resume) args.push_back("--resume");
  return std::make_unique<testing_cli::SteppedChild>(SDNAV_BINARY, args, log, /*append=*/true);
}

// Kills the run once episodes.csv holds `rows` complete rows, or returns false if it ended first.
bool kill_after_rows(testing_cli::SteppedChild& run, const fs::path& csv, int rows) {
  if (!run.run_until([&] { return fs::exists(csv) && complete_rows(csv) >= rows; })) return false;
  run.finish(SIGKILL);
  return true;
}

// Sends `signal` once episodes.csv holds `rows` complete rows; returns the exit status (or -1 if the
// run ended before it could be signalled).
int signal_after_rows(testing_cli::SteppedChild& run, const fs::path& csv, int rows, int signal) {
  if (!run.run_until([&] { return fs::exists(csv) && complete_rows(csv) >= rows; })) return -1;
  return run.finish(signal);
}

// The log's last progress line (a log file gets whole lines): "episode N/T  return ... mean100 M  success100 S% ...".
std::string last_progress_line(const std::string& log) {
  std::string last;
  for (const std::string& line : lines(log))
    if (line.rfind("episode ", 0) == 0) last = line;
  return last;
}

std::string expected_progress_prefix(const fs::path& csv) {
  std::vector<std::string> rows = lines(read(csv));
  rows.erase(rows.begin());
  const size_t from = rows.size() > 100 ? rows.size() - 100 : 0;
  double mean = 0, success = 0;
  for (size_t i = from; i < rows.size(); ++i) {
    const EpisodeRecord r = EpisodeRecord::from_csv_row(rows[i]);
    mean += r.episode_return / static_cast<double>(rows.size() - from);
    success += (r.outcome == envs::Outcome::success) / static_cast<double>(rows.size() - from);
  }
  const EpisodeRecord last = EpisodeRecord::from_csv_row(rows.back());
  char text[160];
  std::snprintf(text, sizeof text, "episode %d/%d  return %9.1f  mean100 %9.1f  success100 %5.1f%%", kEpisodes,
                kEpisodes, last.episode_return, mean, 100.0 * success);
  return text;
}

TEST(TrainKillResume, KilledRunsResumeToTheUninterruptedCurve) {
  const fs::path dir = scratch("curve");
  const fs::path config = write_config(dir);
  ASSERT_EQ(wait_exit(start_train(config, dir / "whole", false, dir / "whole.log")), 0) << read(dir / "whole.log");

  // Kill points: before the first checkpoint, just after one, and mid-run; each restart resumes.
  const fs::path cut = dir / "cut", log = dir / "cut.log", csv = cut / "episodes.csv";
  bool resume = false;
  int kills = 0;
  for (int rows : {1, 4, 10, 17}) {
    if (kill_after_rows(*held_train(config, cut, resume, log), csv, rows)) ++kills;
    resume = true;
  }
  std::ofstream(log, std::ios::trunc).close();  // keep only the last process's lines
  ASSERT_EQ(wait_exit(start_train(config, cut, true, log)), 0) << read(log);
  EXPECT_EQ(kills, 4) << "a run ended before it could be killed";

  EXPECT_EQ(testing_support::episodes_without_wall_seconds(csv),
            testing_support::episodes_without_wall_seconds(dir / "whole" / "episodes.csv"));
  const std::string out = read(log);
  EXPECT_NE(out.find("resuming " + cut.string() + " after episode "), std::string::npos) << out;
  EXPECT_EQ(last_progress_line(out).rfind(expected_progress_prefix(csv), 0), 0u)
      << last_progress_line(out) << "\nexpected to start with\n" << expected_progress_prefix(csv);
  fs::remove_all(dir);
}

TEST(TrainKillResume, SignalledRunsCheckpointExitConventionallyAndResumeExactly) {
  const fs::path dir = scratch("signal");
  const fs::path config = write_config(dir);
  ASSERT_EQ(wait_exit(start_train(config, dir / "whole", false, dir / "whole.log")), 0) << read(dir / "whole.log");

  const fs::path cut = dir / "cut", csv = cut / "episodes.csv";
  // Off the checkpoint_every (3) grid, so the stop writes a checkpoint of its own.
  ASSERT_EQ(signal_after_rows(*held_train(config, cut, false, dir / "term.log"), csv, 5, SIGTERM), 143)
      << read(dir / "term.log");
  const std::string term = read(dir / "term.log");
  const size_t at = term.find("sdnav: stopped by SIGTERM after episode ");
  ASSERT_NE(at, std::string::npos) << term;
  const int stopped_after = std::stoi(term.substr(at + std::string("sdnav: stopped by SIGTERM after episode ").size()));
  EXPECT_EQ(complete_rows(csv), stopped_after);  // the episode under way was finished, not cut
  const std::string checkpoint = RunDirectory(cut.string()).checkpoint_path(stopped_after);
  EXPECT_TRUE(fs::exists(checkpoint)) << checkpoint;
  EXPECT_FALSE(fs::exists(cut / "model.safetensors"));

  ASSERT_EQ(signal_after_rows(*held_train(config, cut, true, dir / "int.log"), csv, stopped_after + 4, SIGINT), 130)
      << read(dir / "int.log");
  EXPECT_NE(read(dir / "int.log").find("sdnav: stopped by SIGINT after episode "), std::string::npos) << read(dir / "int.log");
  ASSERT_EQ(wait_exit(start_train(config, cut, true, dir / "last.log")), 0) << read(dir / "last.log");
  EXPECT_EQ(testing_support::episodes_without_wall_seconds(csv),
            testing_support::episodes_without_wall_seconds(dir / "whole" / "episodes.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sdnav::nets
