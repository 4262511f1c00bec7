// The paper's kinematic model (4)-(6) with a constant current.
#pragma once

#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::vehicle {

/// x' = u cos(psi) + nu_x, y' = u sin(psi) + nu_y, psi' = r, where u and r are
/// the commanded surge speed and yaw rate, followed without lag (the paper's
/// simulation, section IV). The yaw rate is clamped to +-max_yaw_rate when
/// that is > 0, as an actuator would.
class KinematicModel final : public VehicleModel {
 public:
  explicit KinematicModel(Current current, double max_yaw_rate = 0.0);

  VehicleState step(const VehicleState& state, const ActuatorCommand& command, double dt,
                    int substeps) const override;
  ActuationKind actuation() const override { return ActuationKind::kSpeedAndYawRate; }
  std::string name() const override { return "kinematic"; }

 private:
  Current current_;
  double max_yaw_rate_;
};

}  // namespace mpcg::vehicle
