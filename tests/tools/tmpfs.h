// A tmpfs of its own for a test that fills a disk or makes it read-only (root only: mount() says
// whether it may).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace sdnav::testing_cli {

// A tmpfs of a given size at a fresh folder, unmounted when the object goes.
class Tmpfs {
 public:
  explicit Tmpfs(const std::filesystem::path& at) : at_(at) { std::filesystem::create_directories(at_); }
  ~Tmpfs() {
    if (mounted_) std::system(("umount -l '" + at_.string() + "' 2>/dev/null").c_str());
    std::filesystem::remove_all(at_);
  }
  bool mount(long kib) {
    mounted_ = std::system(("mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs '" + at_.string() + "' 2>/dev/null").c_str()) == 0;
    return mounted_;
  }
  void remount(const std::string& options) {
    ASSERT_EQ(std::system(("mount -o remount," + options + " '" + at_.string() + "'").c_str()), 0) << options;
  }
  // Takes every free byte: the next write on this file system fails with ENOSPC.
  void fill() {
    std::ofstream f(at_ / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (f.write(block.data(), block.size())) {
    }
  }
  void unfill() { std::filesystem::remove(at_ / "filler"); }
  const std::filesystem::path& path() const { return at_; }

 private:
  std::filesystem::path at_;
  bool mounted_ = false;
};

}  // namespace sdnav::testing_cli
