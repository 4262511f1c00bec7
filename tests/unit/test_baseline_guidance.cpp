// The baseline guidance laws on their own: LCF (virtual target, approach
// angle) and ILOS / LOS (lookahead, integral state), without a vehicle.
#include <gtest/gtest.h>

#include <cmath>

#include "mpcg/common/angles.hpp"
#include "mpcg/guidance/baseline_guidance.hpp"
#include "support/field_of.hpp"

namespace mpcg::guidance {
namespace {

path::PathFollower x_axis_line() {
  return path::PathFollower(path::lines_from_waypoints({{0.0, 0.0}, {100.0, 0.0}}));
}

TEST(Lcf, HeadingReferenceIsTheApproachAngle) {
  LcfParameters p;
  LcfGuidance lcf(p, x_axis_line(), 0.2);
  const GuidanceOutput out = lcf.step({0.0, 10.0, 3.0, 0.0, 0.2, 0.01});
  EXPECT_EQ(out.kind, ReferenceKind::kHeading);
  EXPECT_DOUBLE_EQ(out.heading_ref, -p.approach_angle * std::tanh(p.k_delta * 3.0));
  EXPECT_DOUBLE_EQ(out.r_ref, 0.01);  // no demand: the measured rate is reported
  EXPECT_DOUBLE_EQ(out.surge_ref, 0.2);
  // Right of the line the vehicle is sent left, at most theta_a.
  const GuidanceOutput right = lcf.step({0.125, 10.0, -50.0, 0.0, 0.2, 0.0});
  EXPECT_NEAR(right.heading_ref, p.approach_angle, 1e-9);
}

// The virtual target starts at the vehicle's projection and closes a gap
// s1 as exp(-k_target t): V = (s1^2 + y1^2) / 2 decreases.
TEST(Lcf, VirtualTargetCatchesUpAndTheLyapunovFunctionDecreases) {
  LcfParameters p;
  LcfGuidance lcf(p, x_axis_line(), 0.2);
  lcf.step({0.0, 10.0, 0.0, 0.0, 0.2, 0.0});
  EXPECT_DOUBLE_EQ(lcf.target_s(), 10.0);
  // The vehicle jumps 2 m ahead (e.g. a navigation reset) and then holds
  // still: the target follows at k_target s1.
  double previous = 1e9;
  const double dt = 0.01;
  for (int k = 1; k <= 1000; ++k) {
    lcf.step({k * dt, 12.0, 0.0, 0.0, 0.0, 0.0});
    EXPECT_LT(lcf.lyapunov(), previous);
    previous = lcf.lyapunov();
  }
  // Explicit Euler of s1' = -k s1, 1000 steps of 0.01 s from 2 m.
  EXPECT_NEAR(12.0 - lcf.target_s(), 2.0 * std::pow(1.0 - p.k_target * dt, 1000), 1e-9);
}

TEST(Ilos, PlainLosHeadingAndItsSign) {
  IlosParameters p;
  p.sigma = 0.0;
  IlosGuidance los(p, x_axis_line(), 0.5);
  EXPECT_EQ(los.name(), "los");
  // d > 0 (left of the line): steer right, psi_ref < psi_L.
  const GuidanceOutput out = los.step({0.0, 5.0, 1.0, 0.0, 0.5, 0.0});
  EXPECT_DOUBLE_EQ(out.heading_ref, -std::atan(1.0 / p.lookahead));
  EXPECT_EQ(out.kind, ReferenceKind::kHeading);
}

// y_int' = Delta d / ((d + sigma y_int)^2 + Delta^2), explicit Euler.
TEST(Ilos, IntegralStateFollowsItsLaw) {
  IlosParameters p;  // Delta = 2, sigma = 0.1
  IlosGuidance ilos(p, x_axis_line(), 0.5);
  EXPECT_EQ(ilos.name(), "ilos");
  ilos.step({0.0, 5.0, 0.5, 0.0, 0.5, 0.0});
  EXPECT_DOUBLE_EQ(ilos.y_int(), 0.0);
  const GuidanceOutput out = ilos.step({1.0, 5.0, 0.5, 0.0, 0.5, 0.0});
  const double expected = 1.0 * 2.0 * 0.5 / (0.5 * 0.5 + 4.0);
  EXPECT_DOUBLE_EQ(ilos.y_int(), expected);
  EXPECT_DOUBLE_EQ(out.d_int, expected);
  EXPECT_DOUBLE_EQ(out.heading_ref, -std::atan((0.5 + 0.1 * expected) / 2.0));
}

TEST(Ilos, IntegralRestartsOnANewLine) {
  IlosGuidance ilos({}, path::PathFollower(path::lines_from_waypoints({{0, 0}, {10, 0}, {10, 10}})),
                    0.5);
  ilos.step({0.0, 5.0, 0.5, 0.0, 0.5, 0.0});
  ilos.step({1.0, 5.0, 0.5, 0.0, 0.5, 0.0});
  EXPECT_GT(ilos.y_int(), 0.0);
  const GuidanceOutput out = ilos.step({2.0, 10.0, 0.5, 0.0, 0.5, 0.0});
  EXPECT_TRUE(out.line_switched);
  EXPECT_DOUBLE_EQ(ilos.y_int(), 0.0);
}

TEST(Baselines, BadParametersAreRefusedNamingTheKey) {
  LcfParameters lcf;
  lcf.approach_angle = deg_to_rad(100.0);
  EXPECT_EQ(test::field_of([&] { validate(lcf); }), "lcf-approach-angle-deg");
  lcf = {};
  lcf.k_target = 0.0;
  EXPECT_EQ(test::field_of([&] { validate(lcf); }), "lcf-k-target");
  IlosParameters ilos;
  ilos.lookahead = -1.0;
  EXPECT_EQ(test::field_of([&] { validate(ilos); }), "los-lookahead");
  ilos = {};
  ilos.sigma = -0.1;
  EXPECT_EQ(test::field_of([&] { validate(ilos); }), "ilos-sigma");
}

}  // namespace
}  // namespace mpcg::guidance
