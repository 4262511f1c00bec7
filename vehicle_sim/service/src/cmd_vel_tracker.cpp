#include "mpcg/vehicle_service/cmd_vel_tracker.hpp"

#include <cmath>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::vehicle_service {

using checks::vehicle_state;

CmdVelTracker::CmdVelTracker(const scenarios::Scenario& scenario)
    : controller_(scenarios::actuation_of(scenario.vehicle), scenario.low_level, scenario.dynamics),
      ts_(scenario.Ts),
      r_max_(scenario.r_max) {}

msg::ActuatorCommand CmdVelTracker::track(const msg::ros2::Twist& cmd_vel,
                                          const msg::NavState& measured) {
  require_finite("Twist.linear.x", cmd_vel.linear.x);
  require_finite("Twist.angular.z", cmd_vel.angular.z);
  // The guidance's contract (docs/ros2.md): within +-r_max, as the native
  // controller checks each YawRateReference (a little slack for rounding).
  if (r_max_ > 0.0 && std::abs(cmd_vel.angular.z) > r_max_ * (1.0 + 1e-9)) {
    throw InputError("Twist.angular.z", "beyond r_max (" + std::to_string(r_max_) + " rad/s)");
  }
  if (cmd_vel.linear.x == 0.0 && cmd_vel.angular.z == 0.0) {
    // Idle (mission complete or none): the native chain holds, surge 0.
    const vehicle::ActuatorCommand command = controller_.hold(0.0, vehicle_state(measured), ts_);
    last_surge_ = 0.0;
    return command_for(command, measured, msg::ActuatorMode::kIdle);
  }
  control::LowLevelReference reference;
  reference.surge_speed = cmd_vel.linear.x;
  reference.yaw_rate = cmd_vel.angular.z;
  const vehicle::ActuatorCommand command =
      controller_.step(reference, control::YawMode::kYawRate, vehicle_state(measured), ts_);
  last_surge_ = cmd_vel.linear.x;
  return command_for(command, measured, msg::ActuatorMode::kTracking);
}

msg::ActuatorCommand CmdVelTracker::hold(const msg::NavState& measured) {
  const vehicle::ActuatorCommand command =
      controller_.safe_hold(last_surge_.value_or(0.0), vehicle_state(measured), ts_);
  return command_for(command, measured, msg::ActuatorMode::kSafeHold);
}

msg::ActuatorCommand CmdVelTracker::command_for(const vehicle::ActuatorCommand& command,
                                                const msg::NavState& measured,
                                                msg::ActuatorMode mode) const {
  return {measured.vehicle_id, measured.stamp,      measured.seq,       command.surge_speed,
          command.yaw_rate,    command.surge_force, command.yaw_torque, mode};
}

}  // namespace mpcg::vehicle_service
