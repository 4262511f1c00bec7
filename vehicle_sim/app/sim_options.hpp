// vehicle_sim's options, shared by its native and its ROS 2 adapter.
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <string>
#include <thread>

#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/profile.hpp"

namespace mpcg::vehicle_app {

struct SimOptions {
  process::ProcessOptions process;
  std::string vehicle = "asv-1";
  unsigned wait_readers = 2;  // guidance_server and low_level_controller (--ros2: 1)
  double republish_ms = 5.0;
  double start_timeout = 30.0;
  double command_timeout = 1.0;  // real time; lock-step: kLockstepCommandTimeout
  std::string state_file;
  std::string ros2_namespace = "asv1";  // --ros2: the vehicle id
  std::string frame_id = ros2::kDefaultMapFrame;
};

/// In lock-step the first samples should reach every subscriber: waits for
/// options.wait_readers readers of `out` and a writer of `in`, then
/// kMatchBackGrace more so they match us too (docs/dds.md): a reader that
/// our writer has matched but that has not matched it yet drops what it is
/// sent, and a volatile reader never gets it back. Real time: at once.
/// False on stop or after options.start_timeout.
template <class Writer, class Reader>
bool wait_for_peers(const SimOptions& options, const Writer& out, const Reader& in) {
  if (!options.process.lockstep) return true;  // real time: the vehicle runs regardless
  const double deadline = process::monotonic_seconds() + options.start_timeout;
  while (out.matched_readers() < options.wait_readers || in.matched_writers() < 1) {
    if (process::stop_requested()) return false;
    if (process::monotonic_seconds() > deadline) {
      spdlog::error("vehicle_sim: only {} readers of {} and {} writers of {} after {} s",
                    out.matched_readers(), out.topic(), in.matched_writers(), in.topic(),
                    options.start_timeout);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // With unicast discovery (peers, no multicast: the vendors' files of
  // docker/) a Cyclone reader was seen to match a Fast DDS writer well
  // after 300 ms, losing the run's first 30-45 s of lock-step samples.
  constexpr auto kMatchBackGrace = std::chrono::milliseconds(2000);
  std::this_thread::sleep_for(kMatchBackGrace);
  return true;
}

}  // namespace mpcg::vehicle_app
