#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/vehicle/dynamic_model.hpp"
#include "support/field_of.hpp"

namespace mpcg::vehicle {
namespace {

ActuatorCommand force_and_torque(double force, double torque) {
  return {0.0, 0.0, force, torque};  // surge_speed, yaw_rate, surge_force, yaw_torque
}

VehicleState run(const DynamicModel& model, VehicleState s, const ActuatorCommand& command,
                 double duration, double dt = 0.1) {
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i < steps; ++i) s = model.step(s, command, dt, 4);
  return s;
}

/// Round numbers that make the steady states easy by hand:
///   8 = (2 + 1 u) u  -> u = 2 m/s;   1 = (1 + 2 r) r  -> r = 0.5 rad/s.
DynamicParameters hand_parameters() {
  DynamicParameters p;
  p.surge_inertia = 10.0;
  p.surge_damping_lin = 2.0;
  p.surge_damping_quad = 1.0;
  p.max_surge_force = 8.0;
  p.yaw_inertia = 1.0;
  p.yaw_damping_lin = 1.0;
  p.yaw_damping_quad = 2.0;
  p.max_yaw_torque = 1.0;
  return p;
}

using mpcg::test::field_of;

TEST(DynamicModel, SteadySurgeSpeedSolvesTheDampingBalance) {
  const DynamicParameters p;  // defaults
  const DynamicModel model(p, Current{});
  const VehicleState s = run(model, VehicleState{}, force_and_torque(10.0, 0.0), 60.0);
  // 10 = (5 + 20 u) u  ->  u = 20 / (5 + sqrt(825)) = 0.593070 m/s
  EXPECT_NEAR(s.u, 0.5930703308172536, 1e-6);
  EXPECT_NEAR(steady_state_surge_speed(p, 10.0), 0.5930703308172536, 1e-12);
  EXPECT_NEAR(surge_damping(p, s.u), 10.0, 1e-4);
  EXPECT_NEAR(s.r, 0.0, 1e-15);
  EXPECT_NEAR(s.y, 0.0, 1e-12);  // straight ahead along x
}

TEST(DynamicModel, HandParametersSettleAtTheHandSolutions) {
  const DynamicModel model(hand_parameters(), Current{});
  const VehicleState s = run(model, VehicleState{}, force_and_torque(8.0, 1.0), 60.0);
  EXPECT_NEAR(s.u, 2.0, 1e-6);
  EXPECT_NEAR(s.r, 0.5, 1e-6);
  EXPECT_DOUBLE_EQ(steady_state_surge_speed(hand_parameters(), 8.0), 2.0);
  EXPECT_DOUBLE_EQ(steady_state_yaw_rate(hand_parameters(), 1.0), 0.5);
  EXPECT_DOUBLE_EQ(steady_state_yaw_rate(hand_parameters(), -1.0), -0.5);
}

TEST(DynamicModel, TorqueSaturationBoundsTheYawRate) {
  const DynamicModel model(hand_parameters(), Current{});
  // 100 N m is asked, 1 N m is delivered: r settles where 1 = (1 + 2 r) r.
  const VehicleState s = run(model, VehicleState{}, force_and_torque(0.0, 100.0), 30.0);
  EXPECT_NEAR(s.r, 0.5, 1e-6);
  const VehicleState back = run(model, s, force_and_torque(0.0, -100.0), 30.0);
  EXPECT_NEAR(back.r, -0.5, 1e-6);
  // Saturation happens before integration: the over-ask equals the limit.
  const VehicleState a = model.step(VehicleState{}, force_and_torque(1e6, 1e6), 0.5, 2);
  const VehicleState b = model.step(VehicleState{}, force_and_torque(8.0, 1.0), 0.5, 2);
  EXPECT_DOUBLE_EQ(a.u, b.u);
  EXPECT_DOUBLE_EQ(a.r, b.r);
  EXPECT_DOUBLE_EQ(steady_state_yaw_rate(hand_parameters(), 100.0), 0.5);
}

TEST(DynamicModel, DefaultsHoldThePaperBoundAndSpeedWithMargin) {
  const DynamicParameters p;
  // 1.6 = (2 + 4 r) r -> r_max = 3.2 / (2 + sqrt(29.6)) = 0.43007 rad/s = 24.6 deg/s
  const double r_max = steady_state_yaw_rate(p, p.max_yaw_torque);
  EXPECT_NEAR(r_max, 0.43007, 1e-5);
  EXPECT_NEAR(rad_to_deg(r_max), 24.641, 1e-3);
  EXPECT_GT(r_max, 1.5 * deg_to_rad(12.0));  // the paper's experimental bound, with margin
  // 20 = (5 + 20 u) u -> u_max = 40 / (5 + sqrt(1625)) = 0.88278 m/s
  const double u_max = steady_state_surge_speed(p, p.max_surge_force);
  EXPECT_NEAR(u_max, 0.88278, 1e-5);
  EXPECT_GT(u_max, 0.5);                           // the paper's simulation speed is reachable
  EXPECT_NEAR(surge_damping(p, 0.5), 7.5, 1e-12);  // N, well inside 20 N
  EXPECT_NEAR(yaw_damping(p, deg_to_rad(12.0)), 0.5943, 1e-4);  // N m, inside 1.6 N m

  const DynamicModel model(p, Current{});
  const VehicleState s = run(model, VehicleState{}, force_and_torque(1e3, 1e3), 60.0);
  EXPECT_NEAR(s.r, r_max, 1e-6);
  EXPECT_NEAR(s.u, u_max, 1e-6);
}

TEST(DynamicModel, CurrentIsAddedInTheEarthFrame) {
  const DynamicParameters p = hand_parameters();
  const DynamicModel model(p, Current{0.2, -0.3});
  // Start at the steady speed with no torque: u stays 2, psi stays pi/2.
  VehicleState s0;
  s0.psi = kPi / 2.0;
  s0.u = 2.0;
  const VehicleState s = model.step(s0, force_and_torque(8.0, 0.0), 5.0, 10);
  EXPECT_NEAR(s.u, 2.0, 1e-12);
  EXPECT_NEAR(s.x, 0.2 * 5.0, 1e-12);
  EXPECT_NEAR(s.y, (2.0 - 0.3) * 5.0, 1e-12);
}

TEST(DynamicModel, Rk4ErrorIsFourthOrder) {
  const DynamicModel model(DynamicParameters{}, Current{0.1, 0.0});
  VehicleState s0;
  s0.u = 0.3;
  s0.r = 0.05;
  const ActuatorCommand command = force_and_torque(12.0, 1.0);
  const double t = 4.0;
  const VehicleState ref = model.step(s0, command, t, 4000);
  const auto error = [&](int n) {
    const VehicleState s = model.step(s0, command, t, n);
    return std::hypot(s.x - ref.x, s.y - ref.y) + std::abs(s.psi - ref.psi) +
           std::abs(s.u - ref.u) + std::abs(s.r - ref.r);
  };
  const double e1 = error(5);
  const double e2 = error(10);
  const double e3 = error(20);
  EXPECT_NEAR(e1 / e2, 16.0, 3.0);
  EXPECT_NEAR(e2 / e3, 16.0, 2.0);
  EXPECT_LT(e2, 1e-4);  // h = 0.4 s already gives ~5e-5
}

TEST(DynamicModel, ReportsItsActuationAndName) {
  const DynamicModel model(DynamicParameters{}, Current{});
  EXPECT_EQ(model.actuation(), ActuationKind::kForceAndTorque);
  EXPECT_EQ(model.name(), "dynamic");
  EXPECT_DOUBLE_EQ(model.parameters().max_yaw_torque, DynamicParameters{}.max_yaw_torque);
}

TEST(DynamicModel, ValidateNamesEachBadParameter) {
  const std::vector<std::pair<double DynamicParameters::*, std::string>> fields = {
      {&DynamicParameters::surge_inertia, "surge_inertia"},
      {&DynamicParameters::surge_damping_lin, "surge_damping_lin"},
      {&DynamicParameters::surge_damping_quad, "surge_damping_quad"},
      {&DynamicParameters::max_surge_force, "max_surge_force"},
      {&DynamicParameters::yaw_inertia, "yaw_inertia"},
      {&DynamicParameters::yaw_damping_lin, "yaw_damping_lin"},
      {&DynamicParameters::yaw_damping_quad, "yaw_damping_quad"},
      {&DynamicParameters::max_yaw_torque, "max_yaw_torque"},
  };
  EXPECT_NO_THROW(validate(DynamicParameters{}));
  for (const auto& [member, name] : fields) {
    for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
      DynamicParameters p;
      p.*member = bad;
      EXPECT_EQ(field_of([&] { validate(p); }), name) << bad;
      EXPECT_EQ(field_of([&] { DynamicModel(p, Current{}); }), name) << bad;
    }
  }
}

TEST(DynamicModel, StepRejectsBadInputNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const DynamicModel model(DynamicParameters{}, Current{});
  const VehicleState s0 = {};
  const ActuatorCommand ok = force_and_torque(1.0, 0.1);
  EXPECT_EQ(field_of([&] { model.step(s0, ok, 0.0, 1); }), "dt");
  EXPECT_EQ(field_of([&] { model.step(s0, ok, 0.1, 0); }), "substeps");
  EXPECT_EQ(field_of([&] { model.step(s0, ok, 0.1, -3); }), "substeps");
  EXPECT_EQ(field_of([&] { model.step(s0, force_and_torque(nan, 0.0), 0.1, 1); }),
            "command.surge_force");
  EXPECT_EQ(field_of([&] { model.step(s0, force_and_torque(0.0, nan), 0.1, 1); }),
            "command.yaw_torque");
  VehicleState bad = s0;
  bad.r = nan;
  EXPECT_EQ(field_of([&] { model.step(bad, ok, 0.1, 1); }), "state.r");
  bad = s0;
  bad.u = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_of([&] { model.step(bad, ok, 0.1, 1); }), "state.u");
  EXPECT_EQ(field_of([&] { DynamicModel(DynamicParameters{}, Current{0.0, nan}); }), "current.y");
  EXPECT_EQ(field_of([&] { steady_state_yaw_rate(DynamicParameters{}, nan); }), "torque");
}

}  // namespace
}  // namespace mpcg::vehicle
