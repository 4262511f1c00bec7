#include "cyclone_convert.hpp"

#include <cstring>
#include <string>

#include "dispatch.hpp"
#include "mpcg/dds/topics.hpp"

namespace mpcg::dds::detail {

// The generated code and the plain mirrors must agree.
static_assert(mpcg_VEHICLE_ID_MAX == msg::kVehicleIdMax);
static_assert(mpcg_PROCESS_NAME_MAX == msg::kProcessNameMax);
static_assert(mpcg_STATUS_TEXT_MAX == msg::kStatusTextMax);
static_assert(mpcg_MAX_WAYPOINTS == msg::kMaxWaypoints);
static_assert(mpcg_MAX_HORIZON_POINTS == msg::kMaxHorizonPoints);
static_assert(sizeof(mpcg_NavState::vehicle_id) == msg::kVehicleIdMax + 1);
static_assert(sizeof(mpcg_Status::process) == msg::kProcessNameMax + 1);
static_assert(sizeof(mpcg_Status::text) == msg::kStatusTextMax + 1);
static_assert(same_text(mpcg_TOPIC_NAV_STATE, kTopicNavState));
static_assert(same_text(mpcg_TOPIC_MISSION, kTopicMission));
static_assert(same_text(mpcg_TOPIC_GUIDANCE_CONFIG, kTopicGuidanceConfig));
static_assert(same_text(mpcg_TOPIC_YAW_RATE_REFERENCE, kTopicYawRateReference));
static_assert(same_text(mpcg_TOPIC_ACTUATOR_COMMAND, kTopicActuatorCommand));
static_assert(same_text(mpcg_TOPIC_STATUS, kTopicStatus));
static_assert(mpcg_NAV_SOURCE_FILTER == static_cast<int>(msg::NavSource::kFilter));
static_assert(mpcg_MISSION_KIND_LAWNMOWER == static_cast<int>(msg::MissionKind::kLawnmower));
static_assert(mpcg_GUIDANCE_LAW_LOS == static_cast<int>(msg::GuidanceLaw::kLos));
static_assert(mpcg_PREDICTION_MODEL_SIN == static_cast<int>(msg::PredictionModel::kSin));
static_assert(mpcg_HORIZON_MODE_CONTROL_HORIZON ==
              static_cast<int>(msg::HorizonMode::kControlHorizon));
static_assert(mpcg_SOLVER_STATUS_FAILED == static_cast<int>(msg::SolverStatus::kFailed));
static_assert(mpcg_ACTUATOR_MODE_SAFE_HOLD == static_cast<int>(msg::ActuatorMode::kSafeHold));
static_assert(mpcg_PROCESS_STATE_FAILED == static_cast<int>(msg::ProcessState::kFailed));

namespace {

/// `in` fits (validate_bounds ran); the array is zero-filled first.
template <std::size_t N>
void copy_string(const std::string& in, char (&out)[N]) {
  std::memset(out, 0, N);
  std::memcpy(out, in.data(), std::min(in.size(), N - 1));
}

template <std::size_t N>
std::string read_string(const char (&in)[N]) {
  std::size_t length = 0;
  while (length < N && in[length] != '\0') ++length;
  return std::string(in, length);
}

mpcg_Time to_c(const msg::Time& in) {
  return mpcg_Time{in.sec, in.nanosec};
}
msg::Time from_c(const mpcg_Time& in) {
  return msg::Time{in.sec, in.nanosec};
}

template <class CEnum, class Enum>
CEnum to_c_enum(Enum value) {
  return static_cast<CEnum>(static_cast<std::uint32_t>(value));
}

template <class Enum, class CEnum>
Enum from_c_enum(CEnum value) {
  return static_cast<Enum>(static_cast<std::uint32_t>(value));
}

}  // namespace

void to_c(const msg::NavState& in, mpcg_NavState& out, CycloneScratch& /*scratch*/) {
  copy_string(in.vehicle_id, out.vehicle_id);
  out.stamp = to_c(in.stamp);
  out.seq = in.seq;
  out.x = in.x;
  out.y = in.y;
  out.psi = in.psi;
  out.u = in.u;
  out.r = in.r;
  out.depth = in.depth;
  out.source = to_c_enum<mpcg_NavSource>(in.source);
  out.quality = in.quality;
}

void from_c(const mpcg_NavState& in, msg::NavState& out) {
  out.vehicle_id = read_string(in.vehicle_id);
  out.stamp = from_c(in.stamp);
  out.seq = in.seq;
  out.x = in.x;
  out.y = in.y;
  out.psi = in.psi;
  out.u = in.u;
  out.r = in.r;
  out.depth = in.depth;
  out.source = from_c_enum<msg::NavSource>(in.source);
  out.quality = in.quality;
}

void to_c(const msg::Mission& in, mpcg_Mission& out, CycloneScratch& scratch) {
  copy_string(in.vehicle_id, out.vehicle_id);
  out.mission_id = in.mission_id;
  out.kind = to_c_enum<mpcg_MissionKind>(in.kind);
  scratch.points.clear();
  for (const auto& p : in.waypoints) scratch.points.push_back(mpcg_Point2{p.x, p.y});
  out.waypoints._length = static_cast<std::uint32_t>(scratch.points.size());
  out.waypoints._maximum = out.waypoints._length;
  out.waypoints._buffer = scratch.points.empty() ? nullptr : scratch.points.data();
  out.waypoints._release = false;
  out.lawnmower.origin = mpcg_Point2{in.lawnmower.origin.x, in.lawnmower.origin.y};
  out.lawnmower.heading = in.lawnmower.heading;
  out.lawnmower.leg_length = in.lawnmower.leg_length;
  out.lawnmower.spacing = in.lawnmower.spacing;
  out.lawnmower.legs = in.lawnmower.legs;
  out.surge_speed = in.surge_speed;
  out.guidance_law = to_c_enum<mpcg_GuidanceLaw>(in.guidance_law);
  out.switch_distance = in.switch_distance;
}

void from_c(const mpcg_Mission& in, msg::Mission& out) {
  out.vehicle_id = read_string(in.vehicle_id);
  out.mission_id = in.mission_id;
  out.kind = from_c_enum<msg::MissionKind>(in.kind);
  out.waypoints.clear();
  out.waypoints.reserve(in.waypoints._length);
  for (std::uint32_t i = 0; i < in.waypoints._length; ++i) {
    out.waypoints.push_back(msg::Point2{in.waypoints._buffer[i].x, in.waypoints._buffer[i].y});
  }
  out.lawnmower.origin = msg::Point2{in.lawnmower.origin.x, in.lawnmower.origin.y};
  out.lawnmower.heading = in.lawnmower.heading;
  out.lawnmower.leg_length = in.lawnmower.leg_length;
  out.lawnmower.spacing = in.lawnmower.spacing;
  out.lawnmower.legs = in.lawnmower.legs;
  out.surge_speed = in.surge_speed;
  out.guidance_law = from_c_enum<msg::GuidanceLaw>(in.guidance_law);
  out.switch_distance = in.switch_distance;
}

void to_c(const msg::GuidanceConfig& in, mpcg_GuidanceConfig& out, CycloneScratch& /*scratch*/) {
  copy_string(in.vehicle_id, out.vehicle_id);
  out.config_id = in.config_id;
  out.Tp = in.Tp;
  out.Nsteps = in.Nsteps;
  out.horizon_mode = to_c_enum<mpcg_HorizonMode>(in.horizon_mode);
  out.Ts = in.Ts;
  out.model = to_c_enum<mpcg_PredictionModel>(in.model);
  out.use_dint = in.use_dint;
  out.Kd = in.Kd;
  out.Kbeta = in.Kbeta;
  out.Kdint = in.Kdint;
  out.r_max = in.r_max;
  out.beta_bound = in.beta_bound;
  out.nu_hat = in.nu_hat;
  out.collocation_degree = in.collocation_degree;
  out.elements_per_interval = in.elements_per_interval;
  out.max_solve_time = in.max_solve_time;
  out.tol = in.tol;
  out.acceptable_tol = in.acceptable_tol;
  out.max_iter = in.max_iter;
  out.d_int_zone = in.d_int_zone;
}

void from_c(const mpcg_GuidanceConfig& in, msg::GuidanceConfig& out) {
  out.vehicle_id = read_string(in.vehicle_id);
  out.config_id = in.config_id;
  out.Tp = in.Tp;
  out.Nsteps = in.Nsteps;
  out.horizon_mode = from_c_enum<msg::HorizonMode>(in.horizon_mode);
  out.Ts = in.Ts;
  out.model = from_c_enum<msg::PredictionModel>(in.model);
  out.use_dint = in.use_dint;
  out.Kd = in.Kd;
  out.Kbeta = in.Kbeta;
  out.Kdint = in.Kdint;
  out.r_max = in.r_max;
  out.beta_bound = in.beta_bound;
  out.nu_hat = in.nu_hat;
  out.collocation_degree = in.collocation_degree;
  out.elements_per_interval = in.elements_per_interval;
  out.max_solve_time = in.max_solve_time;
  out.tol = in.tol;
  out.acceptable_tol = in.acceptable_tol;
  out.max_iter = in.max_iter;
  out.d_int_zone = in.d_int_zone;
}

void to_c(const msg::YawRateReference& in, mpcg_YawRateReference& out, CycloneScratch& scratch) {
  copy_string(in.vehicle_id, out.vehicle_id);
  out.stamp = to_c(in.stamp);
  out.seq = in.seq;
  out.mission_id = in.mission_id;
  out.guidance_law = to_c_enum<mpcg_GuidanceLaw>(in.guidance_law);
  out.r_ref = in.r_ref;
  out.u_ref = in.u_ref;
  out.psi_ref = in.psi_ref;
  out.active_line = in.active_line;
  out.mission_complete = in.mission_complete;
  out.d = in.d;
  out.beta = in.beta;
  out.d_int = in.d_int;
  out.solver_status = to_c_enum<mpcg_SolverStatus>(in.solver_status);
  out.iterations = in.iterations;
  out.solve_time = in.solve_time;
  scratch.horizon.clear();
  for (const auto& p : in.horizon)
    scratch.horizon.push_back(mpcg_HorizonPoint{p.t, p.d, p.beta, p.r});
  out.horizon._length = static_cast<std::uint32_t>(scratch.horizon.size());
  out.horizon._maximum = out.horizon._length;
  out.horizon._buffer = scratch.horizon.empty() ? nullptr : scratch.horizon.data();
  out.horizon._release = false;
}

void from_c(const mpcg_YawRateReference& in, msg::YawRateReference& out) {
  out.vehicle_id = read_string(in.vehicle_id);
  out.stamp = from_c(in.stamp);
  out.seq = in.seq;
  out.mission_id = in.mission_id;
  out.guidance_law = from_c_enum<msg::GuidanceLaw>(in.guidance_law);
  out.r_ref = in.r_ref;
  out.u_ref = in.u_ref;
  out.psi_ref = in.psi_ref;
  out.active_line = in.active_line;
  out.mission_complete = in.mission_complete;
  out.d = in.d;
  out.beta = in.beta;
  out.d_int = in.d_int;
  out.solver_status = from_c_enum<msg::SolverStatus>(in.solver_status);
  out.iterations = in.iterations;
  out.solve_time = in.solve_time;
  out.horizon.clear();
  out.horizon.reserve(in.horizon._length);
  for (std::uint32_t i = 0; i < in.horizon._length; ++i) {
    const mpcg_HorizonPoint& p = in.horizon._buffer[i];
    out.horizon.push_back(msg::HorizonPoint{p.t, p.d, p.beta, p.r});
  }
}

void to_c(const msg::ActuatorCommand& in, mpcg_ActuatorCommand& out, CycloneScratch& /*scratch*/) {
  copy_string(in.vehicle_id, out.vehicle_id);
  out.stamp = to_c(in.stamp);
  out.seq = in.seq;
  out.surge_speed = in.surge_speed;
  out.yaw_rate = in.yaw_rate;
  out.surge_force = in.surge_force;
  out.yaw_torque = in.yaw_torque;
  out.mode = to_c_enum<mpcg_ActuatorMode>(in.mode);
}

void from_c(const mpcg_ActuatorCommand& in, msg::ActuatorCommand& out) {
  out.vehicle_id = read_string(in.vehicle_id);
  out.stamp = from_c(in.stamp);
  out.seq = in.seq;
  out.surge_speed = in.surge_speed;
  out.yaw_rate = in.yaw_rate;
  out.surge_force = in.surge_force;
  out.yaw_torque = in.yaw_torque;
  out.mode = from_c_enum<msg::ActuatorMode>(in.mode);
}

void to_c(const msg::Status& in, mpcg_Status& out, CycloneScratch& /*scratch*/) {
  copy_string(in.vehicle_id, out.vehicle_id);
  copy_string(in.process, out.process);
  out.stamp = to_c(in.stamp);
  out.state = to_c_enum<mpcg_ProcessState>(in.state);
  out.rejected_messages = in.rejected_messages;
  out.deadline_misses = in.deadline_misses;
  out.solver_failures = in.solver_failures;
  out.published = in.published;
  out.received = in.received;
  copy_string(in.text, out.text);
}

void from_c(const mpcg_Status& in, msg::Status& out) {
  out.vehicle_id = read_string(in.vehicle_id);
  out.process = read_string(in.process);
  out.stamp = from_c(in.stamp);
  out.state = from_c_enum<msg::ProcessState>(in.state);
  out.rejected_messages = in.rejected_messages;
  out.deadline_misses = in.deadline_misses;
  out.solver_failures = in.solver_failures;
  out.published = in.published;
  out.received = in.received;
  out.text = read_string(in.text);
}

}  // namespace mpcg::dds::detail
