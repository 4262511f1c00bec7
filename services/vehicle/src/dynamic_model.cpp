#include "mpcg/vehicle/dynamic_model.hpp"

#include <algorithm>
#include <cmath>

#include "rk4.hpp"

namespace mpcg::vehicle {

void validate(const DynamicParameters& p) {
  require_positive("surge_inertia", p.surge_inertia);
  require_positive("surge_damping_lin", p.surge_damping_lin);
  require_positive("surge_damping_quad", p.surge_damping_quad);
  require_positive("max_surge_force", p.max_surge_force);
  require_positive("yaw_inertia", p.yaw_inertia);
  require_positive("yaw_damping_lin", p.yaw_damping_lin);
  require_positive("yaw_damping_quad", p.yaw_damping_quad);
  require_positive("max_yaw_torque", p.max_yaw_torque);
}

double surge_damping(const DynamicParameters& p, double u) {
  return (p.surge_damping_lin + p.surge_damping_quad * std::abs(u)) * u;
}

double yaw_damping(const DynamicParameters& p, double r) {
  return (p.yaw_damping_lin + p.yaw_damping_quad * std::abs(r)) * r;
}

namespace {
/// The root of load = (lin + quad |v|) v. Written as 2 F / (lin + sqrt(...))
/// rather than the textbook formula so that a small load loses no digits.
double damping_root(double lin, double quad, double load) {
  const double magnitude =
      2.0 * std::abs(load) / (lin + std::sqrt(lin * lin + 4.0 * quad * std::abs(load)));
  return std::copysign(magnitude, load);
}
}  // namespace

double steady_state_surge_speed(const DynamicParameters& p, double force) {
  validate(p);
  require_finite("force", force);
  const double saturated = std::clamp(force, -p.max_surge_force, p.max_surge_force);
  return damping_root(p.surge_damping_lin, p.surge_damping_quad, saturated);
}

double steady_state_yaw_rate(const DynamicParameters& p, double torque) {
  validate(p);
  require_finite("torque", torque);
  const double saturated = std::clamp(torque, -p.max_yaw_torque, p.max_yaw_torque);
  return damping_root(p.yaw_damping_lin, p.yaw_damping_quad, saturated);
}

DynamicModel::DynamicModel(DynamicParameters parameters, Current current)
    : parameters_(parameters), current_(current) {
  validate(parameters_);
  detail::check_current(current_);
}

VehicleState DynamicModel::step(const VehicleState& state, const ActuatorCommand& command,
                                double dt, int substeps) const {
  detail::check_step_inputs(state, dt, substeps);
  require_finite("command.surge_force", command.surge_force);
  require_finite("command.yaw_torque", command.yaw_torque);

  const DynamicParameters& p = parameters_;
  // The actuators saturate whatever the controller asks for.
  const double force = std::clamp(command.surge_force, -p.max_surge_force, p.max_surge_force);
  const double torque = std::clamp(command.yaw_torque, -p.max_yaw_torque, p.max_yaw_torque);
  const Current c = current_;
  // State vector (x, y, psi, u, r).
  const auto rhs = [&p, force, torque, c](const detail::Vec<5>& s) {
    const double u = s[3];
    const double r = s[4];
    const double u_dot = (force - surge_damping(p, u)) / p.surge_inertia;
    const double r_dot = (torque - yaw_damping(p, r)) / p.yaw_inertia;
    return detail::Vec<5>{u * std::cos(s[2]) + c.x, u * std::sin(s[2]) + c.y, r, u_dot, r_dot};
  };
  const detail::Vec<5> end =
      detail::rk4_integrate<5>({state.x, state.y, state.psi, state.u, state.r}, dt, substeps, rhs);
  return VehicleState{end[0], end[1], end[2], end[3], end[4]};
}

}  // namespace mpcg::vehicle
