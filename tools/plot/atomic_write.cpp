#include "tools/plot/atomic_write.h"

#include "core/safetensors.h"

namespace sdnav::tools::plot {

// One atomic writer for the whole project (temporary file, fsync, rename): core's.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  core::write_file_atomic(path.string(), bytes);
}

}  // namespace sdnav::tools::plot
