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
#include <vector>

#include "mpcg/guidance/guidance_settings.hpp"

namespace mpcg::msg {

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

struct Point2 {
  double x = 0.0;  ///< m, earth frame
  double y = 0.0;  ///< m, earth frame
};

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
};

// ---------------------------------------------------------- GuidanceConfig

enum class PredictionModel : std::uint32_t { kLinear, kSin };
enum class HorizonMode : std::uint32_t { kAcado, kControlHorizon };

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
  double max_solve_time = 0.1;   ///< s, solver budget per sample
  double tol = 1e-6;             ///< Ipopt "tol"
  double acceptable_tol = 1e-4;  ///< Ipopt "acceptable_tol"
  std::int32_t max_iter = 100;   ///< Ipopt "max_iter" per solve
  double d_int_zone = 0.0;       ///< m, anti-windup zone of d_int (0: always integrate)
};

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
};

// Field-by-field equality (exact, doubles included).
bool operator==(const Time& a, const Time& b);
bool operator==(const Point2& a, const Point2& b);
bool operator==(const LawnmowerPattern& a, const LawnmowerPattern& b);
bool operator==(const HorizonPoint& a, const HorizonPoint& b);
bool operator==(const NavState& a, const NavState& b);
bool operator==(const Mission& a, const Mission& b);
bool operator==(const GuidanceConfig& a, const GuidanceConfig& b);
bool operator==(const YawRateReference& a, const YawRateReference& b);
bool operator==(const ActuatorCommand& a, const ActuatorCommand& b);
bool operator==(const Status& a, const Status& b);
inline bool operator!=(const Time& a, const Time& b) {
  return !(a == b);
}
inline bool operator!=(const Point2& a, const Point2& b) {
  return !(a == b);
}
inline bool operator!=(const LawnmowerPattern& a, const LawnmowerPattern& b) {
  return !(a == b);
}
inline bool operator!=(const HorizonPoint& a, const HorizonPoint& b) {
  return !(a == b);
}
inline bool operator!=(const NavState& a, const NavState& b) {
  return !(a == b);
}
inline bool operator!=(const Mission& a, const Mission& b) {
  return !(a == b);
}
inline bool operator!=(const GuidanceConfig& a, const GuidanceConfig& b) {
  return !(a == b);
}
inline bool operator!=(const YawRateReference& a, const YawRateReference& b) {
  return !(a == b);
}
inline bool operator!=(const ActuatorCommand& a, const ActuatorCommand& b) {
  return !(a == b);
}
inline bool operator!=(const Status& a, const Status& b) {
  return !(a == b);
}

const char* to_string(NavSource value);
const char* to_string(MissionKind value);
const char* to_string(PredictionModel value);
const char* to_string(HorizonMode value);
const char* to_string(SolverStatus value);
const char* to_string(ActuatorMode value);
const char* to_string(ProcessState value);

}  // namespace mpcg::msg
