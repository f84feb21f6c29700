// Many trainings at once on a busy machine, with faults among them (docs/faults.md, "Many runs
// at once"). More `sdnav train` processes than cores, each into its own folder, every one equal
// bit for bit (wall time aside) to the same run made alone; second writers started on a running
// folder at random moments, each refused in one line while the first ends unharmed; a writer
// killed with SIGKILL at random moments and resumed each time, ending with the uninterrupted
// run's folder; today's full-disk test (a disk that fills in the middle of a checkpoint) running
// alongside; `sdnav figures` reading the runs in progress. Meanwhile a reader polls every
// episodes.csv and must never meet half a row or a row the run alone does not have. The figures
// are printed on one line, for docs/faults.md.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <iterator>
#include <memory>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/base/folder_lock.h"
#include "core/base/rng.h"
#include "nets/training/run_directory.h"
#include "tests/nets/episodes_csv.h"
#include "tests/nets/tiny_run.h"
#include "tests/tools/cli_run.h"
#include "tests/tools/stepped_child.h"

namespace sdnav {
namespace {

namespace fs = std::filesystem;
using nets::testing_support::episodes_without_wall_seconds;
using nets::testing_support::run_folder_without_wall_time;
using testing_cli::slurp;
using testing_cli::start_sdnav;
using testing_cli::SteppedChild;
using testing_cli::wait_exit;

struct Training {
  const char* algo;
  int seed;
  int episodes = 40;
  std::string name() const { return std::string(algo) + "_seed" + std::to_string(seed); }
};
// Six runs at once, each into a folder of its own; the shared folder's first writer (long enough
// for every second writer to find it at work) and the killed writer run beside them, and so does
// the full-disk test.
constexpr Training kRuns[] = {{"sddpg", 1}, {"ddpg", 2}, {"td3", 3}, {"sddpg", 4}, {"ddpg", 5}, {"td3", 6}};
constexpr Training kSharedRun = {"sddpg", 7, 100};
constexpr Training kKilledRun = {"ddpg", 8, 120};
constexpr int kKills = 10;
constexpr int kSecondWriters = 4;
constexpr int kSecondWriterGap = 15;  // episodes of the first run at most between two second writers
constexpr uint64_t kMomentsSeed = 32;  // the random moments of the kills and of the second writers

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ",") + w;
  return out;
}

// Seconds in [from, to) drawn from `rng`.
double seconds_between(base::Rng& rng, double from, double to) { return from + (to - from) * rng.uniform(); }

bool has_owner(const fs::path& folder) {
  std::error_code ec;
  return fs::file_size(folder / base::FolderLock::kFileName, ec) > 0 && !ec;
}

class ManyRunsAtOnce : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(work_);
    fs::create_directories(work_);
    for (const Training& r : every_training()) {
      const nets::RunConfig c =
          nets::testing_support::tiny_run(r.algo, r.episodes, r.seed, /*max_steps=*/60, /*checkpoint_every=*/3);
      std::ofstream(config(r)) << c.to_json().dump(2);
    }
  }
  void TearDown() override { fs::remove_all(work_); }

  static std::vector<Training> every_training() {
    std::vector<Training> all(std::begin(kRuns), std::end(kRuns));
    all.push_back(kSharedRun);
    all.push_back(kKilledRun);
    return all;
  }
  fs::path config(const Training& r) const { return work_ / (r.name() + ".json"); }
  fs::path alone(const Training& r) const { return work_ / "alone" / r.name(); }
  fs::path under_load(const Training& r) const { return work_ / "study" / "runs" / r.algo / ("seed_" + std::to_string(r.seed)); }
  std::vector<std::string> train_args(const Training& r, const fs::path& out, bool resume = false) const {
    std::vector<std::string> args = {"train", "--config", config(r).string(), "--out", out.string(), "--quiet"};
    if (resume) args.push_back("--resume");
    return args;
  }
  pid_t train(const Training& r, const fs::path& out, const fs::path& log, bool resume = false) const {
    return start_sdnav(train_args(r, out, resume), log);
  }
  // The same, held: it runs only in the slices the test gives it (tests/tools/stepped_child.h).
  std::unique_ptr<SteppedChild> held_train(const Training& r, const fs::path& out, const fs::path& log,
                                           bool resume = false) const {
    return std::make_unique<SteppedChild>(SDNAV_BINARY, train_args(r, out, resume), log);
  }

  // Second writers on `shared`, each started while the first is held still at a moment of its run
  // counted in episodes (1 to kSecondWriterGap past the last), so the refusal is certain and the
  // first cannot end before the last of them, however loaded the machine; half of them ask to
  // --resume, which would cut episodes.csv back.
  struct SecondWriters {
    int attempts = 0, refusals = 0;
    std::vector<std::string> logs;
  };
  SecondWriters try_second_writers(SteppedChild& first, const fs::path& shared) const {
    static_assert(kSecondWriters * kSecondWriterGap < kSharedRun.episodes, "the first would end before the last writer");
    SecondWriters out;
    base::Rng moments(kMomentsSeed);
    const nets::RunDirectory folder(shared.string());
    int target = 0;
    for (int i = 0; i < kSecondWriters; ++i) {
      target += 1 + static_cast<int>(moments.uniform_int(kSecondWriterGap));
      if (!first.run_until([&] { return has_owner(shared) && folder.episode_rows() >= target; })) break;
      ++out.attempts;
      const fs::path log = work_ / ("second_" + std::to_string(i) + ".log");
      const int status = wait_exit(train(kSharedRun, shared, log, /*resume=*/i % 2 == 1));
      const std::string text = slurp(log);
      out.refusals += status == 1 && lines_of(text).size() == 1 &&
                      text.find(shared.string() + " is in use by sdnav train") != std::string::npos &&
                      text.find(", pid " + std::to_string(first.pid()) + ", since ") != std::string::npos;
      out.logs.push_back(text);
    }
    return out;
  }

  // The killed writer: SIGKILL at a random moment 1 to 5 episodes past where the last kill
  // stopped it, then a --resume; what a kill leaves on disk must be rows of the run alone (up to a
  // last line cut in the middle, which the resume drops). A last --resume finishes the run.
  struct Kills {
    int kills = 0, rows_checked = 0, wrong_rows = 0;
    size_t torn_bytes = 0;
    std::vector<std::string> rows_at_kill;
    int last_status = -1;
  };
  Kills kill_and_resume(const fs::path& killed, const std::vector<std::string>& expected) const {
    Kills out;
    base::Rng moments(kMomentsSeed + 1);
    const nets::RunDirectory folder(killed.string());
    int reached = 0;  // episodes.csv's rows at the last kill
    for (int k = 0; k < kKills; ++k) {
      const auto writer = held_train(kKilledRun, killed, work_ / ("killed_" + std::to_string(k) + ".log"), /*resume=*/k > 0);
      const int target = reached + 1 + static_cast<int>(moments.uniform_int(5));
      // Held at the target row, then let run anywhere into the next episode or checkpoint.
      if (!writer->run_until([&] { return folder.episode_rows() >= target; })) break;  // it ended before the kill
      if (!writer->run_for(seconds_between(moments, 0.0, 0.02))) break;
      writer->finish(SIGKILL);
      ++out.kills;
      const std::string text = slurp(killed / "episodes.csv");
      const size_t whole = text.rfind('\n') + 1;
      out.torn_bytes += text.size() - whole;
      std::ofstream(work_ / "killed_snapshot.csv") << text.substr(0, whole);
      const std::vector<std::string> left = lines_of(episodes_without_wall_seconds(work_ / "killed_snapshot.csv"));
      for (size_t i = 1; i < left.size(); ++i, ++out.rows_checked)
        out.wrong_rows += i >= expected.size() || left[i] != expected[i];
      reached = static_cast<int>(left.size()) - 1;
      out.rows_at_kill.push_back(std::to_string(reached));
    }
    out.last_status = wait_exit(train(kKilledRun, killed, work_ / "killed_last.log", /*resume=*/true));
    return out;
  }

  // Today's full-disk test, in a process of its own (it skips, saying so, where it may not mount).
  static pid_t start_full_disk_test(const fs::path& log) {
    const std::string self = fs::read_symlink("/proc/self/exe").string();
    const std::string filter = "--gtest_filter=FullDisk.TrainingStopsNamingTheFileAndResumesExactlyOnceSpaceIsFreed";
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (!std::freopen(log.c_str(), "w", stdout)) ::_exit(127);
      ::dup2(::fileno(stdout), STDERR_FILENO);
      ::execl(self.c_str(), self.c_str(), filter.c_str(), nullptr);
      ::_exit(127);
    }
    return pid;
  }

  // The bytes of the run alone's episodes.csv (wall_seconds aside) that `folder`'s does not repeat.
  long bytes_lost(const fs::path& folder, const Training& r) const {
    const std::string want = episodes_without_wall_seconds(alone(r) / "episodes.csv");
    const std::string got = fs::exists(folder / "episodes.csv") ? episodes_without_wall_seconds(folder / "episodes.csv") : "";
    return static_cast<long>(want.end() - std::mismatch(want.begin(), want.end(), got.begin(), got.end()).first);
  }

  const fs::path work_ = fs::temp_directory_path() / ("sdnav_many_runs_" + std::to_string(::getpid()));
};

// Polls every episodes.csv through the project's one reader while the runs go on; each row read
// must be the run-alone's row of that number.
class Reader {
 public:
  void watch(const fs::path& csv, const std::vector<std::string>& expected) { watched_.push_back({csv, expected}); }
  void start() {
    thread_ = std::thread([this] {
      while (!stop_) {
        for (const auto& [csv, expected] : watched_) read(csv, expected);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  void stop() {
    stop_ = true;
    thread_.join();
  }
  long reads = 0, rows = 0, bad = 0;
  std::string first_bad;

 private:
  void read(const fs::path& csv, const std::vector<std::string>& expected) {
    if (!fs::exists(csv)) return;
    try {
      const std::vector<nets::EpisodeRecord> records = nets::read_episodes_csv(csv.string());
      ++reads;
      for (size_t i = 0; i < records.size(); ++i, ++rows) {
        const std::string row = records[i].csv_row();
        if (i + 1 >= expected.size() || row.substr(0, row.rfind(',')) != expected[i + 1])
          throw std::runtime_error("row " + std::to_string(i + 1) + " is not the run alone's: " + row);
      }
    } catch (const std::exception& e) {
      if (bad++ == 0) first_bad = csv.string() + ": " + e.what();
    }
  }

  std::vector<std::pair<fs::path, std::vector<std::string>>> watched_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST_F(ManyRunsAtOnce, EveryRunEndsAsIfAloneThroughRefusalsKillsAndAFullDisk) {
  const auto started = std::chrono::steady_clock::now();
  for (const Training& r : every_training())
    ASSERT_EQ(wait_exit(train(r, alone(r), work_ / (r.name() + ".alone.log"))), 0) << r.name();
  const double alone_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const fs::path shared = work_ / "shared", killed = work_ / "killed";
  const auto expected = [&](const Training& r) { return lines_of(episodes_without_wall_seconds(alone(r) / "episodes.csv")); };
  Reader reader;
  for (const Training& r : kRuns) reader.watch(under_load(r) / "episodes.csv", expected(r));
  reader.watch(shared / "episodes.csv", expected(kSharedRun));
  reader.watch(killed / "episodes.csv", expected(kKilledRun));

  const auto load_started = std::chrono::steady_clock::now();
  std::vector<pid_t> load;
  for (const Training& r : kRuns) load.push_back(train(r, under_load(r), work_ / (r.name() + ".log")));
  const auto first = held_train(kSharedRun, shared, work_ / "shared.log");
  const pid_t full_disk = start_full_disk_test(work_ / "full_disk.log");
  reader.start();
  SecondWriters second;
  std::thread second_writers([&] { second = try_second_writers(*first, shared); });
  Kills kills;
  std::thread killer([&] { kills = kill_and_resume(killed, expected(kKilledRun)); });
  // A reader of the runs in progress that takes no lock: the figures of the study folder.
  while (!has_owner(under_load(kRuns[0])) || !fs::exists(under_load(kRuns[0]) / "episodes.csv"))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const int figures = wait_exit(start_sdnav({"figures", "--runs", (work_ / "study").string(), "--out",
                                             (work_ / "figures").string()}, work_ / "figures.log"));

  for (size_t i = 0; i < load.size(); ++i) EXPECT_EQ(wait_exit(load[i]), 0) << slurp(work_ / (kRuns[i].name() + ".log"));
  second_writers.join();
  EXPECT_EQ(first->finish(), 0) << slurp(work_ / "shared.log");
  killer.join();
  const int disk_status = wait_exit(full_disk);
  const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_started).count();
  reader.stop();

  EXPECT_EQ(figures, 0) << slurp(work_ / "figures.log");
  EXPECT_EQ(second.attempts, kSecondWriters) << "the shared folder's first run ended before the second writers were done";
  EXPECT_EQ(second.refusals, second.attempts) << testing::PrintToString(second.logs);
  EXPECT_EQ(kills.kills, kKills) << "the killed run ended before the last kill";
  EXPECT_EQ(kills.wrong_rows, 0);
  EXPECT_EQ(kills.last_status, 0) << slurp(work_ / "killed_last.log");
  EXPECT_EQ(reader.bad, 0) << reader.first_bad;
  EXPECT_GT(reader.rows, 0);
  const std::string disk_text = slurp(work_ / "full_disk.log");
  EXPECT_EQ(disk_status, 0) << disk_text;
  const bool disk_ran = disk_text.find("[  SKIPPED ]") == std::string::npos && disk_text.find("[  PASSED  ] 1 test") != std::string::npos;

  // Every folder against its run alone: listing, config, build, model bytes, episodes.csv.
  std::vector<std::pair<fs::path, Training>> folders = {{shared, kSharedRun}, {killed, kKilledRun}};
  for (const Training& r : kRuns) folders.push_back({under_load(r), r});
  long lost = 0;
  for (const auto& [folder, r] : folders) {
    EXPECT_EQ(run_folder_without_wall_time(folder), run_folder_without_wall_time(alone(r))) << folder;
    lost += bytes_lost(folder, r);
  }
  EXPECT_EQ(lost, 0);

  std::printf("many runs at once: %zu training runs at once on %u cores (besides: second writers, the full-disk test %s, "
              "a figures reader); %zu folders compared with their run alone; %d SIGKILLs (after rows %s; %d rows checked, "
              "%d wrong, %zu torn bytes); %d of %d second writers refused; %ld reads of episodes.csv meanwhile (%ld rows, "
              "%ld bad); %ld bytes lost; alone %.1f s, under load %.1f s\n",
              load.size() + 2, std::thread::hardware_concurrency(), disk_ran ? "(ENOSPC mid-checkpoint, resumed)" : "skipped",
              folders.size(), kills.kills, joined(kills.rows_at_kill).c_str(), kills.rows_checked, kills.wrong_rows,
              kills.torn_bytes, second.refusals, second.attempts, reader.reads, reader.rows, reader.bad, lost, alone_seconds,
              load_seconds);
}

}  // namespace
}  // namespace sdnav
