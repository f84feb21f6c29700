// base::write_file_atomic and read_file_bytes: whole files replaced in one step, no temporary left.
#include "core/base/files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace sdnav::base {
namespace {

namespace fs = std::filesystem;

TEST(Files, WriteReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_files_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "table3.md").string();
  write_file_atomic(path, "old");
  write_file_atomic(path, std::string("new\0bytes", 9));
  EXPECT_EQ(read_file_bytes(path), std::string("new\0bytes", 9));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_THROW(write_file_atomic((dir / "no" / "t.md").string(), "x"), std::runtime_error);
  EXPECT_THROW(read_file_bytes((dir / "absent").string()), std::runtime_error);
  EXPECT_THROW(read_file_bytes(dir.string()), std::runtime_error);
  fs::remove_all(dir);
}

// What a full tmpfs cannot show: each stage of the writer failing (an fsync reporting EIO, a
// rename refused). Each leaves the old file as it was and no temporary behind, and says which file.
TEST(Files, AFailingStageKeepsTheOldFileAndNamesIt) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_files_fault_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "model.safetensors").string();
  write_file_atomic(path, "the last good model");
  for (const char* stage : {"create", "write", "fsync", "rename"}) {
    set_write_fault_for_testing([&](std::string_view s, const std::string&) { return s == stage ? EIO : 0; });
    try {
      write_file_atomic(path, "half a new model");
      ADD_FAILURE() << stage << ": no error";
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("'" + path + "'"), std::string::npos) << message;
      EXPECT_NE(message.find(std::strerror(EIO)), std::string::npos) << message;
    }
    set_write_fault_for_testing({});
    EXPECT_EQ(read_file_bytes(path), "the last good model") << stage;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << stage << ": a temporary is left";
  }
  fs::remove_all(dir);
}

TEST(Files, AppendAddsBytesAndAFailureAddsNone) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_files_append_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "episodes.csv").string();
  append_to_file(path, "header\n");
  append_to_file(path, "1,2\n");
  EXPECT_EQ(read_file_bytes(path), "header\n1,2\n");
  set_write_fault_for_testing([](std::string_view s, const std::string&) { return s == "write" ? ENOSPC : 0; });
  EXPECT_THROW(append_to_file(path, "3,4\n"), std::runtime_error);
  set_write_fault_for_testing({});
  EXPECT_EQ(read_file_bytes(path), "header\n1,2\n");
  EXPECT_THROW(append_to_file((dir / "no" / "such.csv").string(), "x"), std::runtime_error);
  fs::remove_all(dir);
}

// A writer killed between its temporary and the rename leaves the temporary; the folder's owner
// finds it by name (the name seen on disk mid-write) and nothing else.
TEST(Files, TheTemporaryAKilledWriterLeftIsRemovedAndNothingElse) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_files_leftover_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path checkpoint = dir / "episode-0000003.ckpt";
  std::string temporary;
  set_write_fault_for_testing([&](std::string_view stage, const std::string&) {
    if (stage == "rename")
      for (const auto& e : fs::directory_iterator(dir)) temporary = e.path().filename().string();
    return 0;
  });
  write_file_atomic(checkpoint.string(), "state");
  set_write_fault_for_testing({});
  ASSERT_NE(temporary.find("episode-0000003.ckpt."), std::string::npos) << temporary;
  std::ofstream(dir / temporary) << "half a checkpoint";  // as kill -9 before the rename leaves it
  std::ofstream(dir / "notes.tmp.txt") << "not a temporary";
  EXPECT_EQ(remove_leftover_temporaries(dir.string()), 1);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"episode-0000003.ckpt", "notes.tmp.txt"}));
  EXPECT_EQ(read_file_bytes(checkpoint.string()), "state");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sdnav::base
