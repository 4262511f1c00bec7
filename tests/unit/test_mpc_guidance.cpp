#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance/mpc_guidance.hpp"
#include "mpcg/mpc/mpc_solver.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/path/path_follower.hpp"
#include "support/field_of.hpp"

namespace mpcg::guidance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using mpcg::test::field_of;

// The paper's line (heading pi/2, n = (-1, 0): d = -x) for 10 m, then a
// second line to the west (heading pi, n = (0, -1): d = 10 - y).
path::PathFollower two_lines() {
  return path::PathFollower(path::lines_from_waypoints({{0.0, 0.0}, {0.0, 10.0}, {-10.0, 10.0}}));
}

Navigation at(double t, double x, double y, double psi) {
  return {t, x, y, psi, 0.5, 0.0};  // t, x, y, psi, u, r
}

TEST(MpcGuidance, IntegratesCrossTrackErrorWithTheTrapezoidRule) {
  MpcGuidance guidance(mpc::MpcSettings{}, two_lines(), 0.5);
  EXPECT_EQ(guidance.name(), "mpc");
  const double psi = kPi / 2.0;  // along the line
  // d = -x on the first line: d = 1.0, 1.5, 0.5, -0.5 at t = 0, 0.125, 0.25, 0.5.
  GuidanceOutput out = guidance.step(at(0.0, -1.0, 0.0, psi));
  EXPECT_NEAR(out.frame.d, 1.0, 1e-12);
  EXPECT_EQ(out.d_int, 0.0);  // d_int0 = 0
  EXPECT_FALSE(out.line_switched);
  EXPECT_EQ(out.line, 0u);
  out = guidance.step(at(0.125, -1.5, 0.1, psi));
  EXPECT_NEAR(out.d_int, 0.5 * 0.125 * (1.0 + 1.5), 1e-12);  // 0.15625
  out = guidance.step(at(0.25, -0.5, 0.2, psi));
  EXPECT_NEAR(out.d_int, 0.15625 + 0.5 * 0.125 * (1.5 + 0.5), 1e-12);  // 0.28125
  out = guidance.step(at(0.5, 0.5, 0.3, psi));  // a longer step, d changes sign
  EXPECT_NEAR(out.d_int, 0.28125 + 0.5 * 0.25 * (0.5 - 0.5), 1e-12);
  EXPECT_NEAR(out.frame.d, -0.5, 1e-12);
  EXPECT_NEAR(out.frame.s, 0.3, 1e-12);
  EXPECT_NEAR(out.frame.beta, 0.0, 1e-12);
}

TEST(MpcGuidance, PassesTheMeasuredStateAndItsIntegralToTheSolver) {
  // Cold solves only, so the reference depends on this sample's state alone
  // and a stand-alone solver fed (d, beta, d_int) by hand must agree.
  mpc::MpcSettings settings;
  settings.ipopt.max_solve_time = 10.0;  // success must not depend on machine load
  settings.ipopt.warm_start = false;
  MpcGuidance guidance(settings, two_lines(), 0.5);
  mpc::MpcSolver reference(settings);
  const double psi = kPi / 2.0 + 0.2;  // beta = 0.2
  const std::vector<double> xs = {-2.0, -2.2, -2.1};
  const std::vector<double> ts = {0.0, 0.125, 0.25};
  double d_int = 0.0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const GuidanceOutput out = guidance.step(at(ts[k], xs[k], 1.0, psi));
    if (k > 0) d_int += 0.5 * (ts[k] - ts[k - 1]) * (-xs[k - 1] - xs[k]);
    const mpc::MpcSolution expected = reference.solve({-xs[k], 0.2, d_int});
    EXPECT_NEAR(out.d_int, d_int, 1e-12);
    EXPECT_NEAR(out.r_ref, expected.r_ref, 1e-9) << "sample " << k;
    EXPECT_EQ(out.iterations, expected.iterations);
    EXPECT_EQ(out.kind, ReferenceKind::kYawRate);
    EXPECT_EQ(out.surge_ref, 0.5);
    ASSERT_TRUE(out.solver.has_value());
    EXPECT_EQ(out.solver->status, mpc::SolverStatus::kSolved);
    EXPECT_EQ(out.solver->source, mpc::ReferenceSource::kOptimal);
    EXPECT_LE(std::abs(out.r_ref), settings.r_max);
  }
}

TEST(MpcGuidance, ResetsTheIntegralAndTheWarmStartOnALineSwitch) {
  mpc::MpcSettings settings;             // warm start on
  settings.ipopt.max_solve_time = 10.0;  // success must not depend on machine load
  MpcGuidance guidance(settings, two_lines(), 0.5);
  const double psi = kPi / 2.0 + 0.1;
  GuidanceOutput out;
  for (int k = 0; k < 4; ++k) {
    out = guidance.step(at(0.125 * k, -1.0, 9.0 + 0.2 * k, psi));  // d = 1 throughout
    ASSERT_FALSE(out.line_switched);
    EXPECT_NEAR(out.d_int, 0.125 * k, 1e-12);
  }
  // Samples 1..3 are warm; the next one crosses y = 10 onto the second line.
  const int warm_iterations = out.iterations;
  out = guidance.step(at(0.5, -1.0, 10.2, psi));
  ASSERT_TRUE(out.line_switched);
  EXPECT_EQ(out.line, 1u);
  EXPECT_EQ(out.d_int, 0.0);
  // Second line, heading pi: d = 10 - y = -0.2, s = 1, beta = psi - pi.
  EXPECT_NEAR(out.frame.d, -0.2, 1e-12);
  EXPECT_NEAR(out.frame.s, 1.0, 1e-12);
  EXPECT_NEAR(out.frame.beta, 0.1 - kPi / 2.0, 1e-12);
  // The solve after the switch is a cold one: exactly what a fresh solver does.
  mpc::MpcSolver fresh(settings);
  const mpc::MpcSolution cold = fresh.solve({out.frame.d, out.frame.beta, 0.0});
  EXPECT_EQ(out.iterations, cold.iterations);
  EXPECT_NEAR(out.r_ref, cold.r_ref, 1e-9);
  EXPECT_GT(cold.iterations, warm_iterations);
  // Integration restarts from the switch sample's d on the new line.
  out = guidance.step(at(0.625, -1.0, 10.4, psi));
  EXPECT_FALSE(out.line_switched);
  EXPECT_NEAR(out.d_int, 0.5 * 0.125 * (-0.2 - 0.4), 1e-12);
}

TEST(MpcGuidance, NonFiniteNavigationIsRefused) {
  MpcGuidance guidance(mpc::MpcSettings{}, two_lines(), 0.5);
  Navigation n = at(0.0, 0.0, 0.0, kPi / 2.0);
  n.x = kNaN;
  EXPECT_EQ(field_of([&] { guidance.step(n); }), "navigation.x");
  n = at(0.0, 0.0, 0.0, kNaN);
  EXPECT_EQ(field_of([&] { guidance.step(n); }), "navigation.psi");
  n = at(kNaN, 0.0, 0.0, 0.0);
  EXPECT_EQ(field_of([&] { guidance.step(n); }), "navigation.t");
  n = at(0.0, 0.0, std::numeric_limits<double>::infinity(), 0.0);
  EXPECT_EQ(field_of([&] { guidance.step(n); }), "navigation.y");
  EXPECT_THROW(guidance.step(n), InputError);
  // A refused sample leaves no trace: the next good one starts d_int at 0.
  const GuidanceOutput out = guidance.step(at(1.0, -1.0, 0.0, kPi / 2.0));
  EXPECT_EQ(out.d_int, 0.0);
}

TEST(MpcGuidance, RefusesANonPositiveSurgeSpeedAndBadSettings) {
  EXPECT_EQ(field_of([] { MpcGuidance g(mpc::MpcSettings{}, two_lines(), 0.0); }), "surge_speed");
  mpc::MpcSettings bad;
  bad.Tp = -1.0;
  EXPECT_EQ(field_of([&] { MpcGuidance g(bad, two_lines(), 0.5); }), "Tp");
}

}  // namespace
}  // namespace mpcg::guidance
