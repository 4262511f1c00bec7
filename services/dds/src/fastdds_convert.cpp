#include "fastdds_convert.hpp"

#include <string>
#include <type_traits>

#include "dispatch.hpp"
#include "mpcg/dds/topics.hpp"

namespace mpcg::dds::detail {

static_assert(::mpcg::VEHICLE_ID_MAX == msg::kVehicleIdMax);
static_assert(::mpcg::PROCESS_NAME_MAX == msg::kProcessNameMax);
static_assert(::mpcg::STATUS_TEXT_MAX == msg::kStatusTextMax);
static_assert(::mpcg::MAX_WAYPOINTS == msg::kMaxWaypoints);
static_assert(::mpcg::MAX_HORIZON_POINTS == msg::kMaxHorizonPoints);
// The IDL's string bounds are literals (a fastddsgen 2.3 bug); tie them here.
static_assert(std::decay_t<decltype(::mpcg::NavState().vehicle_id())>::max_size ==
              msg::kVehicleIdMax);
static_assert(std::decay_t<decltype(::mpcg::Status().process())>::max_size == msg::kProcessNameMax);
static_assert(std::decay_t<decltype(::mpcg::Status().text())>::max_size == msg::kStatusTextMax);
static_assert(::mpcg::NAV_SOURCE_FILTER == static_cast<std::uint32_t>(msg::NavSource::kFilter));
static_assert(::mpcg::MISSION_KIND_LAWNMOWER ==
              static_cast<std::uint32_t>(msg::MissionKind::kLawnmower));
static_assert(::mpcg::GUIDANCE_LAW_LOS == static_cast<std::uint32_t>(msg::GuidanceLaw::kLos));
static_assert(::mpcg::PREDICTION_MODEL_SIN ==
              static_cast<std::uint32_t>(msg::PredictionModel::kSin));
static_assert(::mpcg::HORIZON_MODE_CONTROL_HORIZON ==
              static_cast<std::uint32_t>(msg::HorizonMode::kControlHorizon));
static_assert(::mpcg::SOLVER_STATUS_FAILED ==
              static_cast<std::uint32_t>(msg::SolverStatus::kFailed));
static_assert(::mpcg::ACTUATOR_MODE_SAFE_HOLD ==
              static_cast<std::uint32_t>(msg::ActuatorMode::kSafeHold));
static_assert(::mpcg::PROCESS_STATE_FAILED ==
              static_cast<std::uint32_t>(msg::ProcessState::kFailed));

namespace {

::mpcg::Time to_fast(const msg::Time& in) {
  ::mpcg::Time out;
  out.sec(in.sec);
  out.nanosec(in.nanosec);
  return out;
}

msg::Time from_fast(const ::mpcg::Time& in) {
  return msg::Time{in.sec(), in.nanosec()};
}

::mpcg::Point2 to_fast(const msg::Point2& in) {
  ::mpcg::Point2 out;
  out.x(in.x);
  out.y(in.y);
  return out;
}

msg::Point2 from_fast(const ::mpcg::Point2& in) {
  return msg::Point2{in.x(), in.y()};
}

template <class FixedString>
std::string read_string(const FixedString& in) {
  return std::string(in.c_str(), in.size());
}

template <class GeneratedEnum, class Enum>
GeneratedEnum to_fast_enum(Enum value) {
  return static_cast<GeneratedEnum>(static_cast<std::uint32_t>(value));
}

template <class Enum, class GeneratedEnum>
Enum from_fast_enum(GeneratedEnum value) {
  return static_cast<Enum>(static_cast<std::uint32_t>(value));
}

}  // namespace

void to_fast(const msg::NavState& in, ::mpcg::NavState& out) {
  out.vehicle_id() = in.vehicle_id;
  out.stamp(to_fast(in.stamp));
  out.seq(in.seq);
  out.x(in.x);
  out.y(in.y);
  out.psi(in.psi);
  out.u(in.u);
  out.r(in.r);
  out.depth(in.depth);
  out.source(to_fast_enum<::mpcg::NavSource>(in.source));
  out.quality(in.quality);
}

void from_fast(const ::mpcg::NavState& in, msg::NavState& out) {
  out.vehicle_id = read_string(in.vehicle_id());
  out.stamp = from_fast(in.stamp());
  out.seq = in.seq();
  out.x = in.x();
  out.y = in.y();
  out.psi = in.psi();
  out.u = in.u();
  out.r = in.r();
  out.depth = in.depth();
  out.source = from_fast_enum<msg::NavSource>(in.source());
  out.quality = in.quality();
}

void to_fast(const msg::Mission& in, ::mpcg::Mission& out) {
  out.vehicle_id() = in.vehicle_id;
  out.mission_id(in.mission_id);
  out.kind(to_fast_enum<::mpcg::MissionKind>(in.kind));
  out.waypoints().clear();
  out.waypoints().reserve(in.waypoints.size());
  for (const auto& p : in.waypoints) out.waypoints().push_back(to_fast(p));
  ::mpcg::LawnmowerPattern pattern;
  pattern.origin(to_fast(in.lawnmower.origin));
  pattern.heading(in.lawnmower.heading);
  pattern.leg_length(in.lawnmower.leg_length);
  pattern.spacing(in.lawnmower.spacing);
  pattern.legs(in.lawnmower.legs);
  out.lawnmower(pattern);
  out.surge_speed(in.surge_speed);
  out.guidance_law(to_fast_enum<::mpcg::GuidanceLaw>(in.guidance_law));
  out.switch_distance(in.switch_distance);
}

void from_fast(const ::mpcg::Mission& in, msg::Mission& out) {
  out.vehicle_id = read_string(in.vehicle_id());
  out.mission_id = in.mission_id();
  out.kind = from_fast_enum<msg::MissionKind>(in.kind());
  out.waypoints.clear();
  out.waypoints.reserve(in.waypoints().size());
  for (const auto& p : in.waypoints()) out.waypoints.push_back(from_fast(p));
  const ::mpcg::LawnmowerPattern& pattern = in.lawnmower();
  out.lawnmower.origin = from_fast(pattern.origin());
  out.lawnmower.heading = pattern.heading();
  out.lawnmower.leg_length = pattern.leg_length();
  out.lawnmower.spacing = pattern.spacing();
  out.lawnmower.legs = pattern.legs();
  out.surge_speed = in.surge_speed();
  out.guidance_law = from_fast_enum<msg::GuidanceLaw>(in.guidance_law());
  out.switch_distance = in.switch_distance();
}

void to_fast(const msg::GuidanceConfig& in, ::mpcg::GuidanceConfig& out) {
  out.vehicle_id() = in.vehicle_id;
  out.config_id(in.config_id);
  out.Tp(in.Tp);
  out.Nsteps(in.Nsteps);
  out.horizon_mode(to_fast_enum<::mpcg::HorizonMode>(in.horizon_mode));
  out.Ts(in.Ts);
  out.model(to_fast_enum<::mpcg::PredictionModel>(in.model));
  out.use_dint(in.use_dint);
  out.Kd(in.Kd);
  out.Kbeta(in.Kbeta);
  out.Kdint(in.Kdint);
  out.r_max(in.r_max);
  out.beta_bound(in.beta_bound);
  out.nu_hat(in.nu_hat);
  out.collocation_degree(in.collocation_degree);
  out.elements_per_interval(in.elements_per_interval);
  out.max_solve_time(in.max_solve_time);
  out.tol(in.tol);
  out.acceptable_tol(in.acceptable_tol);
  out.max_iter(in.max_iter);
  out.d_int_zone(in.d_int_zone);
}

void from_fast(const ::mpcg::GuidanceConfig& in, msg::GuidanceConfig& out) {
  out.vehicle_id = read_string(in.vehicle_id());
  out.config_id = in.config_id();
  out.Tp = in.Tp();
  out.Nsteps = in.Nsteps();
  out.horizon_mode = from_fast_enum<msg::HorizonMode>(in.horizon_mode());
  out.Ts = in.Ts();
  out.model = from_fast_enum<msg::PredictionModel>(in.model());
  out.use_dint = in.use_dint();
  out.Kd = in.Kd();
  out.Kbeta = in.Kbeta();
  out.Kdint = in.Kdint();
  out.r_max = in.r_max();
  out.beta_bound = in.beta_bound();
  out.nu_hat = in.nu_hat();
  out.collocation_degree = in.collocation_degree();
  out.elements_per_interval = in.elements_per_interval();
  out.max_solve_time = in.max_solve_time();
  out.tol = in.tol();
  out.acceptable_tol = in.acceptable_tol();
  out.max_iter = in.max_iter();
  out.d_int_zone = in.d_int_zone();
}

void to_fast(const msg::YawRateReference& in, ::mpcg::YawRateReference& out) {
  out.vehicle_id() = in.vehicle_id;
  out.stamp(to_fast(in.stamp));
  out.seq(in.seq);
  out.mission_id(in.mission_id);
  out.guidance_law(to_fast_enum<::mpcg::GuidanceLaw>(in.guidance_law));
  out.r_ref(in.r_ref);
  out.u_ref(in.u_ref);
  out.psi_ref(in.psi_ref);
  out.active_line(in.active_line);
  out.mission_complete(in.mission_complete);
  out.d(in.d);
  out.beta(in.beta);
  out.d_int(in.d_int);
  out.solver_status(to_fast_enum<::mpcg::SolverStatus>(in.solver_status));
  out.iterations(in.iterations);
  out.solve_time(in.solve_time);
  out.horizon().clear();
  out.horizon().reserve(in.horizon.size());
  for (const auto& p : in.horizon) {
    ::mpcg::HorizonPoint point;
    point.t(p.t);
    point.d(p.d);
    point.beta(p.beta);
    point.r(p.r);
    out.horizon().push_back(point);
  }
}

void from_fast(const ::mpcg::YawRateReference& in, msg::YawRateReference& out) {
  out.vehicle_id = read_string(in.vehicle_id());
  out.stamp = from_fast(in.stamp());
  out.seq = in.seq();
  out.mission_id = in.mission_id();
  out.guidance_law = from_fast_enum<msg::GuidanceLaw>(in.guidance_law());
  out.r_ref = in.r_ref();
  out.u_ref = in.u_ref();
  out.psi_ref = in.psi_ref();
  out.active_line = in.active_line();
  out.mission_complete = in.mission_complete();
  out.d = in.d();
  out.beta = in.beta();
  out.d_int = in.d_int();
  out.solver_status = from_fast_enum<msg::SolverStatus>(in.solver_status());
  out.iterations = in.iterations();
  out.solve_time = in.solve_time();
  out.horizon.clear();
  out.horizon.reserve(in.horizon().size());
  for (const auto& p : in.horizon()) {
    out.horizon.push_back(msg::HorizonPoint{p.t(), p.d(), p.beta(), p.r()});
  }
}

void to_fast(const msg::ActuatorCommand& in, ::mpcg::ActuatorCommand& out) {
  out.vehicle_id() = in.vehicle_id;
  out.stamp(to_fast(in.stamp));
  out.seq(in.seq);
  out.surge_speed(in.surge_speed);
  out.yaw_rate(in.yaw_rate);
  out.surge_force(in.surge_force);
  out.yaw_torque(in.yaw_torque);
  out.mode(to_fast_enum<::mpcg::ActuatorMode>(in.mode));
}

void from_fast(const ::mpcg::ActuatorCommand& in, msg::ActuatorCommand& out) {
  out.vehicle_id = read_string(in.vehicle_id());
  out.stamp = from_fast(in.stamp());
  out.seq = in.seq();
  out.surge_speed = in.surge_speed();
  out.yaw_rate = in.yaw_rate();
  out.surge_force = in.surge_force();
  out.yaw_torque = in.yaw_torque();
  out.mode = from_fast_enum<msg::ActuatorMode>(in.mode());
}

void to_fast(const msg::Status& in, ::mpcg::Status& out) {
  out.vehicle_id() = in.vehicle_id;
  out.process() = in.process;
  out.stamp(to_fast(in.stamp));
  out.state(to_fast_enum<::mpcg::ProcessState>(in.state));
  out.rejected_messages(in.rejected_messages);
  out.deadline_misses(in.deadline_misses);
  out.solver_failures(in.solver_failures);
  out.published(in.published);
  out.received(in.received);
  out.text() = in.text;
}

void from_fast(const ::mpcg::Status& in, msg::Status& out) {
  out.vehicle_id = read_string(in.vehicle_id());
  out.process = read_string(in.process());
  out.stamp = from_fast(in.stamp());
  out.state = from_fast_enum<msg::ProcessState>(in.state());
  out.rejected_messages = in.rejected_messages();
  out.deadline_misses = in.deadline_misses();
  out.solver_failures = in.solver_failures();
  out.published = in.published();
  out.received = in.received();
  out.text = read_string(in.text());
}

}  // namespace mpcg::dds::detail
