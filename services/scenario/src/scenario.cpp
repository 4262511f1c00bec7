#include "mpcg/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/vehicle/kinematic_model.hpp"

namespace mpcg::scenarios {

namespace {

/// m: the mission preset integrates d into d_int only this close to the
/// path. Outside it the error is a turn's or the start's transient, which the
/// model predicts; integrating it would wind d_int up (docs/mpc.md).
constexpr double kMissionDintZone = 0.5;

}  // namespace

mpc::MpcSettings effective_mpc(const Scenario& scenario) {
  mpc::MpcSettings settings = scenario.mpc;
  settings.U = scenario.U;
  settings.r_max = scenario.r_max;
  settings.Ts = scenario.Ts;
  return settings;
}

namespace {

/// Consecutive equal waypoints would make a line of length 0, which the
/// path would drop unsaid: the user meant something else.
void refuse_repeated_waypoints(const std::vector<path::Point>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (points[i].x == points[i - 1].x && points[i].y == points[i - 1].y) {
      throw InputError("waypoints", "waypoints[" + std::to_string(i) + "] repeats waypoints[" +
                                        std::to_string(i - 1) + "] (" + format_number(points[i].x) +
                                        ", " + format_number(points[i].y) + ")");
    }
  }
}

/// mpc::validate names the MpcSettings' fields (r_max, ipopt.tol,
/// collocation_degree); a scenario's user knows them by their keys.
std::string scenario_key(const std::string& mpc_field) {
  if (mpc_field == "r_max") return "rmax-deg";
  std::string key = mpc_field.rfind("ipopt.", 0) == 0 ? mpc_field.substr(6) : mpc_field;
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

}  // namespace

void validate(const Scenario& s) {
  check_ranges(s);  // every numeric key against its physical range, by name
  refuse_repeated_waypoints(s.waypoints);
  mission_path(s);  // throws for fewer than two distinct waypoints or a radius too large
  require_non_negative("switch-distance", s.switch_distance);
  require_finite("d0", s.d0);
  require_finite("beta0", s.beta0);
  require_finite("s0", s.s0);
  require_positive("U", s.U);
  require_positive("rmax-deg", s.r_max);
  require_finite("current-x", s.current.x);
  require_finite("current-y", s.current.y);
  require_positive("Ts", s.Ts);
  require_positive("duration", s.duration);
  // duration and Ts are each in range, but together they size the run's log
  // (one row per sample, reserved up front): 86400 s at 1 ms is 8.6e7 rows.
  const double samples = std::floor(s.duration / s.Ts);
  if (samples > kMaxRunSamples) {
    throw InputError("duration", "duration / Ts must be <= " + format_number(kMaxRunSamples) +
                                     " samples, got " + format_number(samples) + " (" +
                                     format_number(s.duration) + " s / " + format_number(s.Ts) +
                                     " s)");
  }
  if (s.rk4_substeps < 1) throw InputError("rk4-substeps", "must be >= 1");
  require_positive("epsilon", s.epsilon);
  if (s.vehicle == VehicleKind::kDynamic) vehicle::validate(s.dynamics);
  guidance::validate(s.lcf);
  guidance::validate(s.ilos);
  navigation::validate(s.navigation);
  navigation::validate(s.current_estimator);  // also when off: a bad key is refused, not kept
  try {
    mpc::validate(effective_mpc(s));
  } catch (const InputError& error) {
    throw InputError(scenario_key(error.field()), error.reason());
  }
  // The arcs must be flyable at the yaw-rate bound with the current helping at worst.
  path::require_flyable_turns("turn-radius", s.turn_radius,
                              s.U + std::hypot(s.current.x, s.current.y), s.r_max);
}

void apply_preset(Scenario& s, Preset preset) {
  s.preset = preset;
  s.mpc = mpc::simulated_time_settings();  // the paper's OCP: Tp 30, Nsteps 10, stage-1 weights
  s.current_estimation = false;
  s.current_estimator = {};
  if (preset == Preset::kPaper) {
    s.turn_radius = 0.0;  // the paper switches at the corners
    return;
  }
  // The mission preset: predict along the path with the estimated current,
  // hold d_int outside a zone around the path, and the weights the mission
  // tuning picked (config/mission-tuning.yaml, docs/survey.md).
  s.mpc.path_model = true;
  s.current_estimation = true;
  s.mpc.d_int_zone = kMissionDintZone;
  s.mpc.Tp = 15.0;  // s: 1.5 s control intervals, the paper's 3 s react late to a current
  s.mpc.Nsteps = 10;
  s.mpc.Kd = 2.0;
  s.mpc.Kbeta = 0.3;
  s.mpc.Kdint = 0.1;
}

Scenario preset_scenario(Preset preset) {
  Scenario s;
  apply_preset(s, preset);
  return s;
}

const char* to_string(Preset preset) {
  return preset == Preset::kMission ? "mission" : "paper";
}

Preset parse_preset(const std::string& text, const std::string& field) {
  if (text == "mission") return Preset::kMission;
  if (text == "paper") return Preset::kPaper;
  throw InputError(field, "must be 'mission' or 'paper', got '" + text + "'");
}

path::Path mission_path(const Scenario& scenario) {
  return path::Path::from_waypoints(scenario.waypoints, scenario.turn_radius);
}

vehicle::ActuationKind actuation_of(VehicleKind kind) {
  return kind == VehicleKind::kDynamic ? vehicle::ActuationKind::kForceAndTorque
                                       : vehicle::ActuationKind::kSpeedAndYawRate;
}

const char* to_string(VehicleKind kind) {
  return kind == VehicleKind::kKinematic ? "kinematic" : "dynamic";
}

VehicleKind parse_vehicle(const std::string& text, const std::string& field) {
  if (text == "kinematic") return VehicleKind::kKinematic;
  if (text == "dynamic") return VehicleKind::kDynamic;
  throw InputError(field, "must be 'kinematic' or 'dynamic', got '" + text + "'");
}

std::unique_ptr<vehicle::VehicleModel> make_vehicle(const Scenario& scenario) {
  if (scenario.vehicle == VehicleKind::kDynamic) {
    return std::make_unique<vehicle::DynamicModel>(scenario.dynamics, scenario.current);
  }
  return std::make_unique<vehicle::KinematicModel>(scenario.current);
}

vehicle::VehicleState initial_state(const Scenario& scenario) {
  const path::Line first = path::lines_from_waypoints(scenario.waypoints).front();
  const path::Point p = first.point_at(scenario.s0, scenario.d0);
  return {p.x, p.y, first.heading() + scenario.beta0, scenario.U, 0.0};
}

Scenario experiment_scenario(const std::string& name) {
  navigation::SensorKind sensor;
  if (name == "surface") {
    sensor = navigation::SensorKind::kGps;
  } else if (name == "underwater") {
    sensor = navigation::SensorKind::kUsbl;
  } else {
    throw InputError("scenario",
                     "expected 'surface', 'underwater' or a YAML file, got '" + name + "'");
  }
  Scenario s = preset_scenario(Preset::kPaper);
  // Section V: no d_int, Kbeta = 0.1 (Kd = 1), U = 0.2 m/s, |r| <= 12 deg/s,
  // negligible current; Tp, Nsteps and the model as chosen in section IV.
  s.mpc.use_dint = false;
  s.mpc.Kd = 1.0;
  s.mpc.Kbeta = 0.1;
  s.U = 0.2;
  s.r_max = deg_to_rad(12.0);
  s.current = {0.0, 0.0};
  // Ours: 4 legs of 20 m, 5 m apart (7 lines with the cross legs), started
  // 2 m to the right of the first leg, parallel to it.
  s.waypoints = path::lawnmower_waypoints({0.0, 0.0}, 0.0, 20.0, 5.0, 4);
  s.d0 = -2.0;
  s.beta0 = 0.0;
  s.duration = 800.0;
  // The yaw-rate loop (P, Kp = 0.4) and the heading PID act on yaw torque.
  s.vehicle = VehicleKind::kDynamic;
  s.navigation.sensor = sensor;
  s.navigation.seed = 1;
  return s;
}

}  // namespace mpcg::scenarios
