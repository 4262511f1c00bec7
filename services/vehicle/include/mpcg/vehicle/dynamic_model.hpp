// A surge/yaw dynamic model of a small ROV/USV with actuator limits.
#pragma once

#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::vehicle {

/// Rigid-body plus added-mass inertia, linear and quadratic damping:
///   m_u u' = X - (X_u + X_uu |u|) u
///   I_r r' = N - (N_r + N_rr |r|) r
/// with |X| <= max_surge_force and |N| <= max_yaw_torque; kinematics as in
/// KinematicModel. Sway is neglected (the vehicle is underactuated and the
/// paper's guidance model has no sway either).
///
/// The defaults are order-of-magnitude values for a small ROV of roughly
/// e-URoPe class (30-40 kg), not identified ones; they are chosen so that the
/// yaw rate saturates near 25 deg/s and the surge speed near 0.9 m/s (see
/// docs/vehicle-models.md): steady_state_yaw_rate(p, max_yaw_torque) =
/// 0.430 rad/s = 24.6 deg/s, steady_state_surge_speed(p, max_surge_force) =
/// 0.883 m/s.
struct DynamicParameters {
  double surge_inertia = 45.0;       ///< kg, mass (~35 kg) plus added mass in surge
  double surge_damping_lin = 5.0;    ///< N s/m
  double surge_damping_quad = 20.0;  ///< N s^2/m^2
  double max_surge_force = 20.0;     ///< N
  double yaw_inertia = 4.0;          ///< kg m^2, inertia plus added inertia
  double yaw_damping_lin = 2.0;      ///< N m s/rad
  double yaw_damping_quad = 4.0;     ///< N m s^2/rad^2
  double max_yaw_torque = 1.6;       ///< N m
};

/// Throws mpcg::InputError naming the field for a non-finite or non-positive value.
void validate(const DynamicParameters& parameters);

/// Surge damping force (X_u + X_uu |u|) u [N]: the force that holds speed u.
double surge_damping(const DynamicParameters& parameters, double u);
/// Yaw damping torque (N_r + N_rr |r|) r [N m]: the torque that holds rate r.
double yaw_damping(const DynamicParameters& parameters, double r);

/// The speed a constant surge force settles at (force saturated first):
/// the root of force = (X_u + X_uu |u|) u, in m/s.
double steady_state_surge_speed(const DynamicParameters& parameters, double force);
/// The yaw rate a constant torque settles at (torque saturated first): the
/// root of torque = (N_r + N_rr |r|) r, in rad/s. With max_yaw_torque this is
/// the largest yaw rate the vehicle can hold.
double steady_state_yaw_rate(const DynamicParameters& parameters, double torque);

class DynamicModel final : public VehicleModel {
 public:
  DynamicModel(DynamicParameters parameters, Current current);

  VehicleState step(const VehicleState& state, const ActuatorCommand& command, double dt,
                    int substeps) const override;
  ActuationKind actuation() const override { return ActuationKind::kForceAndTorque; }
  std::string name() const override { return "dynamic"; }
  const DynamicParameters& parameters() const { return parameters_; }

 private:
  DynamicParameters parameters_;
  Current current_;
};

}  // namespace mpcg::vehicle
