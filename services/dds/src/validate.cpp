#include "mpcg/dds/validate.hpp"

#include <cstdint>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::dds {
namespace {

void check_string(const std::string& field, const std::string& value, std::size_t bound) {
  if (value.size() > bound) {
    throw InputError(field, "has " + std::to_string(value.size()) + " characters, at most " +
                                std::to_string(bound) + " allowed");
  }
  if (value.find('\0') != std::string::npos) {
    throw InputError(field, "must not contain a NUL character");
  }
}

template <class Vector>
void check_sequence(const std::string& field, const Vector& value, std::size_t bound) {
  if (value.size() > bound) {
    throw InputError(field, "has " + std::to_string(value.size()) + " elements, at most " +
                                std::to_string(bound) + " allowed");
  }
}

/// `last` is the enum's last enumerator.
template <class Enum>
void check_enum(const std::string& field, Enum value, Enum last) {
  const auto raw = static_cast<std::uint32_t>(value);
  if (raw > static_cast<std::uint32_t>(last)) {
    throw InputError(field, "enum value " + std::to_string(raw) + " out of range 0.." +
                                std::to_string(static_cast<std::uint32_t>(last)));
  }
}

void check_time(const std::string& field, const msg::Time& time) {
  if (time.nanosec > 999999999u) {
    throw InputError(field + ".nanosec", "must be < 1e9, got " + std::to_string(time.nanosec));
  }
}

}  // namespace

void validate_bounds(const msg::NavState& s) {
  check_string("NavState.vehicle_id", s.vehicle_id, msg::kVehicleIdMax);
  check_time("NavState.stamp", s.stamp);
  check_enum("NavState.source", s.source, msg::NavSource::kFilter);
}

void validate_bounds(const msg::Mission& s) {
  check_string("Mission.vehicle_id", s.vehicle_id, msg::kVehicleIdMax);
  check_enum("Mission.kind", s.kind, msg::MissionKind::kLawnmower);
  check_sequence("Mission.waypoints", s.waypoints, msg::kMaxWaypoints);
  check_enum("Mission.guidance_law", s.guidance_law, msg::GuidanceLaw::kLos);
}

void validate_bounds(const msg::GuidanceConfig& s) {
  check_string("GuidanceConfig.vehicle_id", s.vehicle_id, msg::kVehicleIdMax);
  check_enum("GuidanceConfig.horizon_mode", s.horizon_mode, msg::HorizonMode::kControlHorizon);
  check_enum("GuidanceConfig.model", s.model, msg::PredictionModel::kSin);
}

void validate_bounds(const msg::YawRateReference& s) {
  check_string("YawRateReference.vehicle_id", s.vehicle_id, msg::kVehicleIdMax);
  check_time("YawRateReference.stamp", s.stamp);
  check_enum("YawRateReference.guidance_law", s.guidance_law, msg::GuidanceLaw::kLos);
  check_enum("YawRateReference.solver_status", s.solver_status, msg::SolverStatus::kFailed);
  check_sequence("YawRateReference.horizon", s.horizon, msg::kMaxHorizonPoints);
}

void validate_bounds(const msg::ActuatorCommand& s) {
  check_string("ActuatorCommand.vehicle_id", s.vehicle_id, msg::kVehicleIdMax);
  check_time("ActuatorCommand.stamp", s.stamp);
  check_enum("ActuatorCommand.mode", s.mode, msg::ActuatorMode::kSafeHold);
}

void validate_bounds(const msg::CurrentEstimate& s) {
  check_string("CurrentEstimate.vehicle_id", s.vehicle_id, msg::kVehicleIdMax);
  check_time("CurrentEstimate.stamp", s.stamp);
}

void validate_bounds(const msg::Status& s) {
  check_string("Status.vehicle_id", s.vehicle_id, msg::kVehicleIdMax);
  check_string("Status.process", s.process, msg::kProcessNameMax);
  check_time("Status.stamp", s.stamp);
  check_enum("Status.state", s.state, msg::ProcessState::kFailed);
  check_string("Status.text", s.text, msg::kStatusTextMax);
  check_string("Status.incompatible_qos_last", s.incompatible_qos_last, msg::kStatusQosLastMax);
}

namespace {

void check_header(const std::string& field, const msg::ros2::Header& header) {
  if (header.stamp.nanosec > 999999999u) {
    throw InputError(field + ".stamp.nanosec",
                     "must be < 1e9, got " + std::to_string(header.stamp.nanosec));
  }
  check_string(field + ".frame_id", header.frame_id, msg::ros2::kMaxStringLength);
}

}  // namespace

const char* path_too_long_reason() {
  static const std::string reason =
      "Path.poses: more than " + std::to_string(msg::ros2::kMaxPathPoses) + " poses";
  return reason.c_str();
}

const char* diagnostics_too_long_reason() {
  static const std::string reason = "DiagnosticArray.status: more than " +
                                    std::to_string(msg::ros2::kMaxDiagnosticStatuses) + " entries";
  return reason.c_str();
}

void validate_bounds(const msg::ros2::Odometry& s) {
  check_header("Odometry.header", s.header);
  check_string("Odometry.child_frame_id", s.child_frame_id, msg::ros2::kMaxStringLength);
}

void validate_bounds(const msg::ros2::Path& s) {
  check_header("Path.header", s.header);
  check_sequence("Path.poses", s.poses, msg::ros2::kMaxPathPoses);
  for (std::size_t i = 0; i < s.poses.size(); ++i) {
    check_header("Path.poses[" + std::to_string(i) + "].header", s.poses[i].header);
  }
}

void validate_bounds(const msg::ros2::Twist& /*sample*/) {}

void validate_bounds(const msg::ros2::Wrench& /*sample*/) {}

void validate_bounds(const msg::ros2::DiagnosticArray& s) {
  using msg::ros2::kMaxStringLength;
  check_header("DiagnosticArray.header", s.header);
  check_sequence("DiagnosticArray.status", s.status, msg::ros2::kMaxDiagnosticStatuses);
  for (std::size_t i = 0; i < s.status.size(); ++i) {
    const msg::ros2::DiagnosticStatus& status = s.status[i];
    const std::string field = "DiagnosticArray.status[" + std::to_string(i) + "]";
    check_enum(field + ".level", static_cast<msg::ros2::DiagnosticLevel>(status.level),
               msg::ros2::DiagnosticLevel::kStale);
    check_string(field + ".name", status.name, kMaxStringLength);
    check_string(field + ".message", status.message, kMaxStringLength);
    check_string(field + ".hardware_id", status.hardware_id, kMaxStringLength);
    check_sequence(field + ".values", status.values, msg::ros2::kMaxDiagnosticValues);
    for (std::size_t j = 0; j < status.values.size(); ++j) {
      const std::string value = field + ".values[" + std::to_string(j) + "]";
      check_string(value + ".key", status.values[j].key, kMaxStringLength);
      check_string(value + ".value", status.values[j].value, kMaxStringLength);
    }
  }
}

}  // namespace mpcg::dds
