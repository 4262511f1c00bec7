// The baselines in closed loop and the paper's experiments (section V) in
// simulation: LCF-PID, ILOS-PID and MPC-PID on the dynamic vehicle with
// GPS / USBL navigation.
#include <gtest/gtest.h>

#include <cmath>

#include "mpcg/common/angles.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/closed_loop.hpp"
#include "mpcg/simulation/run_output.hpp"

namespace mpcg::simulation {
namespace {

using guidance::LawKind;
using scenarios::Scenario;
using scenarios::VehicleKind;

/// A line along the earth x axis, the vehicle 5 m to its left, parallel.
Scenario line_scenario(LawKind guidance, VehicleKind vehicle) {
  Scenario s;
  s.guidance = guidance;
  s.vehicle = vehicle;
  s.waypoints = {{0.0, 0.0}, {1000.0, 0.0}};
  s.d0 = 5.0;
  s.beta0 = 0.0;
  s.U = 0.2;
  s.current = {0.0, 0.0};
  s.duration = 200.0;
  return s;
}

double max_abs_d_after(const RunResult& run, double t) {
  double max_d = 0.0;
  for (const LogRow& row : run.log) {
    if (row.t >= t) max_d = std::max(max_d, std::abs(row.d));
  }
  return max_d;
}

class ConvergesToALine : public ::testing::TestWithParam<LawKind> {};

// From 5 m off, on the dynamic vehicle with the heading PID on yaw torque:
// within 5 cm of the line over the last 50 s, and pointing along it.
TEST_P(ConvergesToALine, OnTheDynamicVehicle) {
  const RunResult run = run_closed_loop(line_scenario(GetParam(), VehicleKind::kDynamic));
  EXPECT_LT(max_abs_d_after(run, 150.0), 0.05);
  EXPECT_NEAR(run.log.back().beta, 0.0, 0.01);
  EXPECT_GT(run.log.back().s, 30.0);  // and it made way along it
}

INSTANTIATE_TEST_SUITE_P(Baselines, ConvergesToALine,
                         ::testing::Values(LawKind::kLcf, LawKind::kIlos, LawKind::kLos),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

/// The paper's simulation current: 0.2 m/s across a line along y, U = 0.5.
Scenario cross_current(LawKind guidance) {
  Scenario s = line_scenario(guidance, VehicleKind::kKinematic);
  s.waypoints = {{0.0, 0.0}, {0.0, 1000.0}};
  s.U = 0.5;
  s.current = {0.2, 0.0};
  s.d0 = 0.0;
  s.duration = 300.0;
  return s;
}

// Plain LOS settles where the lookahead angle balances the current across
// the line, nu_n = current . n = 0.2 * (-1) = -0.2 m/s: U sin(beta) = -nu_n
// with beta = -atan(d / Delta) gives d = -Delta tan(asin(-nu_n / U)) =
// -0.873 m for Delta = 2 m. ILOS's integral state removes that offset.
TEST(CrossCurrent, IlosRemovesTheOffsetPlainLosDoesNot) {
  const RunResult los = run_closed_loop(cross_current(LawKind::kLos));
  const RunResult ilos = run_closed_loop(cross_current(LawKind::kIlos));
  const double expected_los = -2.0 * std::tan(std::asin(0.2 / 0.5));
  EXPECT_NEAR(expected_los, -0.8729, 1e-4);
  EXPECT_NEAR(los.log.back().d, expected_los, 0.01);
  EXPECT_LT(max_abs_d_after(ilos, 250.0), 0.02);
  // The integral state settles at the value that holds the crab angle:
  // -atan(sigma y_int / Delta) = asin(0.4) (d = 0).
  EXPECT_NEAR(ilos.log.back().d_int, -2.0 * std::tan(std::asin(0.4)) / 0.1, 0.3);
}

struct Scheme {
  RunResult run;
  double max_abs_r_deg = 0.0;
};

Scheme run_scheme(const std::string& experiment, LawKind guidance) {
  Scenario s = scenarios::experiment_scenario(experiment);
  s.guidance = guidance;
  Scheme scheme{run_closed_loop(s), 0.0};
  for (const LogRow& row : scheme.run.log)
    scheme.max_abs_r_deg = std::max(scheme.max_abs_r_deg, rad_to_deg(std::abs(row.r)));
  return scheme;
}

class Experiment : public ::testing::TestWithParam<const char*> {};

// The paper's claim (section V): both schemes complete the lawnmower;
// MPC-PID keeps the actual yaw rate within 12 deg/s plus the tracking margin
// of 0.5 deg/s (docs/baselines.md), LCF-PID, whose heading PID sets torque,
// exceeds it (here by ~98 %: the torque saturates at the vehicle's 24.6 deg/s).
TEST_P(Experiment, MpcStaysWithinTheBoundLcfExceedsIt) {
  const Scheme mpc = run_scheme(GetParam(), LawKind::kMpc);
  const Scheme lcf = run_scheme(GetParam(), LawKind::kLcf);
  for (const Scheme* scheme : {&mpc, &lcf}) {
    EXPECT_TRUE(scheme->run.mission_complete);
    EXPECT_EQ(lines_completed(scheme->run), 7);
  }
  EXPECT_LE(mpc.max_abs_r_deg, 12.0 + 0.5);
  EXPECT_GT(lcf.max_abs_r_deg, 1.5 * 12.0);
  EXPECT_LT(lcf.max_abs_r_deg, 24.7);  // the dynamic model's largest steady rate
  EXPECT_EQ(mpc.run.solver.failures, 0);
}

INSTANTIATE_TEST_SUITE_P(SectionV, Experiment, ::testing::Values("surface", "underwater"));

// The underwater run meets USBL outliers and the gate rejects every one.
TEST(Experiment, UnderwaterOutliersAreAllRejected) {
  const Scheme mpc = run_scheme("underwater", LawKind::kMpc);
  EXPECT_GT(mpc.run.navigation.outliers, 0);
  EXPECT_EQ(mpc.run.navigation.outliers_rejected, mpc.run.navigation.outliers);
  EXPECT_LT(mpc.run.navigation.max_error, 0.5);
}

// The shipped YAML files are the built-in scenarios, key for key.
TEST(Experiment, ConfigFilesAreTheBuiltInScenarios) {
  for (const char* name : {"surface", "underwater"}) {
    Scenario loaded;
    scenarios::apply_yaml_file(
        loaded, std::string(MPCG_SOURCE_DIR) + "/config/experiment-" + name + ".yaml");
    EXPECT_EQ(scenario_json(loaded), scenario_json(scenarios::experiment_scenario(name))) << name;
  }
}

// Same seed, same run; another seed, other noise.
TEST(Experiment, TheSeedMakesTheRunReproducible) {
  Scenario s = scenarios::experiment_scenario("surface");
  s.duration = 30.0;
  const RunResult a = run_closed_loop(s), b = run_closed_loop(s);
  s.navigation.seed = 2;
  const RunResult c = run_closed_loop(s);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) ASSERT_EQ(a.log[i].x_nav, b.log[i].x_nav);
  EXPECT_NE(a.log.back().x_nav, c.log.back().x_nav);
}

}  // namespace
}  // namespace mpcg::simulation
