// Plain C++ mirrors of the IDL topic types (idl/mpcg.idl), field for field.
//
// These are what the processes and the algorithm code see: no vendor type
// ever leaves services/dds/src. Units are SI; frames as in
// mpcg/vehicle/vehicle.hpp (earth-fixed x/y in metres, psi in radians
// counter-clockwise from the x axis). Strings and sequences have the IDL's
// bounds; Writer<T>::write() rejects a sample that exceeds one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mpcg/guidance/guidance_settings.hpp"

// Each struct below is followed by MPCG_MSG_<STRUCT>_FIELDS(X), which calls
// X(member) for every member in declaration (and IDL) order: the one list
// that operator==, the vendor converters and the configuration checks
// expand, so that none of them can miss a member. A static_assert after each
// list fails the build when a member is added to a struct but not to its list.

namespace mpcg::msg {

namespace detail {

/// Converts to any member type, to count an aggregate's members.
struct AnyMember {
  template <class T>
  operator T&() const;  // NOLINT(google-explicit-constructor): only in decltype
};

template <std::size_t>
using AnyMemberAt = AnyMember;

template <class T, class Indices, class = void>
struct BraceInitializable : std::false_type {};
template <class T, std::size_t... I>
struct BraceInitializable<T, std::index_sequence<I...>,
                          std::void_t<decltype(T{AnyMemberAt<I>{}...})>> : std::true_type {};

/// True if the aggregate T has exactly N members: it takes N initializers
/// but not N + 1.
template <class T, std::size_t N>
inline constexpr bool kHasMembers = BraceInitializable<T, std::make_index_sequence<N>>::value &&
                                    !BraceInitializable<T, std::make_index_sequence<N + 1>>::value;

}  // namespace detail

/// Expands to `+ 1` per member, for the counts checked below.
#define MPCG_MSG_COUNT_FIELD(name) +1
#define MPCG_MSG_CHECK_FIELDS(Struct, FIELDS)                                             \
  static_assert(::mpcg::msg::detail::kHasMembers<Struct, 0 FIELDS(MPCG_MSG_COUNT_FIELD)>, \
                #Struct " has a member that " #FIELDS " does not list")

// Bounds: characters for strings (without the terminator), elements for
// sequences. The same numbers as the IDL constants (checked at compile time
// against both vendors' generated code).
inline constexpr std::size_t kVehicleIdMax = 32;
inline constexpr std::size_t kProcessNameMax = 32;
inline constexpr std::size_t kStatusTextMax = 256;
inline constexpr std::size_t kMaxWaypoints = 256;
inline constexpr std::size_t kMaxHorizonPoints = 256;

/// Wall-clock time since the Unix epoch, or simulation time since the start
/// of the run (lock-step mode). nanosec is in 0..999999999.
struct Time {
  std::int64_t sec = 0;
  std::uint32_t nanosec = 0;

  /// Rounds to the nearest nanosecond; negative times borrow from sec.
  static Time from_seconds(double seconds);
  double seconds() const { return static_cast<double>(sec) + 1e-9 * nanosec; }
};
// clang-format off
#define MPCG_MSG_TIME_FIELDS(X) X(sec) X(nanosec)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Time, MPCG_MSG_TIME_FIELDS);

struct Point2 {
  double x = 0.0;  ///< m, earth frame
  double y = 0.0;  ///< m, earth frame
};
// clang-format off
#define MPCG_MSG_POINT2_FIELDS(X) X(x) X(y)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Point2, MPCG_MSG_POINT2_FIELDS);

// ---------------------------------------------------------------- NavState

enum class NavSource : std::uint32_t { kSimulator, kGps, kUsbl, kFilter };

/// vehicle_sim (or a real navigation stack) -> guidance_server, each Ts.
struct NavState {
  std::string vehicle_id;  ///< key
  Time stamp;              ///< time of validity
  std::uint64_t seq = 0;   ///< per-vehicle counter, +1 per sample
  double x = 0.0;          ///< m
  double y = 0.0;          ///< m
  double psi = 0.0;        ///< rad
  double u = 0.0;          ///< m/s, surge speed through the water
  double r = 0.0;          ///< rad/s, yaw rate
  double depth = 0.0;      ///< m, positive down
  NavSource source = NavSource::kSimulator;
  double quality = 1.0;  ///< 0 (unusable) .. 1 (best)
};
// clang-format off
#define MPCG_MSG_NAV_STATE_FIELDS(X) X(vehicle_id) X(stamp) X(seq) X(x) X(y) X(psi) X(u) \
  X(r) X(depth) X(source) X(quality)
// clang-format on
MPCG_MSG_CHECK_FIELDS(NavState, MPCG_MSG_NAV_STATE_FIELDS);

// ----------------------------------------------------------------- Mission

enum class MissionKind : std::uint32_t { kWaypoints, kLawnmower };
/// The law is one enum from the algorithm to the wire: its enumerators are
/// the IDL's GUIDANCE_LAW_* in order (checked against both vendors' code).
using GuidanceLaw = guidance::LawKind;

/// `legs` parallel legs of `leg_length` m, `spacing` m apart; the first
/// starts at `origin` with `heading`; successive legs alternate direction and
/// step to the left (spacing > 0) or right (mpcg::path::lawnmower_waypoints).
struct LawnmowerPattern {
  Point2 origin;
  double heading = 0.0;     ///< rad
  double leg_length = 0.0;  ///< m
  double spacing = 0.0;     ///< m
  std::int32_t legs = 0;
};
// clang-format off
#define MPCG_MSG_LAWNMOWER_PATTERN_FIELDS(X) X(origin) X(heading) X(leg_length) X(spacing) \
  X(legs)
// clang-format on
MPCG_MSG_CHECK_FIELDS(LawnmowerPattern, MPCG_MSG_LAWNMOWER_PATTERN_FIELDS);

/// mission client -> guidance_server; reliable, transient-local.
struct Mission {
  std::string vehicle_id;        ///< key
  std::uint32_t mission_id = 0;  ///< a new id starts a new mission
  MissionKind kind = MissionKind::kWaypoints;
  std::vector<Point2> waypoints;  ///< kind == kWaypoints; at most kMaxWaypoints
  LawnmowerPattern lawnmower;     ///< kind == kLawnmower
  double surge_speed = 0.0;       ///< m/s, through the water
  GuidanceLaw guidance_law = GuidanceLaw::kMpc;
  double switch_distance = 0.0;  ///< m
  double turn_radius = 0.0;      ///< m, tangent arcs join the lines (path::Path); 0: corners
};
// clang-format off
#define MPCG_MSG_MISSION_FIELDS(X) X(vehicle_id) X(mission_id) X(kind) X(waypoints) \
  X(lawnmower) X(surge_speed) X(guidance_law) X(switch_distance) X(turn_radius)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Mission, MPCG_MSG_MISSION_FIELDS);

// ---------------------------------------------------------- GuidanceConfig

enum class PredictionModel : std::uint32_t { kLinear, kSin };
enum class HorizonMode : std::uint32_t { kAcado, kControlHorizon };

/// The current estimator's settings (mpcg::navigation::CurrentEstimatorSettings,
/// whose defaults these are: checked by tests/integration/test_estimate_wire.cpp).
struct CurrentEstimatorConfig {
  double position_noise = 0.02;        ///< m / sqrt(s)
  double current_noise = 0.005;        ///< m/s / sqrt(s)
  double initial_current_sigma = 0.5;  ///< m/s
  double gate = 13.8155;               ///< squared Mahalanobis distance
  std::int32_t max_consecutive_rejections = 5;
  double fix_sigma = 0.3;  ///< m
  double max_gap = 10.0;   ///< s
  std::int32_t min_samples = 30;
  double valid_sigma = 0.03;  ///< m/s
};
// clang-format off
#define MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS(X) X(position_noise) X(current_noise) \
  X(initial_current_sigma) X(gate) X(max_consecutive_rejections) X(fix_sigma) X(max_gap) \
  X(min_samples) X(valid_sigma)
// clang-format on
MPCG_MSG_CHECK_FIELDS(CurrentEstimatorConfig, MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS);

/// client -> guidance_server: the MPC parameters (mpcg::mpc::MpcSettings);
/// reliable, transient-local. Defaults are MpcSettings' defaults.
struct GuidanceConfig {
  std::string vehicle_id;       ///< key
  std::uint32_t config_id = 0;  ///< a new id replaces the configuration
  double Tp = 30.0;             ///< s
  std::int32_t Nsteps = 10;
  HorizonMode horizon_mode = HorizonMode::kAcado;
  double Ts = 0.125;  ///< s
  PredictionModel model = PredictionModel::kLinear;
  bool use_dint = true;
  double Kd = 1.0;
  double Kbeta = 0.001;
  double Kdint = 0.01;
  double r_max = 0.3490658503988659;      ///< rad/s (20 deg/s)
  double beta_bound = 3.141592653589793;  ///< rad
  double nu_hat = 0.0;                    ///< m/s
  std::int32_t collocation_degree = 3;
  std::int32_t elements_per_interval = 1;
  double max_solve_time = 0.1;               ///< s, solver budget per sample
  double tol = 1e-6;                         ///< Ipopt "tol"
  double acceptable_tol = 1e-4;              ///< Ipopt "acceptable_tol"
  std::int32_t max_iter = 100;               ///< Ipopt "max_iter" per solve
  double d_int_zone = 0.0;                   ///< m, anti-windup zone of d_int (0: always integrate)
  bool path_model = false;                   ///< predict along the path's lines and arcs
  bool current_estimation = false;           ///< estimate the current (nu_hat then unused)
  CurrentEstimatorConfig current_estimator;  ///< used when current_estimation
};
// clang-format off
#define MPCG_MSG_GUIDANCE_CONFIG_FIELDS(X) X(vehicle_id) X(config_id) X(Tp) X(Nsteps) \
  X(horizon_mode) X(Ts) X(model) X(use_dint) X(Kd) X(Kbeta) X(Kdint) X(r_max) X(beta_bound) \
  X(nu_hat) X(collocation_degree) X(elements_per_interval) X(max_solve_time) X(tol) \
  X(acceptable_tol) X(max_iter) X(d_int_zone) X(path_model) X(current_estimation) \
  X(current_estimator)
// clang-format on
MPCG_MSG_CHECK_FIELDS(GuidanceConfig, MPCG_MSG_GUIDANCE_CONFIG_FIELDS);

// -------------------------------------------------------- YawRateReference

enum class SolverStatus : std::uint32_t {
  kOk,                 ///< solved to tolerance
  kAcceptable,         ///< solved to the acceptable tolerance
  kFallbackShifted,    ///< solver failed or overran: shifted previous plan
  kFallbackSaturated,  ///< solver failed or overran: saturated guidance law
  kNotUsed,            ///< a baseline law (LCF, ILOS): no solver
  kStaleNav,           ///< NavState missing or late: safe reference
  kIdle,               ///< no mission, or mission complete: safe reference
  kFailed,             ///< no usable plan: safe reference
};

/// One point of the predicted horizon, t seconds after the reference's stamp.
struct HorizonPoint {
  double t = 0.0;     ///< s
  double d = 0.0;     ///< m
  double beta = 0.0;  ///< rad
  double r = 0.0;     ///< rad/s
};
// clang-format off
#define MPCG_MSG_HORIZON_POINT_FIELDS(X) X(t) X(d) X(beta) X(r)
// clang-format on
MPCG_MSG_CHECK_FIELDS(HorizonPoint, MPCG_MSG_HORIZON_POINT_FIELDS);

/// guidance_server -> low_level_controller, one per NavState.
struct YawRateReference {
  std::string vehicle_id;  ///< key
  Time stamp;              ///< the stamp of the NavState it answers
  std::uint64_t seq = 0;   ///< the seq of the NavState it answers
  std::uint32_t mission_id = 0;
  GuidanceLaw guidance_law = GuidanceLaw::kMpc;
  double r_ref = 0.0;             ///< rad/s, |r_ref| <= r_max
  double u_ref = 0.0;             ///< m/s
  double psi_ref = 0.0;           ///< rad, heading reference (LCF baseline)
  std::int32_t active_line = -1;  ///< -1: none
  bool mission_complete = false;
  double d = 0.0;      ///< m
  double beta = 0.0;   ///< rad
  double d_int = 0.0;  ///< m s
  SolverStatus solver_status = SolverStatus::kIdle;
  std::int32_t iterations = 0;
  double solve_time = 0.0;            ///< s
  std::vector<HorizonPoint> horizon;  ///< at most kMaxHorizonPoints
};
// clang-format off
#define MPCG_MSG_YAW_RATE_REFERENCE_FIELDS(X) X(vehicle_id) X(stamp) X(seq) X(mission_id) \
  X(guidance_law) X(r_ref) X(u_ref) X(psi_ref) X(active_line) X(mission_complete) X(d) \
  X(beta) X(d_int) X(solver_status) X(iterations) X(solve_time) X(horizon)
// clang-format on
MPCG_MSG_CHECK_FIELDS(YawRateReference, MPCG_MSG_YAW_RATE_REFERENCE_FIELDS);

// --------------------------------------------------------- ActuatorCommand

enum class ActuatorMode : std::uint32_t { kIdle, kTracking, kSafeHold };

/// low_level_controller -> vehicle_sim, one per reference.
struct ActuatorCommand {
  std::string vehicle_id;    ///< key
  Time stamp;                ///< the stamp of the reference it answers
  std::uint64_t seq = 0;     ///< the seq of the reference it answers
  double surge_speed = 0.0;  ///< m/s, kinematic vehicles
  double yaw_rate = 0.0;     ///< rad/s, kinematic vehicles
  double surge_force = 0.0;  ///< N, dynamic vehicles
  double yaw_torque = 0.0;   ///< N m, dynamic vehicles
  ActuatorMode mode = ActuatorMode::kIdle;
};
// clang-format off
#define MPCG_MSG_ACTUATOR_COMMAND_FIELDS(X) X(vehicle_id) X(stamp) X(seq) X(surge_speed) \
  X(yaw_rate) X(surge_force) X(yaw_torque) X(mode)
// clang-format on
MPCG_MSG_CHECK_FIELDS(ActuatorCommand, MPCG_MSG_ACTUATOR_COMMAND_FIELDS);

// --------------------------------------------------------- CurrentEstimate

/// guidance_server -> operators and the recorder: the water current the
/// guidance estimates, each guidance sample while estimation is on.
struct CurrentEstimate {
  std::string vehicle_id;  ///< key
  Time stamp;              ///< the stamp of the NavState it includes
  std::uint64_t seq = 0;   ///< the seq of that NavState
  std::uint32_t mission_id = 0;
  double nu_x = 0.0;         ///< m/s, earth frame
  double nu_y = 0.0;         ///< m/s, earth frame
  double sigma_x = 0.0;      ///< m/s
  double sigma_y = 0.0;      ///< m/s
  double cov_xy = 0.0;       ///< (m/s)^2
  bool valid = false;        ///< converged
  std::int32_t samples = 0;  ///< fixes fused since the estimator last reset
};
// clang-format off
#define MPCG_MSG_CURRENT_ESTIMATE_FIELDS(X) X(vehicle_id) X(stamp) X(seq) X(mission_id) \
  X(nu_x) X(nu_y) X(sigma_x) X(sigma_y) X(cov_xy) X(valid) X(samples)
// clang-format on
MPCG_MSG_CHECK_FIELDS(CurrentEstimate, MPCG_MSG_CURRENT_ESTIMATE_FIELDS);

// ------------------------------------------------------------------ Status

enum class ProcessState : std::uint32_t { kStarting, kRunning, kDegraded, kStopping, kFailed };

/// Every process, about once a second: a heartbeat with counters.
struct Status {
  std::string vehicle_id;  ///< key; "" for a process-wide status
  std::string process;     ///< key, e.g. "guidance_server"
  Time stamp;
  ProcessState state = ProcessState::kStarting;
  std::uint64_t rejected_messages = 0;
  std::uint64_t deadline_misses = 0;
  std::uint64_t solver_failures = 0;
  std::uint64_t published = 0;  ///< samples written
  std::uint64_t received = 0;   ///< samples accepted
  std::string text;             ///< at most kStatusTextMax characters
  // The process's DDS events so far, over all its readers and writers
  // (dds::DdsEventTotals), in each of its Status messages.
  std::uint64_t incompatible_qos = 0;  ///< peers refused for QoS, requested + offered
  std::string incompatible_qos_last;   ///< "TOPIC POLICY", at most kStatusQosLastMax
  std::uint64_t liveliness_lost = 0;   ///< peers' writers that stopped being alive
  /// Times the participant was recreated because a peer stayed discovered
  /// without endpoints (the secure cross-vendor stall, docs/security.md).
  std::uint64_t dds_recoveries = 0;
};
inline constexpr std::size_t kStatusQosLastMax = 64;
// clang-format off
#define MPCG_MSG_STATUS_FIELDS(X) X(vehicle_id) X(process) X(stamp) X(state) \
  X(rejected_messages) X(deadline_misses) X(solver_failures) X(published) X(received) \
  X(text) X(incompatible_qos) X(incompatible_qos_last) X(liveliness_lost) X(dds_recoveries)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Status, MPCG_MSG_STATUS_FIELDS);

// Member-by-member equality (exact, doubles included) over the lists above.
#define MPCG_MSG_DECLARE_EQUALITY(Struct)                    \
  bool operator==(const Struct& a, const Struct& b);         \
  inline bool operator!=(const Struct& a, const Struct& b) { \
    return !(a == b);                                        \
  }
MPCG_MSG_DECLARE_EQUALITY(Time)
MPCG_MSG_DECLARE_EQUALITY(Point2)
MPCG_MSG_DECLARE_EQUALITY(LawnmowerPattern)
MPCG_MSG_DECLARE_EQUALITY(HorizonPoint)
MPCG_MSG_DECLARE_EQUALITY(NavState)
MPCG_MSG_DECLARE_EQUALITY(Mission)
MPCG_MSG_DECLARE_EQUALITY(GuidanceConfig)
MPCG_MSG_DECLARE_EQUALITY(YawRateReference)
MPCG_MSG_DECLARE_EQUALITY(ActuatorCommand)
MPCG_MSG_DECLARE_EQUALITY(CurrentEstimatorConfig)
MPCG_MSG_DECLARE_EQUALITY(CurrentEstimate)
MPCG_MSG_DECLARE_EQUALITY(Status)
#undef MPCG_MSG_DECLARE_EQUALITY

const char* to_string(NavSource value);
const char* to_string(MissionKind value);
const char* to_string(PredictionModel value);
const char* to_string(HorizonMode value);
const char* to_string(SolverStatus value);
const char* to_string(ActuatorMode value);
const char* to_string(ProcessState value);

}  // namespace mpcg::msg
