#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/control/low_level_controller.hpp"
#include "mpcg/vehicle/dynamic_model.hpp"
#include "mpcg/vehicle/kinematic_model.hpp"
#include "support/field_of.hpp"

namespace mpcg::control {
namespace {

using vehicle::ActuationKind;
using vehicle::ActuatorCommand;
using vehicle::DynamicModel;
using vehicle::DynamicParameters;
using vehicle::VehicleState;

constexpr double kDt = 0.1;  // control period [s]
constexpr int kSubsteps = 4;

using mpcg::test::field_of;

LowLevelReference reference(double u, double r, double heading = 0.0) {
  LowLevelReference ref;
  ref.surge_speed = u;
  ref.yaw_rate = r;
  ref.heading = heading;
  return ref;
}

/// The dynamic vehicle (defaults) under the default controller.
struct ClosedLoop {
  DynamicModel model{DynamicParameters{}, vehicle::Current{}};
  LowLevelController controller{ActuationKind::kForceAndTorque, LowLevelGains{}};
  VehicleState state;
  ActuatorCommand last;

  void step(const LowLevelReference& ref, YawMode mode) {
    last = controller.step(ref, mode, state, kDt);
    state = model.step(state, last, kDt, kSubsteps);
  }
};

TEST(LowLevelController, KinematicYawRateModePassesReferencesThrough) {
  LowLevelController controller(ActuationKind::kSpeedAndYawRate, LowLevelGains{});
  const ActuatorCommand c =
      controller.step(reference(0.5, 0.1), YawMode::kYawRate, VehicleState{}, kDt);
  EXPECT_DOUBLE_EQ(c.surge_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 0.1);
  EXPECT_DOUBLE_EQ(c.surge_force, 0.0);
  EXPECT_DOUBLE_EQ(c.yaw_torque, 0.0);
}

/// Kinematic gains with all three terms, for hand calculations.
LowLevelGains kinematic_pid_gains() {
  LowLevelGains gains;
  gains.heading_kinematic = PidGains{2.0, 0.1, 1.0};
  return gains;
}

TEST(LowLevelController, KinematicHeadingModeCommandsTheHeadingPidAsYawRate) {
  LowLevelController controller(ActuationKind::kSpeedAndYawRate, kinematic_pid_gains());
  VehicleState measured;
  measured.psi = 0.5;
  measured.r = 0.05;
  // e = 0.5: P = 2 * 0.5, I = 0.1 * 0.05, D = -1 * 0.05 (on the measured rate)
  const ActuatorCommand c =
      controller.step(reference(0.5, 0.0, 1.0), YawMode::kHeading, measured, kDt);
  EXPECT_NEAR(c.yaw_rate, 1.0 + 0.005 - 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(c.surge_speed, 0.5);
}

TEST(LowLevelController, HeadingErrorTakesTheShortWayRound) {
  // Default kinematic heading loop: P, kp = 1 rad/s per rad.
  LowLevelController controller(ActuationKind::kSpeedAndYawRate, LowLevelGains{});
  VehicleState measured;
  measured.psi = -3.0;
  // 3 - (-3) = 6 rad, i.e. -0.283 rad the short way: turn to starboard.
  const ActuatorCommand c =
      controller.step(reference(0.5, 0.0, 3.0), YawMode::kHeading, measured, kDt);
  EXPECT_NEAR(c.yaw_rate, 6.0 - 2.0 * kPi, 1e-12);
  // The same for the dynamic vehicle: negative torque, 2 * (-0.283) N m.
  LowLevelController dynamic(ActuationKind::kForceAndTorque, LowLevelGains{{}, {2.0}, {}});
  EXPECT_NEAR(dynamic.step(reference(0.0, 0.0, 3.0), YawMode::kHeading, measured, kDt).yaw_torque,
              2.0 * (6.0 - 2.0 * kPi), 1e-12);
}

TEST(LowLevelController, KinematicVehicleReachesAHeadingStep) {
  const double bound = deg_to_rad(12.0);
  const vehicle::KinematicModel model(vehicle::Current{}, bound);
  LowLevelController controller(ActuationKind::kSpeedAndYawRate, LowLevelGains{});
  VehicleState s;
  const double target = deg_to_rad(90.0);
  double max_rate = 0.0;
  for (int i = 0; i < 200; ++i) {
    s = model.step(s, controller.step(reference(0.5, 0.0, target), YawMode::kHeading, s, kDt), kDt,
                   kSubsteps);
    max_rate = std::max(max_rate, std::abs(s.r));
  }
  EXPECT_NEAR(s.psi, target, deg_to_rad(0.5));
  EXPECT_DOUBLE_EQ(max_rate, bound);  // the turn ran at the clamp
}

TEST(LowLevelController, DynamicFeedforwardAndPidByHand) {
  LowLevelController controller(ActuationKind::kForceAndTorque, LowLevelGains{});
  VehicleState measured;
  measured.u = 0.4;
  measured.r = 0.1;
  const ActuatorCommand c = controller.step(reference(0.5, 0.2), YawMode::kYawRate, measured, kDt);
  // torque = 0.4 * (0.2 - 0.1) + (2 + 4 * 0.2) * 0.2
  EXPECT_NEAR(c.yaw_torque, 0.04 + 0.56, 1e-12);
  // force = 40 * 0.1 + 5 * (0.1 * 0.1) + (5 + 20 * 0.5) * 0.5
  EXPECT_NEAR(c.surge_force, 4.0 + 0.05 + 7.5, 1e-12);
  EXPECT_DOUBLE_EQ(c.surge_speed, 0.0);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 0.0);
}

TEST(LowLevelController, DynamicCommandsAreSaturatedToTheActuatorLimits) {
  LowLevelController controller(ActuationKind::kForceAndTorque, LowLevelGains{});
  const ActuatorCommand c =
      controller.step(reference(5.0, 3.0), YawMode::kYawRate, VehicleState{}, kDt);
  EXPECT_DOUBLE_EQ(c.yaw_torque, DynamicParameters{}.max_yaw_torque);    // 1.6 N m
  EXPECT_DOUBLE_EQ(c.surge_force, DynamicParameters{}.max_surge_force);  // 20 N
  const ActuatorCommand h =
      controller.step(reference(0.0, 0.0, -3.0), YawMode::kHeading, VehicleState{}, kDt);
  EXPECT_DOUBLE_EQ(h.yaw_torque, -DynamicParameters{}.max_yaw_torque);
}

TEST(LowLevelController, DynamicVehicleTracksAYawRateStepWithinTwoPercent) {
  ClosedLoop loop;
  const double r_ref = deg_to_rad(12.0);  // the paper's bound, tracked by P, Kp = 0.4
  double settled_at = -1.0;
  for (int i = 1; i <= 200; ++i) {
    loop.step(reference(0.5, r_ref), YawMode::kYawRate);
    const bool inside = std::abs(loop.state.r - r_ref) <= 0.02 * r_ref;
    if (inside && settled_at < 0.0) settled_at = i * kDt;
    if (!inside) settled_at = -1.0;  // must stay inside once settled
    EXPECT_LE(loop.state.r, r_ref * 1.001) << "no overshoot, t = " << i * kDt;
  }
  EXPECT_GT(settled_at, 0.0);
  EXPECT_LT(settled_at, 5.0);
  // The feed-forward removes the P controller's steady-state offset.
  EXPECT_NEAR(loop.state.r, r_ref, 1e-6);
  EXPECT_NEAR(loop.state.u, 0.5, 0.01);
}

TEST(LowLevelController, DynamicVehicleTracksAHeadingStep) {
  ClosedLoop loop;
  const double target = deg_to_rad(60.0);
  double peak = 0.0;
  for (int i = 0; i < 300; ++i) {
    loop.step(reference(0.5, 0.0, target), YawMode::kHeading);
    peak = std::max(peak, loop.state.psi);
    EXPECT_LE(std::abs(loop.last.yaw_torque), DynamicParameters{}.max_yaw_torque);
  }
  EXPECT_NEAR(loop.state.psi, target, 0.02 * target);
  EXPECT_LT(peak, 1.2 * target);  // overshoot under 20 %
  EXPECT_NEAR(loop.state.r, 0.0, deg_to_rad(0.5));
}

TEST(LowLevelController, DynamicVehicleReachesTheSurgeSpeed) {
  ClosedLoop loop;
  for (int i = 0; i < 150; ++i) loop.step(reference(0.5, 0.0), YawMode::kYawRate);
  EXPECT_NEAR(loop.state.u, 0.5, 0.01);  // 2 % after 15 s
}

TEST(LowLevelController, HoldBrakesASpinningDynamicVehicle) {
  ClosedLoop loop;
  loop.state.u = 0.5;
  loop.state.r = 0.3;
  // First command by hand: torque = 0.4 * (0 - 0.3), force = feed-forward 7.5 N.
  const ActuatorCommand first = loop.controller.hold(0.5, loop.state, kDt);
  EXPECT_NEAR(first.yaw_torque, -0.12, 1e-12);
  EXPECT_NEAR(first.surge_force, 7.5, 1e-12);
  for (int i = 0; i < 100; ++i) {
    loop.state =
        loop.model.step(loop.state, loop.controller.hold(0.5, loop.state, kDt), kDt, kSubsteps);
  }
  // Near r = 0 the decay rate is (Kp + N_r) / I_r = 2.4 / 4 = 0.6 /s (coasting:
  // 0.5 /s); after 10 s, 0.3 rad/s is below 0.3 e^-6 = 7.4e-4 (faster still at
  // large r, where the quadratic damping helps).
  EXPECT_LT(std::abs(loop.state.r), 7.5e-4);
  EXPECT_NEAR(loop.state.u, 0.5, 1e-3);
}

TEST(LowLevelController, KinematicHoldIsZeroYawRate) {
  LowLevelController controller(ActuationKind::kSpeedAndYawRate, LowLevelGains{});
  VehicleState nan_position;
  nan_position.x = std::numeric_limits<double>::quiet_NaN();
  const ActuatorCommand c = controller.hold(0.5, nan_position, kDt);
  EXPECT_DOUBLE_EQ(c.surge_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 0.0);
}

TEST(LowLevelController, SwitchingModesResetsTheLoopEntered) {
  LowLevelController controller(ActuationKind::kSpeedAndYawRate, kinematic_pid_gains());
  const LowLevelReference ref = reference(0.5, 0.1, 1.0);
  const VehicleState measured;  // psi = 0, r = 0: heading error 1 rad
  // P = 2, I = 0.1 * (1 * 0.1) and then 0.1 * 0.2: the integral accumulates ...
  EXPECT_NEAR(controller.step(ref, YawMode::kHeading, measured, kDt).yaw_rate, 2.01, 1e-12);
  EXPECT_NEAR(controller.step(ref, YawMode::kHeading, measured, kDt).yaw_rate, 2.02, 1e-12);
  controller.step(ref, YawMode::kYawRate, measured, kDt);
  // ... and starts over after a detour through yaw-rate mode.
  EXPECT_NEAR(controller.step(ref, YawMode::kHeading, measured, kDt).yaw_rate, 2.01, 1e-12);
  controller.reset();
  EXPECT_NEAR(controller.step(ref, YawMode::kHeading, measured, kDt).yaw_rate, 2.01, 1e-12);
}

TEST(LowLevelController, RejectsBadInputNamingTheFieldAndKeepsItsState) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  LowLevelController controller(ActuationKind::kForceAndTorque, LowLevelGains{});
  const VehicleState ok;
  EXPECT_EQ(field_of([&] { controller.step(reference(0.5, 0.1), YawMode::kYawRate, ok, 0.0); }),
            "dt");
  EXPECT_EQ(field_of([&] { controller.step(reference(0.5, nan), YawMode::kYawRate, ok, kDt); }),
            "reference.yaw_rate");
  EXPECT_EQ(
      field_of([&] { controller.step(reference(0.5, 0.0, nan), YawMode::kHeading, ok, kDt); }),
      "reference.heading");
  VehicleState bad;
  bad.r = nan;
  EXPECT_EQ(field_of([&] { controller.step(reference(0.5, 0.1), YawMode::kYawRate, bad, kDt); }),
            "measured.r");
  EXPECT_EQ(field_of([&] { controller.hold(0.5, bad, kDt); }), "measured.r");
  EXPECT_EQ(field_of([&] { controller.hold(nan, ok, kDt); }), "surge_speed");

  // After all those rejections the controller behaves as a fresh one.
  LowLevelController fresh(ActuationKind::kForceAndTorque, LowLevelGains{});
  VehicleState measured;
  measured.u = 0.2;
  const ActuatorCommand a = controller.step(reference(0.5, 0.1), YawMode::kYawRate, measured, kDt);
  const ActuatorCommand b = fresh.step(reference(0.5, 0.1), YawMode::kYawRate, measured, kDt);
  EXPECT_DOUBLE_EQ(a.surge_force, b.surge_force);
  EXPECT_DOUBLE_EQ(a.yaw_torque, b.yaw_torque);
}

TEST(LowLevelController, RejectsBadGainsAndModelNamingTheField) {
  LowLevelGains gains;
  gains.heading.kp = -1.0;
  EXPECT_EQ(field_of([&] { LowLevelController(ActuationKind::kForceAndTorque, gains); }),
            "gains.heading.kp");
  gains = LowLevelGains{};
  gains.surge.output_min = 100.0;  // above the 20 N actuator limit: empty range
  EXPECT_EQ(field_of([&] { LowLevelController(ActuationKind::kForceAndTorque, gains); }),
            "gains.surge.output_max");
  DynamicParameters model;
  model.yaw_inertia = 0.0;
  EXPECT_EQ(
      field_of([&] { LowLevelController(ActuationKind::kForceAndTorque, LowLevelGains{}, model); }),
      "model.yaw_inertia");
  // A kinematic vehicle never reads the model.
  EXPECT_NO_THROW(LowLevelController(ActuationKind::kSpeedAndYawRate, LowLevelGains{}, model));
  // Each vehicle kind checks the heading gains it uses.
  gains = LowLevelGains{};
  gains.heading_kinematic.kd = -1.0;
  EXPECT_NO_THROW(LowLevelController(ActuationKind::kForceAndTorque, gains));
  EXPECT_EQ(field_of([&] { LowLevelController(ActuationKind::kSpeedAndYawRate, gains); }),
            "gains.heading_kinematic.kd");
}

}  // namespace
}  // namespace mpcg::control
