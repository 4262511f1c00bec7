#include "mpcg/control/low_level_controller.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::control {

using vehicle::ActuationKind;
using vehicle::ActuatorCommand;
using vehicle::VehicleState;

namespace {

/// Runs a check and re-throws its InputError with `prefix` on the field, so
/// the caller learns which of several structs of the same type was wrong.
template <typename Check>
void with_field_prefix(const std::string& prefix, const Check& check) {
  try {
    check();
  } catch (const InputError& error) {
    const std::string what = error.what();
    const std::string reason = what.substr(std::min(what.size(), error.field().size() + 2));
    throw InputError(prefix + error.field(), reason);
  }
}

vehicle::DynamicParameters checked_model(ActuationKind actuation,
                                         const vehicle::DynamicParameters& model) {
  // A kinematic vehicle never reads the model, so its defaults need no check.
  if (actuation == ActuationKind::kForceAndTorque) {
    with_field_prefix("model.", [&model] { vehicle::validate(model); });
  }
  return model;
}

/// The gains with their output limits intersected with the actuator's
/// +-limit, so the PID's anti-windup acts on the bound that really applies.
PidGains limited(PidGains gains, double limit, const std::string& name) {
  with_field_prefix("gains." + name + ".", [&gains] { validate(gains); });
  gains.output_min = std::max(gains.output_min, -limit);
  gains.output_max = std::min(gains.output_max, limit);
  with_field_prefix("gains." + name + ".", [&gains] { validate(gains); });
  return gains;
}

double torque_limit(ActuationKind actuation, const vehicle::DynamicParameters& model) {
  return actuation == ActuationKind::kForceAndTorque ? model.max_yaw_torque
                                                     : std::numeric_limits<double>::infinity();
}

double force_limit(ActuationKind actuation, const vehicle::DynamicParameters& model) {
  return actuation == ActuationKind::kForceAndTorque ? model.max_surge_force
                                                     : std::numeric_limits<double>::infinity();
}

void check_reference(const LowLevelReference& reference) {
  require_finite("reference.surge_speed", reference.surge_speed);
  require_finite("reference.yaw_rate", reference.yaw_rate);
  require_finite("reference.heading", reference.heading);
}

/// Only the fields a controller reads: position is not among them.
void check_measured_motion(const VehicleState& measured) {
  require_finite("measured.u", measured.u);
  require_finite("measured.r", measured.r);
}

}  // namespace

LowLevelController::LowLevelController(ActuationKind actuation, LowLevelGains gains,
                                       vehicle::DynamicParameters model)
    : actuation_(actuation),
      model_(checked_model(actuation, model)),
      yaw_rate_pid_(limited(gains.yaw_rate, torque_limit(actuation, model_), "yaw_rate")),
      heading_pid_(actuation == ActuationKind::kForceAndTorque
                       ? limited(gains.heading, model_.max_yaw_torque, "heading")
                       : limited(gains.heading_kinematic, std::numeric_limits<double>::infinity(),
                                 "heading_kinematic")),
      surge_pid_(limited(gains.surge, force_limit(actuation, model_), "surge")) {}

ActuatorCommand LowLevelController::step(const LowLevelReference& reference, YawMode mode,
                                         const VehicleState& measured, double dt) {
  // All checks first: a rejected call must not touch the PID states.
  check_reference(reference);
  require_finite("measured.psi", measured.psi);
  check_measured_motion(measured);
  require_positive("dt", dt);

  const bool heading_mode = mode == YawMode::kHeading;
  enter(heading_mode ? Loop::kHeading : Loop::kYawRate);
  const double yaw = heading_mode ? heading_command(reference.heading, measured, dt)
                                  : yaw_rate_command(reference.yaw_rate, measured, dt);
  ActuatorCommand command;
  if (actuation_ == ActuationKind::kSpeedAndYawRate) {
    command.surge_speed = reference.surge_speed;
    command.yaw_rate = yaw;
  } else {
    command.yaw_torque = yaw;
    command.surge_force = surge_force(reference.surge_speed, measured, dt);
  }
  return command;
}

ActuatorCommand LowLevelController::hold(double surge_speed, const VehicleState& measured,
                                         double dt) {
  require_finite("surge_speed", surge_speed);
  require_positive("dt", dt);
  ActuatorCommand command;
  if (actuation_ == ActuationKind::kSpeedAndYawRate) {
    enter(Loop::kHold);
    command.surge_speed = surge_speed;
    return command;
  }
  check_measured_motion(measured);
  enter(Loop::kHold);
  command.yaw_torque = yaw_rate_command(0.0, measured, dt);
  command.surge_force = surge_force(surge_speed, measured, dt);
  return command;
}

ActuatorCommand LowLevelController::safe_hold(double surge_speed, const VehicleState& measured,
                                              double dt) {
  try {
    return hold(surge_speed, measured, dt);
  } catch (const InputError&) {
    // A bad measurement or dt fails again here, and propagates.
    return hold(0.0, measured, dt);
  }
}

void LowLevelController::reset() {
  yaw_rate_pid_.reset();
  heading_pid_.reset();
  surge_pid_.reset();
  active_loop_ = Loop::kNone;
}

void LowLevelController::enter(Loop loop) {
  if (loop == active_loop_) return;
  if (loop == Loop::kHeading) {
    heading_pid_.reset();
  } else {
    yaw_rate_pid_.reset();  // yaw-rate mode and hold share the yaw-rate PID
  }
  active_loop_ = loop;
}

double LowLevelController::yaw_rate_command(double yaw_rate_ref, const VehicleState& measured,
                                            double dt) {
  // A kinematic vehicle follows the set-point exactly: nothing to close.
  if (actuation_ == ActuationKind::kSpeedAndYawRate) return yaw_rate_ref;
  // Feed-forward of the damping at the reference: the P term then only has
  // to correct transients, so a pure P (the paper's Kp = 0.4) has no offset.
  return yaw_rate_pid_.update(yaw_rate_ref - measured.r, dt,
                              vehicle::yaw_damping(model_, yaw_rate_ref));
}

double LowLevelController::heading_command(double heading_ref, const VehicleState& measured,
                                           double dt) {
  // Shortest way round; derivative on the measured rate, so a heading step
  // gives no derivative kick.
  const double error = wrap_to_pi(heading_ref - measured.psi);
  return heading_pid_.update(error, dt, 0.0, &measured.r);
}

double LowLevelController::surge_force(double surge_speed_ref, const VehicleState& measured,
                                       double dt) {
  return surge_pid_.update(surge_speed_ref - measured.u, dt,
                           vehicle::surge_damping(model_, surge_speed_ref));
}

}  // namespace mpcg::control
