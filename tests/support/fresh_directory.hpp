// Test helper: an empty directory of its own under the system's temp folder.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace mpcg::test {

/// TMP/`prefix``name`-PID, emptied and created afresh. The process id keeps
/// it apart from the same test run at once by another ctest (a parallel
/// suite, another build tree on the host).
inline std::filesystem::path fresh_directory(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace mpcg::test
