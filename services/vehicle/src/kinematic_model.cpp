#include "mpcg/vehicle/kinematic_model.hpp"

#include <algorithm>
#include <cmath>

#include "rk4.hpp"

namespace mpcg::vehicle {

KinematicModel::KinematicModel(Current current, double max_yaw_rate)
    : current_(current), max_yaw_rate_(max_yaw_rate) {
  detail::check_current(current_);
  require_non_negative("max_yaw_rate", max_yaw_rate_);
}

VehicleState KinematicModel::step(const VehicleState& state, const ActuatorCommand& command,
                                  double dt, int substeps) const {
  detail::check_step_inputs(state, dt, substeps);
  require_finite("command.surge_speed", command.surge_speed);
  require_finite("command.yaw_rate", command.yaw_rate);

  const double u = command.surge_speed;
  // max_yaw_rate == 0 means "no limit" (the paper's ideal simulation vehicle).
  const double r = max_yaw_rate_ > 0.0 ? std::clamp(command.yaw_rate, -max_yaw_rate_, max_yaw_rate_)
                                       : command.yaw_rate;
  const Current c = current_;
  // Paper eqs. (4)-(6); state vector (x, y, psi).
  const auto rhs = [u, r, c](const detail::Vec<3>& s) {
    return detail::Vec<3>{u * std::cos(s[2]) + c.x, u * std::sin(s[2]) + c.y, r};
  };
  const detail::Vec<3> end =
      detail::rk4_integrate<3>({state.x, state.y, state.psi}, dt, substeps, rhs);
  // The set-points are followed without lag, so they are the new u and r.
  return VehicleState{end[0], end[1], end[2], u, r};
}

}  // namespace mpcg::vehicle
