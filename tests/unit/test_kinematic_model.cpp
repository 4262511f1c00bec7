#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/vehicle/kinematic_model.hpp"
#include "support/field_of.hpp"

namespace mpcg::vehicle {
namespace {

ActuatorCommand speed_and_rate(double u, double r) {
  return {u, r, 0.0, 0.0};  // surge_speed, yaw_rate, surge_force, yaw_torque
}

/// Closed form of eqs. (4)-(6) for constant u and r != 0.
VehicleState exact_turn(const VehicleState& s0, double u, double r, Current c, double t) {
  VehicleState s;
  s.psi = s0.psi + r * t;
  s.x = s0.x + u / r * (std::sin(s.psi) - std::sin(s0.psi)) + c.x * t;
  s.y = s0.y - u / r * (std::cos(s.psi) - std::cos(s0.psi)) + c.y * t;
  s.u = u;
  s.r = r;
  return s;
}

double position_error(const VehicleState& a, const VehicleState& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

using mpcg::test::field_of;

TEST(KinematicModel, StraightLineWithCurrentMatchesClosedForm) {
  const Current current{0.2, -0.1};
  const KinematicModel model(current);
  VehicleState s0;
  s0.x = 1.0;
  s0.y = -2.0;
  s0.psi = deg_to_rad(30.0);
  const double u = 0.5;
  const double t = 10.0;
  const VehicleState s = model.step(s0, speed_and_rate(u, 0.0), t, 1);
  // x = x0 + (U cos psi + nu_x) t = 1 + (0.4330127 + 0.2) * 10
  EXPECT_NEAR(s.x, 1.0 + (0.5 * std::cos(deg_to_rad(30.0)) + 0.2) * 10.0, 1e-12);
  EXPECT_NEAR(s.x, 7.330127018922193, 1e-12);
  EXPECT_NEAR(s.y, -2.0 + (0.25 - 0.1) * 10.0, 1e-12);  // = -0.5
  EXPECT_DOUBLE_EQ(s.psi, s0.psi);
  EXPECT_DOUBLE_EQ(s.u, 0.5);
  EXPECT_DOUBLE_EQ(s.r, 0.0);
}

TEST(KinematicModel, ConstantTurnInStillWaterClosesACircleOfRadiusUOverR) {
  const KinematicModel model(Current{});
  const double u = 0.5;
  const double r = deg_to_rad(12.0);    // the paper's experimental yaw-rate bound
  const double radius = u / r;          // 2.387 m
  const double period = 2.0 * kPi / r;  // 30 s
  VehicleState s0;
  s0.x = 3.0;
  s0.y = 4.0;
  s0.psi = 0.7;
  // Centre of the circle: to port of the start, one radius away.
  const double cx = s0.x - radius * std::sin(s0.psi);
  const double cy = s0.y + radius * std::cos(s0.psi);
  const int n = 240;
  VehicleState s = s0;
  for (int i = 0; i < n; ++i) {
    s = model.step(s, speed_and_rate(u, r), period / n, 4);
    EXPECT_NEAR(std::hypot(s.x - cx, s.y - cy), radius, 1e-9) << "step " << i;
  }
  EXPECT_NEAR(radius, 2.3873241463784303, 1e-12);
  EXPECT_NEAR(s.x, s0.x, 1e-9);
  EXPECT_NEAR(s.y, s0.y, 1e-9);
  EXPECT_NEAR(s.psi, s0.psi + 2.0 * kPi, 1e-12);
}

TEST(KinematicModel, ConstantTurnWithCurrentDriftsByCurrentTimesPeriod) {
  const Current current{0.2, 0.05};
  const KinematicModel model(current);
  const double u = 0.5;
  const double r = 0.25;
  const double period = 2.0 * kPi / r;  // 25.13 s
  VehicleState s = {};
  for (int i = 0; i < 100; ++i) s = model.step(s, speed_and_rate(u, r), period / 100, 4);
  EXPECT_NEAR(s.x, 0.2 * period, 1e-8);  // 5.0265 m
  EXPECT_NEAR(s.y, 0.05 * period, 1e-8);
  EXPECT_NEAR(s.x, 5.026548245743669, 1e-8);
}

TEST(KinematicModel, Rk4ErrorIsFourthOrder) {
  const Current current{0.2, 0.0};
  const KinematicModel model(current);
  const double u = 0.5;
  const double r = 0.3;
  const double t = 8.0;
  const VehicleState s0 = {0.0, 0.0, 0.4, 0.0, 0.0};
  const VehicleState exact = exact_turn(s0, u, r, current, t);
  const double e1 = position_error(model.step(s0, speed_and_rate(u, r), t, 4), exact);
  const double e2 = position_error(model.step(s0, speed_and_rate(u, r), t, 8), exact);
  const double e3 = position_error(model.step(s0, speed_and_rate(u, r), t, 16), exact);
  ASSERT_GT(e2, 0.0);
  ASSERT_GT(e3, 0.0);
  // Halving the step divides the error by 2^4 = 16.
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);
  EXPECT_NEAR(e2 / e3, 16.0, 1.0);
  EXPECT_LT(e1, 1e-3);
}

TEST(KinematicModel, SubstepsSplitTheIntervalConsistently) {
  const KinematicModel model(Current{0.1, 0.1});
  const VehicleState s0 = {0.0, 0.0, 0.0, 0.0, 0.0};
  const ActuatorCommand command = speed_and_rate(0.5, 0.2);
  // Two half-intervals of one sub-step each == one interval of two sub-steps.
  const VehicleState a = model.step(model.step(s0, command, 0.5, 1), command, 0.5, 1);
  const VehicleState b = model.step(s0, command, 1.0, 2);
  EXPECT_NEAR(a.x, b.x, 1e-15);
  EXPECT_NEAR(a.y, b.y, 1e-15);
  EXPECT_NEAR(a.psi, b.psi, 1e-15);
}

TEST(KinematicModel, ClampsTheYawRateToTheBound) {
  const double bound = deg_to_rad(12.0);
  const KinematicModel model(Current{}, bound);
  const VehicleState s0 = {};
  const VehicleState fast = model.step(s0, speed_and_rate(0.5, 1.0), 2.0, 4);
  EXPECT_DOUBLE_EQ(fast.r, bound);
  EXPECT_NEAR(fast.psi, 2.0 * bound, 1e-15);
  const VehicleState reverse = model.step(s0, speed_and_rate(0.5, -1.0), 2.0, 4);
  EXPECT_DOUBLE_EQ(reverse.r, -bound);
  // Inside the bound the command passes unchanged; a zero bound means no limit.
  EXPECT_DOUBLE_EQ(model.step(s0, speed_and_rate(0.5, 0.1), 1.0, 1).r, 0.1);
  EXPECT_DOUBLE_EQ(KinematicModel(Current{}).step(s0, speed_and_rate(0.5, 3.0), 1.0, 1).r, 3.0);
}

TEST(KinematicModel, ReportsItsActuationAndName) {
  const KinematicModel model(Current{});
  EXPECT_EQ(model.actuation(), ActuationKind::kSpeedAndYawRate);
  EXPECT_EQ(model.name(), "kinematic");
}

TEST(KinematicModel, RejectsBadInputNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const KinematicModel model(Current{});
  const VehicleState s0 = {};
  const ActuatorCommand ok = speed_and_rate(0.5, 0.1);
  EXPECT_EQ(field_of([&] { model.step(s0, ok, 0.0, 1); }), "dt");
  EXPECT_EQ(field_of([&] { model.step(s0, ok, -0.1, 1); }), "dt");
  EXPECT_EQ(field_of([&] { model.step(s0, ok, nan, 1); }), "dt");
  EXPECT_EQ(field_of([&] { model.step(s0, ok, 0.1, 0); }), "substeps");
  EXPECT_EQ(field_of([&] { model.step(s0, speed_and_rate(0.5, nan), 0.1, 1); }),
            "command.yaw_rate");
  EXPECT_EQ(field_of([&] { model.step(s0, speed_and_rate(inf, 0.0), 0.1, 1); }),
            "command.surge_speed");
  VehicleState bad = s0;
  bad.psi = nan;
  EXPECT_EQ(field_of([&] { model.step(bad, ok, 0.1, 1); }), "state.psi");
  bad = s0;
  bad.y = inf;
  EXPECT_EQ(field_of([&] { model.step(bad, ok, 0.1, 1); }), "state.y");
  EXPECT_EQ(field_of([&] { KinematicModel(Current{nan, 0.0}); }), "current.x");
  EXPECT_EQ(field_of([&] { KinematicModel(Current{}, -0.1); }), "max_yaw_rate");
}

}  // namespace
}  // namespace mpcg::vehicle
