// Closed-loop behaviour of the paper's scenario (section IV): the in-process
// simulator with the MPC, the kinematic vehicle and the indices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/closed_loop.hpp"
#include "support/field_of.hpp"

namespace mpcg::simulation {
namespace {

using guidance::LawKind;
using scenarios::Scenario;
using scenarios::VehicleKind;

// The paper's stage-1 setting: Tp = 30 s, Nsteps = 10, Kd = 1, Kbeta = 0.001,
// Kdint = 0.01 (the Scenario defaults), with the given model and d0.
Scenario stage_one(mpc::PredictionModel model, double d0) {
  Scenario scenario;
  scenario.mpc.model = model;
  scenario.d0 = d0;
  return scenario;
}

std::string field_of(const Scenario& scenario) {
  return test::field_of([&] { run_closed_loop(scenario); });
}

// A maximum-rate U-turn against the 0.2 m/s cross current: the turn indices
// follow from geometry alone, H_par = U / r_max and H_perp = 1.18 m.
TEST(PaperScenario, UTurnIndicesMatchTheGeometry) {
  const RunResult run = run_closed_loop(stage_one(mpc::PredictionModel::kLinear, 0.0));
  ASSERT_FALSE(run.legs.empty());
  const indices::EpisodeIndices& e = run.legs.front().indices;
  ASSERT_TRUE(e.H_par && e.H_perp);
  EXPECT_NEAR(*e.H_par, 1.43, 0.1);
  EXPECT_NEAR(*e.H_perp, 1.18, 0.05);
  EXPECT_NEAR(*e.H_par, 0.5 / deg_to_rad(20.0), 0.01);
}

// beta0 = +pi (the wrap boundary belongs to +pi): the bounded MPC can only
// decrease beta, so the vehicle turns to starboard (r < 0). In the paper's
// geometry (line along +y, current along +x) that swings it upstream, to
// -x, i.e. to d > 0 (the current first sets it back a little towards d < 0).
TEST(PaperScenario, TurnsUpstreamFromTheWrapBoundary) {
  const RunResult run = run_closed_loop(stage_one(mpc::PredictionModel::kLinear, 0.0));
  EXPECT_DOUBLE_EQ(run.log.front().beta, kPi);
  EXPECT_DOUBLE_EQ(run.log.front().r_ref, -deg_to_rad(20.0));
  double min_x = 0.0, max_d = 0.0;
  for (const LogRow& row : run.log) {
    if (row.t > 9.0) break;  // the half turn takes pi / r_max = 9 s
    min_x = std::min(min_x, row.x);
    max_d = std::max(max_d, row.d);
    EXPECT_LT(row.r_ref, 0.0) << "at t = " << row.t;
  }
  EXPECT_LT(min_x, -1.0);          // went upstream
  EXPECT_NEAR(max_d, 1.18, 0.05);  // and out to H_perp on the upstream side
}

class StageOneConvergence
    : public ::testing::TestWithParam<std::tuple<mpc::PredictionModel, double>> {};

// Enters the 0.1 m zone and stays there by 120 s, never commanding more than
// the 20 deg/s bound.
TEST_P(StageOneConvergence, SettlesWithinTheBound) {
  const auto [model, d0] = GetParam();
  const RunResult run = run_closed_loop(stage_one(model, d0));
  ASSERT_EQ(run.legs.size(), 1u);
  const indices::EpisodeIndices& e = run.legs.front().indices;
  EXPECT_TRUE(e.entered_zone);
  EXPECT_TRUE(e.settled);
  ASSERT_TRUE(e.t_s.has_value());
  EXPECT_LT(*e.t_s, 120.0);
  EXPECT_LE(std::abs(run.log.back().d), 0.1);
  const double bound = deg_to_rad(20.0);
  for (const LogRow& row : run.log) {
    ASSERT_LE(std::abs(row.r_ref), bound + 1e-12) << "at t = " << row.t;
  }
  EXPECT_EQ(run.solver.failures, 0);
}

INSTANTIATE_TEST_SUITE_P(BothModelsBothStarts, StageOneConvergence,
                         ::testing::Combine(::testing::Values(mpc::PredictionModel::kLinear,
                                                              mpc::PredictionModel::kSin),
                                            ::testing::Values(0.0, 5.0)));

// The crab angle: at steady state U sin(beta) cancels the 0.2 m/s current
// across the line, beta = asin(0.2 / 0.5).
TEST(PaperScenario, SteadyStateCrabsAgainstTheCurrent) {
  const RunResult run = run_closed_loop(stage_one(mpc::PredictionModel::kSin, 0.0));
  EXPECT_NEAR(run.log.back().beta, std::asin(0.4), 0.01);
}

// For small heading errors sin(beta) ~ beta: the two models fly the same path.
// docs/mpc.md's known limit of the linear model and its remedy: 2.9 m
// downstream of a line across the 0.2 m/s current, pointing across it
// (what a guidance blackout at a lawnmower corner leaves), d_int winds up
// and the vehicle never reaches the line; with the anti-windup zone it
// settles on the line and completes the mission.
Scenario blackout_start(double d_int_zone) {
  Scenario scenario;
  scenario.waypoints = {{20.0, 0.0}, {20.0, 5.0}, {0.0, 5.0}};
  scenario.d0 = -2.92;
  scenario.beta0 = -1.527;
  scenario.s0 = 0.09;
  scenario.duration = 300.0;
  scenario.mpc.d_int_zone = d_int_zone;
  return scenario;
}

TEST(AntiWindup, LinearModelReachesTheLineOnlyWithTheIntegrationZone) {
  const RunResult wound_up = run_closed_loop(blackout_start(0.0));
  EXPECT_FALSE(wound_up.mission_complete);
  EXPECT_EQ(lines_completed(wound_up), 0);
  double largest_d_int = 0.0;
  for (const LogRow& row : wound_up.log)
    largest_d_int = std::max(largest_d_int, std::abs(row.d_int));
  EXPECT_GT(largest_d_int, 50.0);  // m s

  const RunResult held = run_closed_loop(blackout_start(1.0));
  EXPECT_TRUE(held.mission_complete);
  EXPECT_EQ(lines_completed(held), 2);
  for (const LogRow& row : held.log) {
    EXPECT_LE(std::abs(row.r_ref), deg_to_rad(20.0) + 1e-12);
    // Outside the zone d_int holds still: it can only have grown near the line.
    EXPECT_LT(std::abs(row.d_int), 10.0) << "at t = " << row.t;
  }
  ASSERT_EQ(held.legs.size(), 2u);
  EXPECT_TRUE(held.legs.back().indices.settled);
}

TEST(Models, LinearAndSinAgreeForSmallBeta) {
  Scenario linear;
  linear.d0 = 0.3;
  linear.beta0 = 0.05;
  linear.current = {0.0, 0.0};
  linear.duration = 40.0;
  Scenario sin_model = linear;
  sin_model.mpc.model = mpc::PredictionModel::kSin;
  const RunResult a = run_closed_loop(linear);
  const RunResult b = run_closed_loop(sin_model);
  ASSERT_EQ(a.log.size(), b.log.size());
  double max_beta = 0.0;
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_NEAR(a.log[i].d, b.log[i].d, 0.01) << "at t = " << a.log[i].t;
    EXPECT_NEAR(a.log[i].r_ref, b.log[i].r_ref, deg_to_rad(0.5)) << "at t = " << a.log[i].t;
    max_beta = std::max(max_beta, std::abs(a.log[i].beta));
  }
  EXPECT_LT(max_beta, 0.3);  // the premise: beta stayed small
}

TEST(Scenario, BadInputIsRefusedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Scenario s;
  s.d0 = nan;
  EXPECT_EQ(field_of(s), "d0");
  s = Scenario{};
  s.beta0 = nan;
  EXPECT_EQ(field_of(s), "beta0");
  s = Scenario{};
  s.mpc.Tp = 0.0;
  EXPECT_EQ(field_of(s), "Tp");
  s = Scenario{};
  s.mpc.Nsteps = 0;
  EXPECT_EQ(field_of(s), "Nsteps");
  s = Scenario{};
  s.mpc.Kbeta = -1.0;
  EXPECT_EQ(field_of(s), "Kbeta");
  s = Scenario{};
  s.r_max = 0.0;
  EXPECT_EQ(field_of(s), "rmax-deg");
  s = Scenario{};
  s.waypoints = {{1.0, 2.0}, {1.0, 2.0}};
  EXPECT_EQ(field_of(s), "waypoints");
  s = Scenario{};
  s.waypoints = {{1.0, 2.0}};
  EXPECT_EQ(field_of(s), "waypoints");
}

TEST(Scenario, ATurnRadiusTheLegsOrTheBoundCannotHoldIsRefused) {
  Scenario s;
  s.waypoints = path::lawnmower_waypoints({0, 0}, 0.0, 50.0, 10.0, 4);
  s.turn_radius = -1.0;
  EXPECT_EQ(field_of(s), "turn-radius");
  s.turn_radius = 6.0;  // the 10 m cross legs hold two arcs of at most 5 m
  EXPECT_EQ(field_of(s), "turn-radius");
  // (U + |current|) / r_max = (0.5 + 0.2) / 0.349 = 2.0 m: 1.9 m is too tight.
  s.turn_radius = 1.9;
  EXPECT_EQ(field_of(s), "turn-radius");
  s.turn_radius = 2.1;
  s.duration = 1.0;
  EXPECT_EQ(field_of(s), "<no InputError>");
}

/// The survey of docs/scenarios.md: 4 legs of 50 m, 10 m apart, semicircle
/// turns of 5 m, a 0.2 m/s current at 45 degrees, starting on the first leg.
Scenario survey(guidance::LawKind law) {
  Scenario s;
  s.waypoints = path::lawnmower_waypoints({0, 0}, 0.0, 50.0, 10.0, 4);
  s.turn_radius = 5.0;
  s.current = {0.1414, 0.1414};
  s.d0 = 0.0;
  s.beta0 = 0.0;
  s.duration = 600.0;
  s.guidance = law;
  return s;
}

double mean_abs_d(const RunResult& run) {
  double sum = 0.0;
  for (const LogRow& row : run.log) sum += std::abs(row.d);
  return sum / static_cast<double>(run.log.size());
}

// On a path of lines and arcs every law flies the whole survey; the MPC that
// predicts along the path holds it tighter than ILOS, within its bound.
TEST(Survey, ThePathModelHoldsTheLinesAndArcsTighterThanIlos) {
  Scenario mpc = survey(LawKind::kMpc);
  mpc.mpc.path_model = true;
  const RunResult with_preview = run_closed_loop(mpc);
  const RunResult ilos = run_closed_loop(survey(LawKind::kIlos));
  ASSERT_TRUE(with_preview.mission_complete);
  ASSERT_TRUE(ilos.mission_complete);
  // 4 legs and 6 quarter-circle turns, each its own segment.
  EXPECT_EQ(with_preview.log.back().line, 9);
  EXPECT_LE(with_preview.max_abs_r_ref, deg_to_rad(20.0) + 1e-12);
  EXPECT_EQ(with_preview.solver.failures, 0);
  EXPECT_LT(mean_abs_d(with_preview), 0.8 * mean_abs_d(ilos));
}

// The survey with the defaults (the mission preset: path model,
// current estimation, anti-windup, the mission tuning's horizon and
// weights): once |d| first reaches 0.1 m it stays within 0.15 m for the rest
// of the mission, turns included, within the yaw-rate bound.
TEST(Survey, TheMissionPresetKeepsTheWholeSurveyWithinFifteenCentimetres) {
  Scenario mpc = survey(LawKind::kMpc);
  scenarios::apply_preset(mpc, scenarios::Preset::kMission);
  mpc.turn_radius = 5.0;  // the preset leaves the mission's radius to the mission
  const RunResult run = run_closed_loop(mpc);
  ASSERT_TRUE(run.mission_complete);
  const auto first_in = std::find_if(run.log.begin(), run.log.end(),
                                     [](const LogRow& row) { return std::abs(row.d) <= 0.1; });
  ASSERT_NE(first_in, run.log.end());
  double worst = 0.0;
  for (auto row = first_in; row != run.log.end(); ++row) worst = std::max(worst, std::abs(row->d));
  EXPECT_LT(worst, 0.15);
  EXPECT_LE(run.max_abs_r_ref, deg_to_rad(20.0) + 1e-12);
  EXPECT_EQ(run.solver.failures, 0);
  const RunResult ilos = run_closed_loop(survey(LawKind::kIlos));
  EXPECT_LT(mean_abs_d(run), 0.25 * mean_abs_d(ilos));
}

// The same survey with GPS fixes (sigma 0.3 m, 1 Hz, seed 7): the MPC's mean
// |d| after its first settle is below ILOS's on the same path.
TEST(Survey, WithGpsTheMissionPresetHoldsTheSurveyTighterThanIlos) {
  const auto mean_after_settle = [](const RunResult& run) {
    const auto first_in = std::find_if(run.log.begin(), run.log.end(),
                                       [](const LogRow& row) { return std::abs(row.d) <= 0.1; });
    double sum = 0.0;
    for (auto row = first_in; row != run.log.end(); ++row) sum += std::abs(row->d);
    return sum / static_cast<double>(std::distance(first_in, run.log.end()));
  };
  Scenario mpc = survey(LawKind::kMpc);
  scenarios::apply_preset(mpc, scenarios::Preset::kMission);
  mpc.turn_radius = 5.0;
  Scenario ilos = survey(LawKind::kIlos);
  for (Scenario* s : {&mpc, &ilos}) {
    s->navigation.sensor = navigation::SensorKind::kGps;
    s->navigation.seed = 7;
  }
  const RunResult with_mpc = run_closed_loop(mpc);
  const RunResult with_ilos = run_closed_loop(ilos);
  ASSERT_TRUE(with_mpc.mission_complete);
  EXPECT_LT(mean_after_settle(with_mpc), 0.8 * mean_after_settle(with_ilos));
  EXPECT_LE(with_mpc.max_abs_r_ref, deg_to_rad(20.0) + 1e-12);
}

// The paper's stage-2 pick (Tp 30, Nsteps 10, Kd 1, Kbeta 5, Kdint 0.001) in
// the paper's scenario (d0 0, beta0 pi, 0.2 m/s across): with the paper's OCP
// it does not settle within 120 s; with current estimation and the mission
// preset's anti-windup it settles within 60 s.
TEST(PaperScenario, TheStageTwoPickSettlesWithinAMinuteWithTheCurrentEstimated) {
  Scenario s = scenarios::preset_scenario(scenarios::Preset::kMission);
  s.mpc.Tp = 30.0;
  s.mpc.Nsteps = 10;
  s.mpc.Kd = 1.0;
  s.mpc.Kbeta = 5.0;
  s.mpc.Kdint = 0.001;
  s.current_estimation = true;
  const RunResult run = run_closed_loop(s);
  ASSERT_FALSE(run.legs.empty());
  const indices::EpisodeIndices& first = run.legs.front().indices;
  ASSERT_TRUE(first.settled);
  ASSERT_TRUE(first.t_s.has_value());
  EXPECT_LT(*first.t_s, 60.0);
}

// `--preset paper` is the paper's run: the indices of README's table.
TEST(PaperScenario, ThePaperPresetGivesTheReadmeIndices) {
  const RunResult run = run_closed_loop(scenarios::preset_scenario(scenarios::Preset::kPaper));
  ASSERT_FALSE(run.legs.empty());
  const indices::EpisodeIndices& first = run.legs.front().indices;
  EXPECT_NEAR(first.H_par.value_or(NAN), 1.432, 5e-4);
  EXPECT_NEAR(first.H_perp.value_or(NAN), 1.181, 5e-4);
  EXPECT_NEAR(first.A2.value_or(NAN), 3.004, 5e-4);
  EXPECT_NEAR(first.H2.value_or(NAN), 1.107, 5e-4);
  EXPECT_NEAR(first.t_s.value_or(NAN), 39.4, 0.05);
}

// A lawnmower of 4 legs: each leg is its own episode, and the mission ends.
TEST(Lawnmower, VisitsEveryLegInOrder) {
  Scenario s;
  s.waypoints = {{0, 0}, {20, 0}, {20, 5}, {0, 5}};
  s.d0 = 0.0;
  s.beta0 = 0.0;
  s.current = {0.0, 0.0};
  s.duration = 200.0;
  const RunResult run = run_closed_loop(s);
  EXPECT_TRUE(run.mission_complete);
  ASSERT_EQ(run.legs.size(), 3u);
  for (std::size_t i = 0; i < run.legs.size(); ++i)
    EXPECT_EQ(run.legs[i].line, static_cast<int>(i));
  EXPECT_LE(run.max_abs_r_ref, deg_to_rad(20.0) + 1e-12);
}

}  // namespace
}  // namespace mpcg::simulation
