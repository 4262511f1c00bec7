// Lock-step pacing on the readers' acknowledgments. A lock-step loop runs as
// fast as its slowest process in the loop, but a reader outside it (a
// recorder, a monitor, a standby) is not waited for: on a loaded host a
// secure reader can fall more than the writers' history (256 samples)
// behind, and the samples it has not acknowledged then are lost to it. So in
// lock-step a writer of the loop, every kLockstepPacingWindow samples, waits
// until every reader has acknowledged all it wrote: no reader is then more
// than two windows behind. Not every sample: an acknowledgment comes with
// the writer's next heartbeat (kLockstepHeartbeatPeriod), and the loop runs
// a few hundred samples a second. A wait gives up after kLockstepAckWait;
// from then on every sample waits, until the readers have caught up, so a
// reader that hangs slows the loop to a crawl but neither stops it nor
// falls out of the history until its lease unmatches it.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "mpcg/dds/participant.hpp"

namespace mpcg::process {

/// Samples between waits; two windows stay well inside the history.
inline constexpr std::uint64_t kLockstepPacingWindow = 64;

/// Below low_level_controller's lock-step reference timeout (1 s), so that a
/// reader that hangs never puts the vehicle on the safe command.
inline constexpr std::chrono::milliseconds kLockstepAckWait{400};

/// The waits of one process, logged as it falls behind (with how many
/// waits ran out so far) and as it catches up.
class ReaderPacing {
 public:
  /// `process` names the log lines; `enabled` is the process's --lockstep.
  ReaderPacing(std::string process, bool enabled);

  /// Before a sample of `writers`: every kLockstepPacingWindow-th call, and
  /// every call while behind, waits until every matched reader has
  /// acknowledged every sample they wrote, sharing one kLockstepAckWait.
  /// Other calls, and every call when not lock-step, return at once. False
  /// if the wait ran out (the sample goes out anyway).
  template <class... Message>
  bool before_write(const dds::Writer<Message>&... writers) {
    if (!enabled_) return true;
    if (++calls_ % kLockstepPacingWindow != 0 && !behind_) return true;
    const auto deadline = std::chrono::steady_clock::now() + kLockstepAckWait;
    const auto left = [&] {
      return std::chrono::duration_cast<std::chrono::nanoseconds>(deadline -
                                                                  std::chrono::steady_clock::now());
    };
    const bool acknowledged = (... && (!writers || writers.wait_for_acknowledgments(left())));
    std::string topics;
    ((topics += writers ? (topics.empty() ? "" : ", ") + writers.topic() : ""), ...);
    note(acknowledged, topics);
    return acknowledged;
  }

 private:
  void note(bool acknowledged, const std::string& topics);

  std::string process_;
  bool enabled_;
  std::uint64_t calls_ = 0;
  bool behind_ = false;  // the last wait ran out
  std::uint64_t timeouts_ = 0;
};

}  // namespace mpcg::process
