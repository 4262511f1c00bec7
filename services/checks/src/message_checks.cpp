#include "mpcg/checks/message_checks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/common/range.hpp"

namespace mpcg::checks {

namespace {

void require_id(const std::string& type, const std::string& vehicle_id) {
  if (vehicle_id.empty()) throw InputError(type + ".vehicle_id", "must not be empty");
}

void require_within(const std::string& field, double value, double limit) {
  require_finite(field, value);
  if (std::abs(value) > limit) {
    throw InputError(field,
                     "magnitude " + std::to_string(value) + " exceeds " + std::to_string(limit));
  }
}

// Re-labels an InputError from a component ("Tp") in the message's terms
// ("GuidanceConfig.Tp"), so the log names what the sender got wrong: the
// component's field, less `strip` if it starts with it, after `prefix`.
template <class Function>
auto relabel(const std::string& prefix, Function&& function, const std::string& strip = "") {
  try {
    return function();
  } catch (const InputError& error) {
    const std::string what = error.what();
    const auto colon = what.find(": ");
    std::string field = error.field();
    if (!strip.empty() && field.rfind(strip, 0) == 0) field = field.substr(strip.size());
    throw InputError(prefix + field, colon == std::string::npos ? what : what.substr(colon + 2));
  }
}

/// A GuidanceConfig member with no MpcSettings counterpart.
struct NotASetting {};

/// Where each GuidanceConfig member lives in MpcSettings, by the member's
/// name: to_mpc_settings and to_guidance_config expand the message's member
/// list (MPCG_MSG_GUIDANCE_CONFIG_FIELDS) over these, so a member added to
/// the message without a place here does not compile.
struct SettingOf {
#define MPCG_SETTING(name, member) \
  template <class Settings>        \
  static auto& name(Settings& s) { \
    return s.member;               \
  }
#define MPCG_NOT_A_SETTING(name)                    \
  template <class Settings>                         \
  static NotASetting name(Settings& /*settings*/) { \
    return {};                                      \
  }
  MPCG_NOT_A_SETTING(vehicle_id)  // the key, checked on its own
  MPCG_NOT_A_SETTING(config_id)   // the message's identity, not a setting
  MPCG_SETTING(Tp, Tp)
  MPCG_SETTING(Nsteps, Nsteps)
  MPCG_SETTING(horizon_mode, horizon_mode)
  MPCG_SETTING(Ts, Ts)
  MPCG_SETTING(model, model)
  MPCG_SETTING(use_dint, use_dint)
  MPCG_SETTING(Kd, Kd)
  MPCG_SETTING(Kbeta, Kbeta)
  MPCG_SETTING(Kdint, Kdint)
  MPCG_SETTING(r_max, r_max)
  MPCG_SETTING(beta_bound, beta_bound)
  MPCG_SETTING(nu_hat, nu_hat)
  MPCG_SETTING(collocation_degree, collocation_degree)
  MPCG_SETTING(elements_per_interval, elements_per_interval)
  MPCG_SETTING(max_solve_time, ipopt.max_solve_time)
  MPCG_SETTING(tol, ipopt.tol)
  MPCG_SETTING(acceptable_tol, ipopt.acceptable_tol)
  MPCG_SETTING(max_iter, ipopt.max_iter)
  MPCG_SETTING(d_int_zone, d_int_zone)
  MPCG_SETTING(path_model, path_model)
  MPCG_NOT_A_SETTING(current_estimation)  // the estimator's, not the MPC's (to_estimator_settings)
  MPCG_NOT_A_SETTING(current_estimator)
};

/// Where each CurrentEstimatorConfig member lives in
/// navigation::CurrentEstimatorSettings, as SettingOf for the MPC.
struct EstimatorSettingOf {
  MPCG_SETTING(position_noise, filter.position_noise)
  MPCG_SETTING(current_noise, filter.current_noise)
  MPCG_SETTING(initial_current_sigma, filter.initial_current_sigma)
  MPCG_SETTING(gate, filter.gate)
  MPCG_SETTING(max_consecutive_rejections, filter.max_consecutive_rejections)
  MPCG_SETTING(fix_sigma, fix_sigma)
  MPCG_SETTING(max_gap, max_gap)
  MPCG_SETTING(min_samples, min_samples)
  MPCG_SETTING(valid_sigma, valid_sigma)
#undef MPCG_NOT_A_SETTING
#undef MPCG_SETTING
};

template <class T>
void copy_setting(const T& in, T& out) {
  out = in;
}
template <class T>
void copy_setting(const T& /*in*/, NotASetting /*out*/) {}
template <class T>
void copy_setting(NotASetting /*in*/, T& /*out*/) {}
void copy_setting(msg::HorizonMode in, mpc::HorizonMode& out) {
  out =
      in == msg::HorizonMode::kAcado ? mpc::HorizonMode::kAcado : mpc::HorizonMode::kControlHorizon;
}
void copy_setting(mpc::HorizonMode in, msg::HorizonMode& out) {
  out =
      in == mpc::HorizonMode::kAcado ? msg::HorizonMode::kAcado : msg::HorizonMode::kControlHorizon;
}
void copy_setting(msg::PredictionModel in, mpc::PredictionModel& out) {
  out = in == msg::PredictionModel::kLinear ? mpc::PredictionModel::kLinear
                                            : mpc::PredictionModel::kSin;
}
void copy_setting(mpc::PredictionModel in, msg::PredictionModel& out) {
  out = in == mpc::PredictionModel::kLinear ? msg::PredictionModel::kLinear
                                            : msg::PredictionModel::kSin;
}

}  // namespace

void check(const msg::NavState& nav, const NavLimits& limits) {
  require_id("NavState", nav.vehicle_id);
  require_within("NavState.x", nav.x, limits.max_abs_position);
  require_within("NavState.y", nav.y, limits.max_abs_position);
  require_within("NavState.psi", nav.psi, limits.max_abs_heading);
  require_within("NavState.u", nav.u, limits.max_abs_surge);
  require_within("NavState.r", nav.r, limits.max_abs_yaw_rate);
  require_within("NavState.depth", nav.depth, limits.max_depth);
  require_finite("NavState.quality", nav.quality);
  if (nav.quality <= 0.0 || nav.quality > 1.0) {
    throw InputError("NavState.quality",
                     "must be in (0, 1] (0 is unusable), got " + std::to_string(nav.quality));
  }
}

void check(const msg::Mission& mission) {
  mission_path(mission);
}

path::Path mission_path(const msg::Mission& mission) {
  const std::vector<path::Point> points = mission_waypoints(mission);
  require_in("Mission.turn_radius", mission.turn_radius, ranges::kTurnRadius, "m");
  // The one construction of a mission's arcs (scenarios::mission_path uses it too).
  return relabel(
      "Mission.turn_radius",
      [&] { return path::Path::from_waypoints(points, mission.turn_radius); }, "turn-radius");
}

std::vector<path::Point> mission_waypoints(const msg::Mission& mission) {
  require_id("Mission", mission.vehicle_id);
  require_in("Mission.surge_speed", mission.surge_speed, ranges::kSurgeSpeed, "m/s");
  require_in("Mission.switch_distance", mission.switch_distance, ranges::kSwitchDistance, "m");
  if (mission.guidance_law != msg::GuidanceLaw::kMpc &&
      mission.guidance_law != msg::GuidanceLaw::kLcf &&
      mission.guidance_law != msg::GuidanceLaw::kIlos &&
      mission.guidance_law != msg::GuidanceLaw::kLos) {
    throw InputError("Mission.guidance_law", "must be MPC, LCF, ILOS or LOS");
  }
  std::vector<path::Point> points;
  if (mission.kind == msg::MissionKind::kWaypoints) {
    for (std::size_t i = 0; i < mission.waypoints.size(); ++i) {
      const std::string field = "Mission.waypoints[" + std::to_string(i) + "]";
      require_in(field + ".x", mission.waypoints[i].x, ranges::kPosition, "m");
      require_in(field + ".y", mission.waypoints[i].y, ranges::kPosition, "m");
      points.push_back({mission.waypoints[i].x, mission.waypoints[i].y});
    }
  } else {
    const msg::LawnmowerPattern& l = mission.lawnmower;
    require_in("Mission.lawnmower.origin.x", l.origin.x, ranges::kPosition, "m");
    require_in("Mission.lawnmower.origin.y", l.origin.y, ranges::kPosition, "m");
    require_finite("Mission.lawnmower.heading", l.heading);
    require_in("Mission.lawnmower.leg_length", l.leg_length, ranges::kLegLength, "m");
    require_in("Mission.lawnmower.spacing", l.spacing, ranges::kLegSpacing, "m");
    if (l.legs < 1 || l.legs > static_cast<int>(msg::kMaxWaypoints / 2)) {
      throw InputError("Mission.lawnmower.legs",
                       "must be 1.." + std::to_string(msg::kMaxWaypoints / 2));
    }
    points = path::lawnmower_waypoints({l.origin.x, l.origin.y}, l.heading, l.leg_length, l.spacing,
                                       l.legs);
  }
  relabel("Mission.", [&] { return path::lines_from_waypoints(points); });
  return points;
}

mpc::MpcSettings to_mpc_settings(const msg::GuidanceConfig& config, mpc::MpcSettings base,
                                 double U) {
  require_id("GuidanceConfig", config.vehicle_id);
#define MPCG_TO_SETTING(name) copy_setting(config.name, SettingOf::name(base));
  MPCG_MSG_GUIDANCE_CONFIG_FIELDS(MPCG_TO_SETTING)
#undef MPCG_TO_SETTING
  base.U = U;
  // Every field against its range (mpcg::ranges, as the command line), the
  // solver's own limits named as the message spells them
  // ("GuidanceConfig.tol", not mpc::validate's "ipopt.tol").
  relabel(
      "GuidanceConfig.",
      [&] {
        mpc::validate(base);
        return 0;
      },
      "ipopt.");
  return base;
}

std::optional<navigation::CurrentEstimatorSettings> to_estimator_settings(
    const msg::GuidanceConfig& config) {
  if (!config.current_estimation) return std::nullopt;
  navigation::CurrentEstimatorSettings settings;
#define MPCG_TO_SETTING(name) \
  copy_setting(config.current_estimator.name, EstimatorSettingOf::name(settings));
  MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS(MPCG_TO_SETTING)
#undef MPCG_TO_SETTING
  // The scenario key "current-estimator-fix-sigma" is the member
  // "GuidanceConfig.current_estimator.fix_sigma" here.
  const std::string key_prefix = "current-estimator-";
  try {
    navigation::validate(settings);
  } catch (const InputError& error) {
    std::string member = error.field();
    if (member.rfind(key_prefix, 0) == 0) member = member.substr(key_prefix.size());
    std::replace(member.begin(), member.end(), '-', '_');
    throw InputError("GuidanceConfig.current_estimator." + member, error.reason());
  }
  return settings;
}

msg::GuidanceConfig to_guidance_config(
    const mpc::MpcSettings& settings,
    const std::optional<navigation::CurrentEstimatorSettings>& estimator) {
  msg::GuidanceConfig config;
#define MPCG_FROM_SETTING(name) copy_setting(SettingOf::name(settings), config.name);
  MPCG_MSG_GUIDANCE_CONFIG_FIELDS(MPCG_FROM_SETTING)
#undef MPCG_FROM_SETTING
  config.current_estimation = estimator.has_value();
  if (estimator) {
#define MPCG_FROM_SETTING(name) \
  copy_setting(EstimatorSettingOf::name(*estimator), config.current_estimator.name);
    MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS(MPCG_FROM_SETTING)
#undef MPCG_FROM_SETTING
  }
  return config;
}

void check(const msg::YawRateReference& reference, double r_max) {
  require_id("YawRateReference", reference.vehicle_id);
  require_finite("YawRateReference.r_ref", reference.r_ref);
  require_non_negative("YawRateReference.u_ref", reference.u_ref);
  require_finite("YawRateReference.psi_ref", reference.psi_ref);
  if (r_max > 0.0 && std::abs(reference.r_ref) > r_max * (1.0 + 1e-9)) {
    throw InputError("YawRateReference.r_ref",
                     "outside the yaw-rate bound " + std::to_string(r_max) + " rad/s");
  }
}

void check(const msg::ActuatorCommand& command) {
  require_id("ActuatorCommand", command.vehicle_id);
  require_finite("ActuatorCommand.surge_speed", command.surge_speed);
  require_finite("ActuatorCommand.yaw_rate", command.yaw_rate);
  require_finite("ActuatorCommand.surge_force", command.surge_force);
  require_finite("ActuatorCommand.yaw_torque", command.yaw_torque);
}

vehicle::VehicleState vehicle_state(const msg::NavState& nav) {
  return {nav.x, nav.y, nav.psi, nav.u, nav.r};
}

}  // namespace mpcg::checks
