// Whole files in and out. Everything the project writes (models, checkpoints, CSV, JSON, PNG)
// goes through write_file_atomic, so a crash never leaves half a file under the final name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace sdnav::base {

// A temporary file in the same folder (created with O_EXCL under a name unique to this process
// and call, so concurrent writers of one path never share it), written, fsync'ed, renamed over
// `path`, then the folder fsync'ed so that the rename itself survives a power cut. A crash leaves
// either the old file or the new one. Throws std::runtime_error naming the path and the system error.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Removes the temporaries of write_file_atomic that a writer killed mid-write (kill -9, a power
// cut) left in `dir`; returns how many. Only the folder's one writer may call it: another
// writer's temporary would go too.
int remove_leftover_temporaries(const std::string& dir);

// Appends `bytes` to `path` (created if absent), for files that grow a row at a time (episodes.csv).
// On failure the file is cut back to its old length and std::runtime_error names the path and the
// system error: a full disk never leaves half a row behind.
void append_to_file(const std::string& path, std::string_view bytes);

// The test seam for what a full tmpfs cannot show (a failing fsync or rename, EIO): while set, the
// writers above call it at each stage ("create", "write", "fsync", "rename") with the final path,
// and a non-zero return is taken as that stage's errno. Pass {} to clear.
using WriteFault = std::function<int(std::string_view stage, const std::string& path)>;
void set_write_fault_for_testing(WriteFault fault);

// The whole content of a regular file; throws std::runtime_error naming the path otherwise, and
// before reading anything when the file is larger than `max_bytes` (a damaged or hostile input
// must not make the reader allocate gigabytes).
std::string read_file_bytes(const std::string& path, std::size_t max_bytes = SIZE_MAX);

}  // namespace sdnav::base
