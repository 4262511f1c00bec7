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

bool operator==(const Time& a, const Time& b) {
  return a.sec == b.sec && a.nanosec == b.nanosec;
}

bool operator==(const Point2& a, const Point2& b) {
  return a.x == b.x && a.y == b.y;
}

bool operator==(const LawnmowerPattern& a, const LawnmowerPattern& b) {
  return a.origin == b.origin && a.heading == b.heading && a.leg_length == b.leg_length &&
         a.spacing == b.spacing && a.legs == b.legs;
}

bool operator==(const HorizonPoint& a, const HorizonPoint& b) {
  return a.t == b.t && a.d == b.d && a.beta == b.beta && a.r == b.r;
}

bool operator==(const NavState& a, const NavState& b) {
  return a.vehicle_id == b.vehicle_id && a.stamp == b.stamp && a.seq == b.seq && a.x == b.x &&
         a.y == b.y && a.psi == b.psi && a.u == b.u && a.r == b.r && a.depth == b.depth &&
         a.source == b.source && a.quality == b.quality;
}

bool operator==(const Mission& a, const Mission& b) {
  return a.vehicle_id == b.vehicle_id && a.mission_id == b.mission_id && a.kind == b.kind &&
         a.waypoints == b.waypoints && a.lawnmower == b.lawnmower &&
         a.surge_speed == b.surge_speed && a.guidance_law == b.guidance_law &&
         a.switch_distance == b.switch_distance;
}

bool operator==(const GuidanceConfig& a, const GuidanceConfig& b) {
  return a.vehicle_id == b.vehicle_id && a.config_id == b.config_id && a.Tp == b.Tp &&
         a.Nsteps == b.Nsteps && a.horizon_mode == b.horizon_mode && a.Ts == b.Ts &&
         a.model == b.model && a.use_dint == b.use_dint && a.Kd == b.Kd && a.Kbeta == b.Kbeta &&
         a.Kdint == b.Kdint && a.r_max == b.r_max && a.beta_bound == b.beta_bound &&
         a.nu_hat == b.nu_hat && a.collocation_degree == b.collocation_degree &&
         a.elements_per_interval == b.elements_per_interval &&
         a.max_solve_time == b.max_solve_time && a.tol == b.tol &&
         a.acceptable_tol == b.acceptable_tol && a.max_iter == b.max_iter &&
         a.d_int_zone == b.d_int_zone;
}

bool operator==(const YawRateReference& a, const YawRateReference& b) {
  return a.vehicle_id == b.vehicle_id && a.stamp == b.stamp && a.seq == b.seq &&
         a.mission_id == b.mission_id && a.guidance_law == b.guidance_law && a.r_ref == b.r_ref &&
         a.u_ref == b.u_ref && a.psi_ref == b.psi_ref && a.active_line == b.active_line &&
         a.mission_complete == b.mission_complete && a.d == b.d && a.beta == b.beta &&
         a.d_int == b.d_int && a.solver_status == b.solver_status && a.iterations == b.iterations &&
         a.solve_time == b.solve_time && a.horizon == b.horizon;
}

bool operator==(const ActuatorCommand& a, const ActuatorCommand& b) {
  return a.vehicle_id == b.vehicle_id && a.stamp == b.stamp && a.seq == b.seq &&
         a.surge_speed == b.surge_speed && a.yaw_rate == b.yaw_rate &&
         a.surge_force == b.surge_force && a.yaw_torque == b.yaw_torque && a.mode == b.mode;
}

bool operator==(const Status& a, const Status& b) {
  return a.vehicle_id == b.vehicle_id && a.process == b.process && a.stamp == b.stamp &&
         a.state == b.state && a.rejected_messages == b.rejected_messages &&
         a.deadline_misses == b.deadline_misses && a.solver_failures == b.solver_failures &&
         a.published == b.published && a.received == b.received && a.text == b.text;
}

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
