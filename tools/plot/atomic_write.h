// Whole-file writes that never leave a half file under the final name: the bytes go to a hidden
// temporary file in the same folder (so the rename stays on one file system), are flushed, and
// the temporary is renamed over the target. (envs/atomic_file.h does the same for the world's
// files; plot/ keeps its own so the chart library depends on no other layer.)
#pragma once

#include <filesystem>
#include <string_view>

namespace sdnav::tools::plot {

// Throws std::runtime_error naming the path when the file cannot be written or renamed.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace sdnav::tools::plot
