#include "mpcg/checks/message_checks.hpp"

#include <cmath>
#include <string>

#include "mpcg/common/input_error.hpp"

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
// ("GuidanceConfig.Tp"), so the log names what the sender got wrong.
template <class Function>
auto relabel(const std::string& prefix, Function&& function) {
  try {
    return function();
  } catch (const InputError& error) {
    const std::string what = error.what();
    const auto colon = what.find(": ");
    throw InputError(prefix + error.field(),
                     colon == std::string::npos ? what : what.substr(colon + 2));
  }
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
  mission_waypoints(mission);
}

std::vector<path::Point> mission_waypoints(const msg::Mission& mission) {
  require_id("Mission", mission.vehicle_id);
  require_positive("Mission.surge_speed", mission.surge_speed);
  require_non_negative("Mission.switch_distance", mission.switch_distance);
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
      require_finite(field + ".x", mission.waypoints[i].x);
      require_finite(field + ".y", mission.waypoints[i].y);
      points.push_back({mission.waypoints[i].x, mission.waypoints[i].y});
    }
  } else {
    const msg::LawnmowerPattern& l = mission.lawnmower;
    require_finite("Mission.lawnmower.origin.x", l.origin.x);
    require_finite("Mission.lawnmower.origin.y", l.origin.y);
    require_finite("Mission.lawnmower.heading", l.heading);
    require_positive("Mission.lawnmower.leg_length", l.leg_length);
    require_finite("Mission.lawnmower.spacing", l.spacing);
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
  base.Tp = config.Tp;
  base.Nsteps = config.Nsteps;
  base.horizon_mode = config.horizon_mode == msg::HorizonMode::kAcado
                          ? mpc::HorizonMode::kAcado
                          : mpc::HorizonMode::kControlHorizon;
  base.Ts = config.Ts;
  base.model = config.model == msg::PredictionModel::kLinear ? mpc::PredictionModel::kLinear
                                                             : mpc::PredictionModel::kSin;
  base.use_dint = config.use_dint;
  base.Kd = config.Kd;
  base.Kbeta = config.Kbeta;
  base.Kdint = config.Kdint;
  base.r_max = config.r_max;
  base.beta_bound = config.beta_bound;
  base.nu_hat = config.nu_hat;
  base.d_int_zone = config.d_int_zone;
  base.collocation_degree = config.collocation_degree;
  base.elements_per_interval = config.elements_per_interval;
  base.ipopt.max_solve_time = config.max_solve_time;
  // The solver's own limits are named as the message spells them
  // ("GuidanceConfig.tol", not mpc::validate's "ipopt.tol").
  require_positive("GuidanceConfig.max_solve_time", config.max_solve_time);
  require_positive("GuidanceConfig.tol", config.tol);
  require_positive("GuidanceConfig.acceptable_tol", config.acceptable_tol);
  if (config.max_iter < 1) {
    throw InputError("GuidanceConfig.max_iter",
                     "must be >= 1, got " + std::to_string(config.max_iter));
  }
  base.ipopt.tol = config.tol;
  base.ipopt.acceptable_tol = config.acceptable_tol;
  base.ipopt.max_iter = config.max_iter;
  base.U = U;
  relabel("GuidanceConfig.", [&] {
    mpc::validate(base);
    return 0;
  });
  return base;
}

msg::GuidanceConfig to_guidance_config(const mpc::MpcSettings& s) {
  msg::GuidanceConfig config;
  config.Tp = s.Tp;
  config.Nsteps = s.Nsteps;
  config.horizon_mode = s.horizon_mode == mpc::HorizonMode::kAcado
                            ? msg::HorizonMode::kAcado
                            : msg::HorizonMode::kControlHorizon;
  config.Ts = s.Ts;
  config.model = s.model == mpc::PredictionModel::kLinear ? msg::PredictionModel::kLinear
                                                          : msg::PredictionModel::kSin;
  config.use_dint = s.use_dint;
  config.Kd = s.Kd;
  config.Kbeta = s.Kbeta;
  config.Kdint = s.Kdint;
  config.r_max = s.r_max;
  config.beta_bound = s.beta_bound;
  config.nu_hat = s.nu_hat;
  config.d_int_zone = s.d_int_zone;
  config.collocation_degree = s.collocation_degree;
  config.elements_per_interval = s.elements_per_interval;
  config.max_solve_time = s.ipopt.max_solve_time;
  config.tol = s.ipopt.tol;
  config.acceptable_tol = s.ipopt.acceptable_tol;
  config.max_iter = s.ipopt.max_iter;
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

}  // namespace mpcg::checks
