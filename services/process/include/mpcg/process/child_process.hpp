// A child process started with posix_spawn, for the launcher and the system
// tests: its output goes to a log file, and it is always ended (SIGTERM,
// then SIGKILL) when the object goes away, so no test or launcher leaves a
// process behind, even on failure.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace mpcg::process {

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with `argv`; stdout and stderr go to `log_file`
  /// (appended; empty: inherited). Throws std::runtime_error on failure.
  ChildProcess(std::string name, const std::vector<std::string>& argv,
               const std::string& log_file = "");
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Waits up to `timeout` for the exit; the exit status (128 + signal if
  /// killed by one), or nothing if still running.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  bool running();
  /// SIGTERM, then SIGKILL after `grace`; returns the exit status.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  /// SIGKILL at once (a crash, for fault tests); returns the exit status.
  int kill_now();

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }

 private:
  std::string name_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace mpcg::process
