#include "core/base/files.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace sdnav::base {

namespace {

WriteFault injected_fault;  // empty outside tests
constexpr const char* kTemporaryInfix = ".tmp.";

// errno for a stage that the test seam makes fail, else 0.
int injected(std::string_view stage, const std::string& path) { return injected_fault ? injected_fault(stage, path) : 0; }

std::runtime_error write_error(const std::string& what, const std::string& path, int error) {
  return std::runtime_error("cannot " + what + " '" + path + "': " + std::strerror(error));
}

// Writes all of `bytes` to `fd`; 0, or the errno of the failure.
int write_all(int fd, std::string_view bytes, const std::string& path) {
  if (const int e = injected("write", path)) return e;
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    written += static_cast<size_t>(n);
  }
  return 0;
}

// The temporary's name beside `path`, unique to this process and call.
std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + kTemporaryInfix + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// Whether a file name ends as temporary_name's do: ".tmp.<pid>.<count>".
bool is_temporary_name(const std::string& name) {
  const size_t at = name.rfind(kTemporaryInfix);
  if (at == std::string::npos) return false;
  const std::string tail = name.substr(at + std::strlen(kTemporaryInfix));
  const size_t dot = tail.find('.');
  const auto digits = [](const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; };
  return dot != std::string::npos && digits(tail.substr(0, dot)) && digits(tail.substr(dot + 1));
}

}  // namespace

void set_write_fault_for_testing(WriteFault fault) { injected_fault = std::move(fault); }

void write_file_atomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = temporary_name(path);
  int error = injected("create", path);
  const int fd = error ? -1 : ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw write_error("create a file beside", path, error ? error : errno);
  // Every failure below removes the temporary file: `path` keeps its old content, and a full disk
  // is not made fuller by the attempt.
  const auto fail = [&](const char* what, int e) {
    ::unlink(tmp.c_str());
    return write_error(what, path, e);
  };
  if (const int e = write_all(fd, bytes, path)) {
    ::close(fd);
    throw fail("write", e);
  }
  // fsync before rename: otherwise a power cut may leave the new name pointing at empty blocks.
  error = injected("fsync", path);
  if (error || ::fsync(fd) != 0) error = error ? error : errno;
  if (::close(fd) != 0 && !error) error = errno;
  if (error) throw fail("flush", error);
  error = injected("rename", path);
  if (error || ::rename(tmp.c_str(), path.c_str()) != 0) throw fail("replace", error ? error : errno);
  // Make the rename itself durable; best effort, as some file systems refuse fsync on folders.
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::filesystem::path dir = parent.empty() ? std::filesystem::path(".") : parent;
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

int remove_leftover_temporaries(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_regular_file() && is_temporary_name(entry.path().filename().string()))
      removed += std::filesystem::remove(entry.path(), ec) ? 1 : 0;
  return removed;
}

void append_to_file(const std::string& path, std::string_view bytes) {
  int error = injected("create", path);
  const int fd = error ? -1 : ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw write_error("open for appending", path, error ? error : errno);
  struct stat before {};
  ::fstat(fd, &before);
  error = write_all(fd, bytes, path);
  // A full disk may take part of the bytes: cut them off again, so the file ends where it did.
  if (error && ::ftruncate(fd, before.st_size) != 0) error = errno;
  if (::close(fd) != 0 && !error) error = errno;
  if (error) throw write_error("append to", path, error);
}

std::string read_file_bytes(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("cannot read '" + path + "': not a regular file");
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw std::runtime_error("'" + path + "' is " + std::to_string(st.st_size) + " bytes, more than the " +
                             std::to_string(max_bytes) + " it may be");
  }
  std::string bytes;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string error = std::strerror(errno);
      ::close(fd);
      throw std::runtime_error("cannot read '" + path + "': " + error);
    }
    if (n == 0) break;
    bytes.append(chunk, static_cast<size_t>(n));
  }
  ::close(fd);
  return bytes;
}

}  // namespace sdnav::base
