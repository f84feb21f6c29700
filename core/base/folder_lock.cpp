#include "core/base/folder_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <mutex>
#include <optional>
#include <thread>

#include "core/base/json_file.h"

namespace sdnav::base {
namespace {

struct OwnerRecord {
  std::string command, host, since;  // since: UTC, ISO 8601
  long long pid = 0;

  std::string text() const {
    return "sdnav " + command + " on host " + host + ", pid " + std::to_string(pid) + ", since " + since;
  }
};

std::string this_host() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string file_error(const std::string& what, const std::string& path, int error) {
  return "cannot " + what + " '" + path + "': " + std::strerror(error);
}

std::string read_all(int fd) {
  std::string bytes;
  char chunk[4096];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd, chunk, sizeof chunk, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || bytes.size() > (1u << 16)) return bytes;  // a record is a hundred bytes
    bytes.append(chunk, static_cast<size_t>(n));
    at += n;
  }
}

// The record in the lock file, or nothing: an empty file (its owner ended cleanly) or one that is
// not whole (being written this instant, or not ours).
std::optional<OwnerRecord> read_record(int fd) {
  const std::string bytes = read_all(fd);
  if (bytes.empty()) return std::nullopt;
  try {
    const nlohmann::json j = parse_json_strict(bytes);
    return OwnerRecord{j.at("command").get<std::string>(), j.at("host").get<std::string>(),
                       j.at("since").get<std::string>(), j.at("pid").get<long long>()};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// In place through the locked descriptor (a rename would put a new, unlocked file under the
// name), longer-or-equal first and then cut, so a reader never meets an empty file; flushed, since
// on NFS another host reads it from the server.
void write_record(const std::string& path, int fd, const OwnerRecord& r) {
  const std::string bytes =
      nlohmann::json{{"command", r.command}, {"host", r.host}, {"pid", r.pid}, {"since", r.since}}.dump() + "\n";
  for (size_t written = 0; written < bytes.size();) {
    const ssize_t n = ::pwrite(fd, bytes.data() + written, bytes.size() - written, static_cast<off_t>(written));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(file_error("write the owner record", path, errno));
    written += static_cast<size_t>(n);
  }
  if (::ftruncate(fd, static_cast<off_t>(bytes.size())) != 0 || ::fsync(fd) != 0)
    throw std::runtime_error(file_error("write the owner record", path, errno));
}

std::string busy_message(const std::string& folder, const std::optional<OwnerRecord>& owner, const std::string& detail = "") {
  return folder + " is in use by " + (owner ? owner->text() : "another sdnav process (whose record is not written yet)") +
         detail + "; a folder has one writer: wait for it to end, or use another folder";
}

// The owner writes its record right after it takes the lock: give it that moment.
std::optional<OwnerRecord> record_of_holder(int fd) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    if (auto r = read_record(fd)) return r;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

bool process_alive(long long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

// A record left in the file may speak for a live owner that the lock cannot show: a process on
// another host (the file system's locks may be local to each node), or any process when the file
// system takes no locks. A record not refreshed for kStaleAfterSeconds speaks for nobody.
void refuse_if_recorded_owner_lives(const std::string& folder, int fd, bool kernel_locked) {
  const std::optional<OwnerRecord> left = read_record(fd);
  struct stat st {};
  if (!left || ::fstat(fd, &st) != 0) return;
  const long age = static_cast<long>(std::difftime(std::time(nullptr), st.st_mtime));
  if (age > FolderLock::kStaleAfterSeconds) return;
  if (left->host == this_host() && (kernel_locked || !process_alive(left->pid))) return;
  const std::string why = left->host == this_host() ? "this file system takes no locks"
                                                    : "this file system's locks may not reach other hosts";
  throw FolderBusy(busy_message(folder, left,
                                " (its record was refreshed " + std::to_string(std::max(age, 0L)) + " s ago and " +
                                    why + ": the record lapses " + std::to_string(FolderLock::kStaleAfterSeconds) +
                                    " s after its owner's last refresh)"));
}

}  // namespace

struct FolderLock::Held {
  int fd = -1;
  bool owns_record = false;  // a refused attempt must not clear the owner's record
  std::mutex mutex;
  std::condition_variable wake;
  bool stopping = false;
  std::thread heartbeat;

  ~Held() {
    if (heartbeat.joinable()) {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        stopping = true;
      }
      wake.notify_all();
      heartbeat.join();
    }
    if (fd < 0) return;
    // Should the record stay (a failing disk), the lock that close drops still frees the folder.
    if (owns_record && ::ftruncate(fd, 0) != 0) owns_record = false;
    ::close(fd);  // lets go of the lock
  }
};

FolderLock::FolderLock() = default;
FolderLock::FolderLock(FolderLock&&) noexcept = default;
FolderLock& FolderLock::operator=(FolderLock&&) noexcept = default;
FolderLock::~FolderLock() = default;

FolderLock::FolderLock(const std::string& folder, const std::string& command) {
  const std::string path = folder + "/" + kFileName;
  auto held = std::make_unique<Held>();
  held->fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (held->fd < 0) throw std::runtime_error(file_error("open the lock file", path, errno));

  struct flock whole {};
  whole.l_type = F_WRLCK;
  whole.l_whence = SEEK_SET;  // l_start 0, l_len 0: the whole file
  const bool locked = ::fcntl(held->fd, F_OFD_SETLK, &whole) == 0;
  const int error = locked ? 0 : errno;
  if (error == EAGAIN || error == EACCES) throw FolderBusy(busy_message(folder, record_of_holder(held->fd)));
  const bool no_locks_here = error == ENOLCK || error == ENOSYS || error == EOPNOTSUPP || error == EINVAL;
  if (!locked && !no_locks_here) throw std::runtime_error(file_error("lock", path, error));
  if (!locked)
    std::fprintf(stderr, "sdnav: warning: cannot lock '%s' (%s): only its owner record keeps a second writer out\n",
                 path.c_str(), std::strerror(error));

  refuse_if_recorded_owner_lives(folder, held->fd, locked);
  write_record(path, held->fd, {command, this_host(), utc_now(), static_cast<long long>(::getpid())});
  held->owns_record = true;
  held->heartbeat = std::thread([h = held.get()] {
    std::unique_lock<std::mutex> lock(h->mutex);
    while (!h->wake.wait_for(lock, std::chrono::seconds(kHeartbeatSeconds), [h] { return h->stopping; }))
      ::futimens(h->fd, nullptr);  // now: the record's age is the file's
  });
  held_ = std::move(held);
}

}  // namespace sdnav::base
