// Test helper: an empty directory of its own under the system's temp folder.
#pragma once

#include <filesystem>
#include <string>

namespace mpcg::test {

/// TMP/`prefix``name`, emptied and created afresh.
inline std::filesystem::path fresh_directory(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (prefix + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace mpcg::test
