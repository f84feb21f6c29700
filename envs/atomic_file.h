// Writes a whole file so that a crash never leaves a half file under the final name: a temporary
// file in the same folder, flushed, then renamed over the target.
#pragma once

#include <string>

namespace sdnav::envs {

void write_file_atomically(const std::string& path, const std::string& contents);
std::string read_text_file(const std::string& path);  // throws naming the path if unreadable

}  // namespace sdnav::envs
