// Test helper: runs the mpcg binary (MPCG_BINARY, set by CMake) as a user
// would and captures its exit status and output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace mpcg::test {

struct Outcome {
  int status = -1;     ///< exit status; -1 if it did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// `binary` with `arguments`, through the shell: quote what it must not
/// split. `environment` ("NAME=value ...", each followed by a space) is set
/// for this run only.
inline Outcome run_binary_with_environment(const std::string& binary,
                                           const std::string& environment,
                                           const std::string& arguments) {
  const std::string command = environment + binary + " " + arguments + " 2>&1";
  Outcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) outcome.output += buffer;
  const int raw = pclose(pipe);
  outcome.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return outcome;
}

inline Outcome run_mpcg_with_environment(const std::string& environment,
                                         const std::string& arguments) {
  return run_binary_with_environment(MPCG_BINARY, environment, arguments);
}

inline Outcome run_mpcg(const std::string& arguments) {
  return run_mpcg_with_environment("", arguments);
}

}  // namespace mpcg::test
