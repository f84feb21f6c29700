// Whole-file writes that never leave a half file under the final name: the bytes go to a hidden
// temporary file in the same folder (so the rename stays on one file system), are flushed, and
// the temporary is renamed over the target. It forwards to core::write_file_atomic (envs/ has its
// own, envs/atomic_file.h, because envs/ may not include core/).
#pragma once

#include <filesystem>
#include <string_view>

namespace sdnav::tools::plot {

// Throws std::runtime_error naming the path when the file cannot be written or renamed.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace sdnav::tools::plot
