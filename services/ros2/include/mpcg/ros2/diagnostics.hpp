// The guidance's health on /diagnostics (diagnostic_msgs/DiagnosticArray),
// the ROS 2 profile's Status: one DiagnosticStatus for the process and one
// per vehicle, with the key/values of docs/ros2.md. Written by the
// guidance_server's ROS 2 adapter, read back by `mpcg record --ros2` and the
// tests (value_of).
#pragma once

#include <optional>
#include <string>

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/ros2_messages.hpp"
#include "mpcg/dds/status.hpp"
#include "mpcg/service/counters.hpp"

namespace mpcg::ros2 {

/// The DiagnosticStatus.name of the process-wide entry; a vehicle's is
/// "guidance_server: NS".
inline constexpr const char* kGuidanceDiagnosticName = "guidance_server";
std::string vehicle_diagnostic_name(const std::string& vehicle_id);

/// What one vehicle's entry reports.
struct VehicleHealth {
  std::string vehicle_id;
  service::Counters counters;
  std::uint32_t mission_id = 0;                    ///< 0: no mission yet
  std::optional<msg::YawRateReference> reference;  ///< the last one published
  std::optional<msg::CurrentEstimate> estimate;    ///< while estimating
  /// The process's DDS events (the same in every entry, as in Status).
  dds::DdsEventTotals events;
};

/// The level a reference's status gives a vehicle: ERROR for kFailed, WARN
/// for a fallback or stale odometry, else OK.
msg::ros2::DiagnosticLevel level_of(msg::SolverStatus status);

/// Level: ERROR for a failed solve (SolverStatus kFailed), WARN for a
/// fallback or stale odometry, else OK; the message says what the vehicle
/// does ("line 3", "mission complete", "no mission", or the fault).
msg::ros2::DiagnosticStatus vehicle_status(const VehicleHealth& health);
/// The process's entry: the totals and the participant's DDS `events`
/// (incompatible_qos, incompatible_qos_last, liveliness_lost), level WARN
/// while `degraded` or after an incompatible QoS.
msg::ros2::DiagnosticStatus process_status(const service::Counters& total, bool degraded,
                                           const dds::DdsEventTotals& events = {});

/// "ok", "warn", "error", "stale" for a DiagnosticStatus.level, else "unknown".
const char* level_name(std::uint8_t level);

/// The value of `key` in `status`, if present.
std::optional<std::string> value_of(const msg::ros2::DiagnosticStatus& status,
                                    const std::string& key);

}  // namespace mpcg::ros2
