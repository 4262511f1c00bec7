// The low-level controller vehicle_sim --ros2 runs in-process: the ROS 2
// profile's cmd_vel (geometry_msgs/Twist) is a surge and yaw-rate
// reference, not an actuator command, and no low_level_controller process
// runs in that profile. Composed as LowLevelService::track composes it for
// the MPC's law (controller.step({u_ref, r_ref, 0}, kYawRate, measured, Ts)),
// so a lock-step run gives the native chain's numbers. No middleware.
//
// The measured state is the NavState the vehicle published last: the one
// the reference answers (lock-step), or the latest (real time).
#pragma once

#include <optional>

#include "mpcg/control/low_level_controller.hpp"
#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/ros2_messages.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace mpcg::vehicle_service {

class CmdVelTracker {
 public:
  /// The controller of `scenario`'s vehicle (kinematic: speed and yaw-rate
  /// set-points; dynamic: force and torque), its gains and Ts.
  explicit CmdVelTracker(const scenarios::Scenario& scenario);

  /// The command tracking `cmd_vel` from `measured`, stamped and numbered
  /// as `measured` (what VehicleSimulator::apply matches in lock-step).
  /// A cmd_vel of zeros is the guidance's idle answer (mission complete:
  /// u_ref = r_ref = 0), which the native chain turns into a hold. Throws
  /// InputError naming the Twist field for a non-finite or absurd value
  /// (the controller is then unchanged).
  msg::ActuatorCommand track(const msg::ros2::Twist& cmd_vel, const msg::NavState& measured);

  /// The safe hold (no yaw rate, surge at the last cmd_vel's), as the
  /// native low_level_controller sends when references stop.
  msg::ActuatorCommand hold(const msg::NavState& measured);

 private:
  msg::ActuatorCommand command_for(const vehicle::ActuatorCommand& command,
                                   const msg::NavState& measured, msg::ActuatorMode mode) const;

  control::LowLevelController controller_;
  double ts_;
  double r_max_;
  std::optional<double> last_surge_;
};

}  // namespace mpcg::vehicle_service
