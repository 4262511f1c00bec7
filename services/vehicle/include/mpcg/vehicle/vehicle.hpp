// Vehicle state, actuator command and the vehicle-model interface.
//
// Frames: earth-fixed x/y in metres, heading psi in radians counter-clockwise
// from the x axis (paper eqs. (4)-(6)). Surge u is the speed through the
// water along the body x axis; the current is added on top in the earth frame.
#pragma once

#include <memory>
#include <string>

namespace mpcg::vehicle {

struct VehicleState {
  double x = 0.0;    ///< m, earth frame
  double y = 0.0;    ///< m, earth frame
  double psi = 0.0;  ///< rad, heading (not wrapped: integrates freely)
  double u = 0.0;    ///< m/s, surge speed through the water
  double r = 0.0;    ///< rad/s, yaw rate
};

/// Constant water current in the earth frame, m/s.
struct Current {
  double x = 0.0;
  double y = 0.0;
};

/// What the low-level controller sends to the vehicle. A kinematic vehicle
/// follows the speed and yaw-rate set-points exactly; a dynamic vehicle is
/// driven by the force and torque (and saturates them).
struct ActuatorCommand {
  double surge_speed = 0.0;  ///< m/s, kinematic vehicles
  double yaw_rate = 0.0;     ///< rad/s, kinematic vehicles
  double surge_force = 0.0;  ///< N, dynamic vehicles
  double yaw_torque = 0.0;   ///< N m, dynamic vehicles
};

/// Which fields of ActuatorCommand a vehicle model reads.
enum class ActuationKind { kSpeedAndYawRate, kForceAndTorque };

class VehicleModel {
 public:
  virtual ~VehicleModel() = default;

  /// Advances `state` by `dt` seconds holding `command` constant
  /// (zero-order hold), integrating with `substeps` RK4 steps.
  virtual VehicleState step(const VehicleState& state, const ActuatorCommand& command, double dt,
                            int substeps) const = 0;

  virtual ActuationKind actuation() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace mpcg::vehicle
