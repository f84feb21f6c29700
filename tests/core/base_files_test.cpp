// base::write_file_atomic and read_file_bytes: whole files replaced in one step, no temporary left.
#include "core/base/files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>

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

}  // namespace
}  // namespace sdnav::base
