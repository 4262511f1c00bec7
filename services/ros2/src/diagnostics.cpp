#include "mpcg/ros2/diagnostics.hpp"

#include <cstdio>

namespace mpcg::ros2 {

namespace {

using msg::ros2::DiagnosticLevel;
using msg::ros2::DiagnosticStatus;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

/// Seconds to the nanosecond, without trailing zeros (epoch stamps have ten
/// digits before the point).
std::string seconds(const msg::Time& time) {
  char text[40];
  std::snprintf(text, sizeof text, "%lld.%09u", static_cast<long long>(time.sec), time.nanosec);
  std::string out = text;
  while (out.back() == '0') out.pop_back();
  if (out.back() == '.') out.pop_back();
  return out;
}

void add(DiagnosticStatus& status, const std::string& key, const std::string& value) {
  status.values.push_back({key, value.substr(0, msg::ros2::kMaxStringLength)});
}

void add_events(DiagnosticStatus& status, const dds::DdsEventTotals& events) {
  add(status, "incompatible_qos", std::to_string(events.incompatible_qos));
  add(status, "incompatible_qos_last",
      events.incompatible_qos > 0
          ? events.last_incompatible_topic + " " + events.last_incompatible_policy
          : "");
  add(status, "liveliness_lost", std::to_string(events.liveliness_lost));
}

void add_counters(DiagnosticStatus& status, const service::Counters& counters) {
  add(status, "deadline_misses", std::to_string(counters.deadline_misses));
  add(status, "rejected_messages", std::to_string(counters.rejected));
  add(status, "solver_failures", std::to_string(counters.solver_failures));
  add(status, "published", std::to_string(counters.published));
  add(status, "received", std::to_string(counters.received));
  add(status, "last_problem", counters.last_problem);
}

std::string activity(const VehicleHealth& health) {
  if (!health.reference) return health.mission_id == 0 ? "no mission" : "waiting for odometry";
  const msg::YawRateReference& ref = *health.reference;
  if (ref.mission_complete) return "mission complete";
  if (ref.solver_status == msg::SolverStatus::kStaleNav) return "odometry stale: safe reference";
  if (ref.solver_status == msg::SolverStatus::kFailed) return "guidance failed: safe reference";
  if (ref.solver_status == msg::SolverStatus::kIdle) return "idle";
  return "following segment " + std::to_string(ref.active_line);
}

}  // namespace

msg::ros2::DiagnosticLevel level_of(msg::SolverStatus status) {
  switch (status) {
    case msg::SolverStatus::kOk:
    case msg::SolverStatus::kAcceptable:
    case msg::SolverStatus::kNotUsed:
    case msg::SolverStatus::kIdle:
      return DiagnosticLevel::kOk;
    case msg::SolverStatus::kFallbackShifted:
    case msg::SolverStatus::kFallbackSaturated:
    case msg::SolverStatus::kStaleNav:
      return DiagnosticLevel::kWarn;
    case msg::SolverStatus::kFailed:
      return DiagnosticLevel::kError;
  }
  return DiagnosticLevel::kError;
}

std::string vehicle_diagnostic_name(const std::string& vehicle_id) {
  return std::string(kGuidanceDiagnosticName) + ": " + vehicle_id;
}

DiagnosticStatus vehicle_status(const VehicleHealth& health) {
  DiagnosticStatus status;
  status.name = vehicle_diagnostic_name(health.vehicle_id);
  status.hardware_id = health.vehicle_id;
  status.level = static_cast<std::uint8_t>(
      health.reference ? level_of(health.reference->solver_status) : DiagnosticLevel::kOk);
  status.message = activity(health);
  add(status, "mission_id", std::to_string(health.mission_id));
  const msg::YawRateReference* ref = health.reference ? &*health.reference : nullptr;
  add(status, "active_line", std::to_string(ref != nullptr ? ref->active_line : -1));
  add(status, "mission_complete", ref != nullptr && ref->mission_complete ? "true" : "false");
  add(status, "solver_status", ref != nullptr ? msg::to_string(ref->solver_status) : "none");
  add(status, "solve_time_ms", number(ref != nullptr ? ref->solve_time * 1e3 : 0.0));
  add(status, "iterations", std::to_string(ref != nullptr ? ref->iterations : 0));
  add(status, "last_stamp", ref != nullptr ? seconds(ref->stamp) : "0");
  add_counters(status, health.counters);
  add_events(status, health.events);
  if (health.estimate) {
    const msg::CurrentEstimate& e = *health.estimate;
    add(status, "current_x", number(e.nu_x));
    add(status, "current_y", number(e.nu_y));
    add(status, "current_sigma_x", number(e.sigma_x));
    add(status, "current_sigma_y", number(e.sigma_y));
    add(status, "current_valid", e.valid ? "true" : "false");
  }
  return status;
}

DiagnosticStatus process_status(const service::Counters& total, bool degraded,
                                const dds::DdsEventTotals& events) {
  DiagnosticStatus status;
  status.name = kGuidanceDiagnosticName;
  status.hardware_id = kGuidanceDiagnosticName;
  const bool incompatible = events.incompatible_qos > 0;
  status.level = static_cast<std::uint8_t>(degraded || incompatible ? DiagnosticLevel::kWarn
                                                                    : DiagnosticLevel::kOk);
  status.message = degraded       ? "a vehicle is on a fallback"
                   : incompatible ? "incompatible QoS: " + events.last_incompatible_topic + " " +
                                        events.last_incompatible_policy
                                  : "running";
  add_counters(status, total);
  add_events(status, events);
  return status;
}

const char* level_name(std::uint8_t level) {
  switch (static_cast<DiagnosticLevel>(level)) {
    case DiagnosticLevel::kOk:
      return "ok";
    case DiagnosticLevel::kWarn:
      return "warn";
    case DiagnosticLevel::kError:
      return "error";
    case DiagnosticLevel::kStale:
      return "stale";
  }
  return "unknown";
}

std::optional<std::string> value_of(const DiagnosticStatus& status, const std::string& key) {
  for (const msg::ros2::KeyValue& entry : status.values) {
    if (entry.key == key) return entry.value;
  }
  return std::nullopt;
}

}  // namespace mpcg::ros2
