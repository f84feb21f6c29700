// One writer per folder: a run folder, a reproduce folder, a figures folder. The writer holds an
// exclusive lock on FOLDER/sdnav.lock for its lifetime, and the file holds its owner record
// (command, host, pid, start time), so a second writer is refused at once in one line naming
// who has the folder. Readers (eval of a model, figures of a run) take no lock: every file is
// written whole by base::write_file_atomic, and an episodes.csv row counts once its newline is
// there (nets/training/run_directory.h).
//
// The lock is a Linux open file description lock (fcntl F_OFD_SETLK) on the whole file: the
// kernel drops it when the process ends in any way (kill -9 included), so a record left behind by
// a killed process never blocks the next writer. fcntl locks, unlike flock, go to the server on
// NFS (NLM for NFSv3, the protocol's own locks for NFSv4) and are coherent across the nodes of
// GPFS and of Lustre mounted with -o flock. Where a file system keeps locks local to each node
// (Lustre -o localflock, BeeGFS without global locks, NFS mounted nolock) the record speaks
// instead: the owner refreshes the file's modification time every kHeartbeatSeconds, and a record
// of another host refreshed within kStaleAfterSeconds refuses the folder even when the lock was
// granted. On the same host the kernel's lock is the whole truth. A file system that takes no
// locks at all (ENOLCK, ENOSYS) leaves the record alone to decide, with a warning on stderr.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace sdnav::base {

// Another process writes the folder; the message names the folder and that process.
class FolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FolderLock {
 public:
  static constexpr const char* kFileName = "sdnav.lock";
  // The owner's refresh of its record, and how old a refresh may be before the record of a
  // process on another host no longer counts (a few missed refreshes: a busy NFS server).
  static constexpr int kHeartbeatSeconds = 10;
  static constexpr int kStaleAfterSeconds = 60;

  FolderLock();  // holds nothing
  // Takes `folder` (an existing directory) for this process, whose work `command` names in the
  // record ("train", "reproduce"). Throws FolderBusy when another process holds it, and
  // std::runtime_error naming the lock file when it cannot be opened or written (a read-only or
  // full disk).
  FolderLock(const std::string& folder, const std::string& command);
  FolderLock(FolderLock&&) noexcept;
  FolderLock& operator=(FolderLock&&) noexcept;
  // Clears the record, then lets go of the lock.
  ~FolderLock();

  bool held() const { return held_ != nullptr; }

 private:
  struct Held;
  std::unique_ptr<Held> held_;
};

}  // namespace sdnav::base
