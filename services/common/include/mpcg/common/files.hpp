// Files that are whole or absent: what a crash may interrupt (a summary, a
// process's saved state) is written to a temporary beside it and renamed
// over it, so a reader never sees half of one.
#pragma once

#include <filesystem>
#include <string>

namespace mpcg {

/// Writes `text` to `file` through `file`.partial renamed over it; throws
/// std::runtime_error naming the file if it cannot be written.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace mpcg
