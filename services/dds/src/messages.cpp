#include "mpcg/dds/messages.hpp"

#include <cmath>

namespace mpcg::msg {

Time Time::from_seconds(double seconds) {
  const double whole = std::floor(seconds);
  auto sec = static_cast<std::int64_t>(whole);
  auto nanosec = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  if (nanosec >= 1000000000) {
    ++sec;
    nanosec -= 1000000000;
  }
  return Time{sec, static_cast<std::uint32_t>(nanosec)};
}

// Every listed member, so that a changed message never compares equal to
// the one before it.
#define MPCG_MSG_EQUAL_FIELD(name) &&a.name == b.name
#define MPCG_MSG_DEFINE_EQUALITY(Struct, FIELDS)      \
  bool operator==(const Struct& a, const Struct& b) { \
    return true FIELDS(MPCG_MSG_EQUAL_FIELD);         \
  }
MPCG_MSG_DEFINE_EQUALITY(Time, MPCG_MSG_TIME_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(Point2, MPCG_MSG_POINT2_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(LawnmowerPattern, MPCG_MSG_LAWNMOWER_PATTERN_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(HorizonPoint, MPCG_MSG_HORIZON_POINT_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(NavState, MPCG_MSG_NAV_STATE_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(Mission, MPCG_MSG_MISSION_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(GuidanceConfig, MPCG_MSG_GUIDANCE_CONFIG_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(YawRateReference, MPCG_MSG_YAW_RATE_REFERENCE_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(ActuatorCommand, MPCG_MSG_ACTUATOR_COMMAND_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(CurrentEstimatorConfig, MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(CurrentEstimate, MPCG_MSG_CURRENT_ESTIMATE_FIELDS)
MPCG_MSG_DEFINE_EQUALITY(Status, MPCG_MSG_STATUS_FIELDS)
#undef MPCG_MSG_DEFINE_EQUALITY
#undef MPCG_MSG_EQUAL_FIELD

const char* to_string(NavSource value) {
  switch (value) {
    case NavSource::kSimulator:
      return "simulator";
    case NavSource::kGps:
      return "gps";
    case NavSource::kUsbl:
      return "usbl";
    case NavSource::kFilter:
      return "filter";
  }
  return "unknown";
}

const char* to_string(MissionKind value) {
  switch (value) {
    case MissionKind::kWaypoints:
      return "waypoints";
    case MissionKind::kLawnmower:
      return "lawnmower";
  }
  return "unknown";
}

const char* to_string(PredictionModel value) {
  switch (value) {
    case PredictionModel::kLinear:
      return "linear";
    case PredictionModel::kSin:
      return "sin";
  }
  return "unknown";
}

const char* to_string(HorizonMode value) {
  switch (value) {
    case HorizonMode::kAcado:
      return "acado";
    case HorizonMode::kControlHorizon:
      return "control-horizon";
  }
  return "unknown";
}

const char* to_string(SolverStatus value) {
  switch (value) {
    case SolverStatus::kOk:
      return "ok";
    case SolverStatus::kAcceptable:
      return "acceptable";
    case SolverStatus::kFallbackShifted:
      return "fallback-shifted";
    case SolverStatus::kFallbackSaturated:
      return "fallback-saturated";
    case SolverStatus::kNotUsed:
      return "not-used";
    case SolverStatus::kStaleNav:
      return "stale-nav";
    case SolverStatus::kIdle:
      return "idle";
    case SolverStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

const char* to_string(ActuatorMode value) {
  switch (value) {
    case ActuatorMode::kIdle:
      return "idle";
    case ActuatorMode::kTracking:
      return "tracking";
    case ActuatorMode::kSafeHold:
      return "safe-hold";
  }
  return "unknown";
}

const char* to_string(ProcessState value) {
  switch (value) {
    case ProcessState::kStarting:
      return "starting";
    case ProcessState::kRunning:
      return "running";
    case ProcessState::kDegraded:
      return "degraded";
    case ProcessState::kStopping:
      return "stopping";
    case ProcessState::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace mpcg::msg
