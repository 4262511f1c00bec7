// Bound checks of the IDL: string lengths, sequence lengths and enum ranges.
// Writers call them before every write (fastddsgen code does not check
// bounds, and Cyclone drops an oversized sample on receipt); readers call
// them on every received sample and drop (and count) the bad ones.
//
// These are wire-format checks only. Semantic checks (finite numbers, a
// mission with two distinct waypoints, Tp > 0, ...) belong to the processes.
#pragma once

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/ros2_messages.hpp"

namespace mpcg::dds {

/// Each throws mpcg::InputError naming the field, e.g. "Mission.waypoints".
void validate_bounds(const msg::NavState& sample);
void validate_bounds(const msg::Mission& sample);
void validate_bounds(const msg::GuidanceConfig& sample);
void validate_bounds(const msg::YawRateReference& sample);
void validate_bounds(const msg::ActuatorCommand& sample);
void validate_bounds(const msg::Status& sample);
void validate_bounds(const msg::CurrentEstimate& sample);

/// The ROS 2 profile's: every string and sequence within the limits of
/// ros2_messages.hpp ("Path.poses", "Odometry.header.frame_id", ...),
/// nanosec < 1e9, a DiagnosticStatus level 0..3.
void validate_bounds(const msg::ros2::Odometry& sample);
/// The reasons of the samples the readers refuse before converting them
/// (static text, naming the field and the limit).
const char* path_too_long_reason();
const char* diagnostics_too_long_reason();
void validate_bounds(const msg::ros2::Path& sample);
void validate_bounds(const msg::ros2::Twist& sample);
void validate_bounds(const msg::ros2::Wrench& sample);
void validate_bounds(const msg::ros2::DiagnosticArray& sample);

}  // namespace mpcg::dds
