// The low-level controller: tracks the guidance's yaw-rate reference (or, for
// the LCF baseline, a heading reference) and the constant surge speed.
#pragma once

#include "mpcg/control/pid.hpp"
#include "mpcg/vehicle/dynamic_model.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::control {

struct LowLevelReference {
  double surge_speed = 0.0;  ///< m/s
  double yaw_rate = 0.0;     ///< rad/s (yaw-rate mode)
  double heading = 0.0;      ///< rad (heading mode)
};

enum class YawMode { kYawRate, kHeading };

struct LowLevelGains {
  PidGains yaw_rate{0.4, 0.0, 0.0};  ///< yaw-rate error [rad/s] -> torque [N m], paper: P, Kp = 0.4
  PidGains heading{2.0, 0.1, 1.0};   ///< heading error [rad] -> torque [N m]
  PidGains surge{40.0, 5.0, 0.0};    ///< surge error [m/s] -> force [N]
  /// Heading error [rad] -> yaw-rate set-point [rad/s], used instead of
  /// `heading` for a kinematic vehicle: other units, and psi' = r is first
  /// order, so a P loop (time constant 1/kp) suffices. A D term on the
  /// measured rate would feed back the previous command (r_k = kp e -
  /// kd r_{k-1}), which oscillates for kd near 1. Add ki only together with
  /// output limits at the vehicle's yaw-rate bound, or the integrator winds
  /// up against the vehicle's clamp.
  PidGains heading_kinematic{1.0, 0.0, 0.0};
};

/// For a kinematic vehicle the controller passes the references through as
/// speed and yaw-rate set-points (ideal tracking, as in the paper's
/// simulations); in heading mode the heading PID (gains.heading_kinematic)
/// gives the yaw-rate set-point. For a dynamic vehicle it runs the PIDs,
/// adding the model's damping at the reference as feed-forward (none in
/// heading mode), and saturates to the actuator limits: the PID output limits
/// are intersected with +-max_yaw_torque and +-max_surge_force, so the
/// anti-windup sees the bound that really applies.
///
/// Switching between yaw-rate mode, heading mode and hold() resets the yaw
/// loop being entered, so a stale integrator never kicks the new loop.
/// Bad input throws mpcg::InputError naming the field ("dt",
/// "reference.yaw_rate", "measured.r", "gains.heading.kp", "model.yaw_inertia",
/// ...) and leaves the controller state unchanged.
class LowLevelController {
 public:
  LowLevelController(vehicle::ActuationKind actuation, LowLevelGains gains,
                     vehicle::DynamicParameters model = {});

  vehicle::ActuatorCommand step(const LowLevelReference& reference, YawMode mode,
                                const vehicle::VehicleState& measured, double dt);
  /// A safe command: zero yaw torque / rate, surge held at `surge_speed`.
  /// For a dynamic vehicle the torque is the yaw-rate loop with r_ref = 0,
  /// which brakes a spinning vehicle instead of letting it coast. Reads only
  /// measured.u and measured.r (dynamic) or nothing (kinematic), so a safe
  /// command is available even when the position estimate is bad.
  vehicle::ActuatorCommand hold(double surge_speed, const vehicle::VehicleState& measured,
                                double dt);
  /// The command a vehicle gets when its references stop: hold() at
  /// `surge_speed`, or at surge 0 when the surge loop cannot compute that one
  /// (a surge so far beyond the model that its feed-forward overflows);
  /// u = 0 needs no feed-forward. Throws only for a bad measurement or dt.
  vehicle::ActuatorCommand safe_hold(double surge_speed, const vehicle::VehicleState& measured,
                                     double dt);
  void reset();

 private:
  enum class Loop { kNone, kYawRate, kHeading, kHold };

  void enter(Loop loop);
  double yaw_rate_command(double yaw_rate_ref, const vehicle::VehicleState& measured, double dt);
  double heading_command(double heading_ref, const vehicle::VehicleState& measured, double dt);
  double surge_force(double surge_speed_ref, const vehicle::VehicleState& measured, double dt);

  vehicle::ActuationKind actuation_;
  vehicle::DynamicParameters model_;
  Pid yaw_rate_pid_;
  Pid heading_pid_;
  Pid surge_pid_;
  Loop active_loop_ = Loop::kNone;
};

}  // namespace mpcg::control
