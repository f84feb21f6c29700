// base::FolderLock: one writer per folder, refused in one line naming the owner; released when the
// owner ends, however it ends; a record left by another host counts while it is refreshed.
#include "core/base/folder_lock.h"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <thread>

#include "core/base/files.h"

namespace sdnav::base {
namespace {

namespace fs = std::filesystem;
using testing::AllOf;
using testing::HasSubstr;

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_lock_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string lock_file(const fs::path& dir) { return (dir / FolderLock::kFileName).string(); }

std::string host() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

std::string record_of(const std::string& host_name, long pid) {
  return R"({"command":"train","host":")" + host_name + R"(","pid":)" + std::to_string(pid) +
         R"(,"since":"2025-06-01T10:00:00Z"})" + "\n";
}

// Sets the lock file's modification time `seconds` into the past: a record last refreshed then.
void age(const fs::path& dir, int seconds) {
  const std::time_t then = std::time(nullptr) - seconds;
  const struct timespec times[2] = {{then, 0}, {then, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, lock_file(dir).c_str(), times, 0), 0);
}

std::time_t modified(const fs::path& dir) {
  struct stat st {};
  ::stat(lock_file(dir).c_str(), &st);
  return st.st_mtime;
}

TEST(FolderLock, ASecondWriterIsRefusedNamingTheFolderAndItsOwner) {
  const fs::path dir = fresh_folder("second");
  const FolderLock first(dir.string(), "train");
  EXPECT_TRUE(first.held());
  EXPECT_THAT([&] { FolderLock(dir.string(), "reproduce"); },
              testing::ThrowsMessage<FolderBusy>(AllOf(
                  HasSubstr(dir.string() + " is in use by sdnav train on host " + host() + ", pid " +
                            std::to_string(::getpid()) + ", since 20"),
                  HasSubstr("a folder has one writer"))));
  // The refusal left the owner's record as it was.
  EXPECT_THAT(read_file_bytes(lock_file(dir)), HasSubstr("\"pid\":" + std::to_string(::getpid())));
  fs::remove_all(dir);
}

TEST(FolderLock, TheNextWriterTakesTheFolderOnceTheOwnerIsGone) {
  const fs::path dir = fresh_folder("next");
  {
    FolderLock first(dir.string(), "train");
    FolderLock moved = std::move(first);  // a moved lock is still the one lock
    EXPECT_FALSE(first.held());
    EXPECT_THROW(FolderLock(dir.string(), "train"), FolderBusy);
  }
  EXPECT_EQ(read_file_bytes(lock_file(dir)), "");  // a clean end clears the record
  EXPECT_NO_THROW(FolderLock(dir.string(), "train"));
  fs::remove_all(dir);
}

TEST(FolderLock, AnOwnerKilledWithSigkillLeavesItsRecordButNotTheFolder) {
  const fs::path dir = fresh_folder("killed");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const FolderLock owner(dir.string(), "train");
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(1);
    ::pause();
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  EXPECT_THAT([&] { FolderLock(dir.string(), "train"); },
              testing::ThrowsMessage<FolderBusy>(HasSubstr("pid " + std::to_string(child))));
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  // The record still names the dead process, refreshed a moment ago; the kernel's lock went with it.
  EXPECT_THAT(read_file_bytes(lock_file(dir)), HasSubstr("\"pid\":" + std::to_string(child)));
  const FolderLock next(dir.string(), "train");
  EXPECT_THAT(read_file_bytes(lock_file(dir)), HasSubstr("\"pid\":" + std::to_string(::getpid())));
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(dir);
}

// Where the file system's locks stay on each node, another host's owner gets the lock's grant
// here: its fresh record refuses the folder, a stale one does not.
TEST(FolderLock, AFreshRecordOfAnotherHostRefusesAStaleOneDoesNot) {
  const fs::path dir = fresh_folder("other_host");
  write_file_atomic(lock_file(dir), record_of("node-17", 4242));
  age(dir, 5);
  EXPECT_THAT([&] { FolderLock(dir.string(), "train"); },
              testing::ThrowsMessage<FolderBusy>(AllOf(HasSubstr("sdnav train on host node-17, pid 4242"),
                                                       HasSubstr("refreshed 5 s ago"),
                                                       HasSubstr("may not reach other hosts"))));
  EXPECT_EQ(read_file_bytes(lock_file(dir)), record_of("node-17", 4242));
  age(dir, FolderLock::kStaleAfterSeconds + 5);
  const FolderLock taken(dir.string(), "train");
  EXPECT_THAT(read_file_bytes(lock_file(dir)), HasSubstr("\"host\":\"" + host() + "\""));
  fs::remove_all(dir);
}

// On this host the kernel's lock is the truth: a fresh record of a process that holds no lock
// (it died a moment ago) does not keep the folder.
TEST(FolderLock, AFreshRecordOnThisHostWithoutTheLockIsStale) {
  const fs::path dir = fresh_folder("same_host");
  write_file_atomic(lock_file(dir), record_of(host(), 1));  // pid 1 lives, but holds no lock here
  EXPECT_NO_THROW(FolderLock(dir.string(), "train"));
  fs::remove_all(dir);
}

TEST(FolderLock, TheOwnerRefreshesItsRecord) {
  const fs::path dir = fresh_folder("heartbeat");
  const FolderLock owner(dir.string(), "train");
  age(dir, 1000);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(FolderLock::kHeartbeatSeconds + 10);
  while (std::time(nullptr) - modified(dir) > 100 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_LE(std::time(nullptr) - modified(dir), 100) << "no refresh within " << FolderLock::kHeartbeatSeconds + 10 << " s";
  fs::remove_all(dir);
}

TEST(FolderLock, AFolderThatCannotBeWrittenIsNamed) {
  EXPECT_THAT([] { FolderLock("/nonexistent/sdnav", "train"); },
              testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("cannot open the lock file '/nonexistent/sdnav/sdnav.lock': No such file or directory")));
}

}  // namespace
}  // namespace sdnav::base
