#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "mpcg/common/input_error.hpp"
#include "mpcg/mpc/mpc_solver.hpp"
#include "support/field_of.hpp"
#include "support/mpc_fixtures.hpp"

namespace mpcg::mpc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using mpcg::test::field_of;

using mpcg::test::exact_linear;
using mpcg::test::stage1;

// ------------------------------------------------------------- solutions

TEST(MpcSolver, OnTheLineAndAlignedTheSolutionIsZero) {
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    MpcSolver solver(stage1(model));
    const MpcSolution solution = solver.solve({0.0, 0.0, 0.0});
    EXPECT_TRUE(succeeded(solution.status)) << to_string(solution.status);
    EXPECT_EQ(solution.source, ReferenceSource::kOptimal);
    EXPECT_NEAR(solution.r_ref, 0.0, 1e-6);
    EXPECT_NEAR(solution.cost, 0.0, 1e-8);
    EXPECT_GE(solution.cost, -1e-12);
    EXPECT_GT(solution.iterations, 0);
    EXPECT_GE(solution.solve_ms, 0.0);
    for (const PredictedPoint& p : solver.predicted_horizon(1.0)) {
      EXPECT_NEAR(p.state.d, 0.0, 1e-6);
      EXPECT_NEAR(p.state.beta, 0.0, 1e-6);
      EXPECT_NEAR(p.r, 0.0, 1e-6);
    }
  }
}

TEST(MpcSolver, ReferenceStaysWithinTheYawRateBound) {
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    MpcSolver solver(stage1(model));
    const double r_max = solver.settings().r_max;
    bool saturated = false;
    for (double d : {-20.0, -5.0, 0.0, 0.5, 5.0, 20.0}) {
      for (double beta : {-kPi, -1.5, -0.2, 0.0, 0.3, 2.0, kPi}) {
        solver.reset();
        const MpcSolution solution = solver.solve({d, beta, 0.0});
        EXPECT_TRUE(succeeded(solution.status))
            << "d " << d << " beta " << beta << ": " << to_string(solution.status);
        EXPECT_LE(std::abs(solution.r_ref), r_max) << "d " << d << " beta " << beta;
        saturated = saturated || std::abs(solution.r_ref) > r_max - 1e-6;
      }
    }
    EXPECT_TRUE(saturated);  // the bound was active somewhere
  }
}

TEST(MpcSolver, FailedSolveWithoutPlanUsesTheBoundedFallbackLaw) {
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    MpcSettings s = stage1(model);
    s.ipopt.max_iter = 1;
    MpcSolver solver(s);
    for (const ModelState& x : {ModelState{0.0, kPi, 0.0}, ModelState{5.0, 0.0, 0.0},
                                ModelState{-30.0, -2.0, 4.0}, ModelState{0.3, 0.05, 0.0}}) {
      const MpcSolution solution = solver.solve(x);
      EXPECT_FALSE(succeeded(solution.status));
      EXPECT_EQ(solution.status, SolverStatus::kMaxIterations) << to_string(solution.status);
      EXPECT_EQ(solution.source, ReferenceSource::kFallbackLaw);
      EXPECT_LE(std::abs(solution.r_ref), s.r_max);
      EXPECT_EQ(solution.r_ref, solver.fallback_law(x));
    }
    EXPECT_TRUE(solver.predicted_horizon(1.0).empty());
    // The fallback turns a reversed vehicle at the full rate, towards smaller beta.
    EXPECT_EQ(solver.fallback_law({0.0, kPi, 0.0}), -s.r_max);
    EXPECT_EQ(solver.fallback_law({0.0, -kPi, 0.0}), s.r_max);
  }
}

TEST(MpcSolver, FailedSolveAfterASuccessFollowsThePreviousPlan) {
  MpcSolver solver(stage1());
  const double r_max = solver.settings().r_max;
  const MpcSolution good = solver.solve({2.0, 0.5, 0.0});
  ASSERT_TRUE(succeeded(good.status));
  const std::vector<PredictedPoint> plan = solver.predicted_horizon(0.125);
  ASSERT_GT(plan.size(), 2u);
  // beta = 4 > pi lies outside the model's bound and cannot be brought inside
  // it before the first collocation point at 20 deg/s: infeasible.
  const MpcSolution bad = solver.solve({2.0, 4.0, 0.0});
  EXPECT_FALSE(succeeded(bad.status)) << to_string(bad.status);
  EXPECT_EQ(bad.source, ReferenceSource::kPreviousPlan);
  EXPECT_LE(std::abs(bad.r_ref), r_max);
  EXPECT_DOUBLE_EQ(bad.r_ref, plan[1].r);  // the old plan, one sample on
  // The next good solve is optimal again.
  const MpcSolution again = solver.solve({2.0, 0.5, 0.0});
  EXPECT_TRUE(succeeded(again.status));
  EXPECT_EQ(again.source, ReferenceSource::kOptimal);
  EXPECT_NEAR(again.r_ref, good.r_ref, 1e-5);
}

// beta0 = +pi (the wrap convention's side of the boundary): beta can only
// decrease, so the vehicle turns to starboard at the full rate. The sin
// model must not stay at its stationary point d = 0, beta = pi.
TEST(MpcSolver, ReversedVehicleTurnsToStarboardAtFullRateWithBothModels) {
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    for (double d0 : {0.0, 5.0}) {
      SCOPED_TRACE(std::string(to_string(model)) + " d0 = " + std::to_string(d0));
      MpcSolver solver(stage1(model));
      const double r_max = solver.settings().r_max;
      const MpcSolution solution = solver.solve({d0, kPi, 0.0});
      ASSERT_TRUE(succeeded(solution.status)) << to_string(solution.status);
      EXPECT_EQ(solution.source, ReferenceSource::kOptimal);
      EXPECT_NEAR(solution.r_ref, -r_max, 1e-6);
      const std::vector<PredictedPoint> horizon = solver.predicted_horizon(0.5);
      ASSERT_EQ(horizon.size(), 61u);
      EXPECT_NEAR(horizon[0].state.beta, kPi, 1e-9);
      // The full-rate turn lasts (at least) until beta reaches 0 at t = pi / r_max
      // = 9 s: beta = pi - r_max t, decreasing.
      for (int k = 1; k <= 18; ++k) {
        EXPECT_NEAR(horizon[k].r, -r_max, 1e-7) << "t = " << horizon[k].t;
        EXPECT_LT(horizon[k].state.beta, horizon[k - 1].state.beta) << "t = " << horizon[k].t;
        EXPECT_NEAR(horizon[k].state.beta, kPi - r_max * horizon[k].t, 1e-5);
      }
      EXPECT_NEAR(horizon[18].state.beta, 0.0, 1e-5);
    }
  }
}

TEST(MpcSolver, LinearAndSinModelsAgreeForSmallHeadingErrors) {
  MpcSolver linear(stage1(PredictionModel::kLinear));
  MpcSolver sine(stage1(PredictionModel::kSin));
  const ModelState x{0.3, 0.05, 0.0};
  const MpcSolution a = linear.solve(x);
  const MpcSolution b = sine.solve(x);
  ASSERT_TRUE(succeeded(a.status));
  ASSERT_TRUE(succeeded(b.status));
  ASSERT_GT(std::abs(a.r_ref), 1e-3);  // a real correction, not zero
  EXPECT_NEAR(b.r_ref, a.r_ref, 0.03 * std::abs(a.r_ref));
  EXPECT_NEAR(b.cost, a.cost, 0.03 * a.cost);
  const std::vector<PredictedPoint> pa = linear.predicted_horizon(0.25);
  const std::vector<PredictedPoint> pb = sine.predicted_horizon(0.25);
  ASSERT_EQ(pa.size(), pb.size());
  double d_gap = 0.0, beta_gap = 0.0, beta_peak = 0.0;
  for (std::size_t k = 0; k < pa.size(); ++k) {
    d_gap = std::max(d_gap, std::abs(pa[k].state.d - pb[k].state.d));
    beta_gap = std::max(beta_gap, std::abs(pa[k].state.beta - pb[k].state.beta));
    beta_peak = std::max(beta_peak, std::abs(pa[k].state.beta));
  }
  // The premise: beta stays small (sin(0.4) / 0.4 = 0.974).
  EXPECT_LT(beta_peak, 0.4);
  EXPECT_LT(d_gap, 0.005);  // m, against d0 = 0.3 m
  EXPECT_LT(beta_gap, 0.01);
}

// Re-simulates a linear-model plan in closed form from its own controls and
// returns the largest gaps in d, beta and d_int over the horizon.
struct Gaps {
  double d = 0.0, beta = 0.0, d_int = 0.0;
};

Gaps resimulation_gaps(const MpcSettings& s, const ModelState& x0) {
  MpcSolver solver(s);
  const MpcSolution solution = solver.solve(x0);
  EXPECT_TRUE(succeeded(solution.status));
  const std::vector<PredictedPoint> horizon = solver.predicted_horizon(0.25);
  EXPECT_EQ(horizon.size(), 121u);  // 0, 0.25, ..., 30
  if (horizon.size() != 121u) return {1e9, 1e9, 1e9};
  EXPECT_NEAR(solution.r_ref, horizon[0].r, 1e-7);  // r_ref is the clamped first control
  // The controls, read in the middle of each 3 s interval.
  std::vector<double> u(10);
  for (int c = 0; c < 10; ++c) {
    u[c] = horizon[12 * c + 6].r;
    EXPECT_LE(std::abs(u[c]), s.r_max + 1e-7);  // Ipopt's bound relaxation
    for (int k = 12 * c; k < 12 * (c + 1); ++k) EXPECT_EQ(horizon[k].r, u[c]) << "k " << k;
  }
  Gaps gaps;
  for (const PredictedPoint& p : horizon) {
    const int c = std::min(9, static_cast<int>(p.t / 3.0));
    ModelState x = x0;
    for (int k = 0; k < c; ++k) x = exact_linear(x, u[k], 3.0, s.U, s.nu_hat);
    x = exact_linear(x, u[c], p.t - 3.0 * c, s.U, s.nu_hat);
    gaps.d = std::max(gaps.d, std::abs(p.state.d - x.d));
    gaps.beta = std::max(gaps.beta, std::abs(p.state.beta - x.beta));
    gaps.d_int = std::max(gaps.d_int, std::abs(p.state.d_int - x.d_int));
  }
  // The plan steers towards the line: d at the end of the horizon is small.
  EXPECT_LT(std::abs(horizon.back().state.d), 0.5);
  return gaps;
}

TEST(MpcSolver, LinearPlanMatchesAClosedFormResimulation) {
  MpcSettings s = stage1();
  s.nu_hat = 0.05;
  // No control at its bound: the collocation is exact and so is the plan.
  const Gaps inside = resimulation_gaps(s, {0.4, 0.05, 0.0});
  EXPECT_LT(inside.d, 1e-9);
  EXPECT_LT(inside.beta, 1e-9);
  EXPECT_LT(inside.d_int, 1e-8);
  // Saturated controls: Ipopt moves variables at a bound by its relaxation
  // (1e-8) when it returns, which the 30 s integration carries along.
  const Gaps saturated = resimulation_gaps(s, {2.0, 0.5, -1.0});
  EXPECT_LT(saturated.d, 1e-5);
  EXPECT_LT(saturated.beta, 1e-6);
  EXPECT_LT(saturated.d_int, 1e-4);
}

// ---------------------------------------------------------------- input

TEST(MpcSolver, NonFiniteStateIsRefusedNamingTheField) {
  MpcSolver solver(stage1());
  EXPECT_EQ(field_of([&] { solver.solve({kNaN, 0.0, 0.0}); }), "state.d");
  EXPECT_EQ(field_of([&] { solver.solve({0.0, kNaN, 0.0}); }), "state.beta");
  EXPECT_EQ(field_of([&] { solver.solve({0.0, 0.0, kNaN}); }), "state.d_int");
  EXPECT_EQ(field_of([&] { solver.solve({kInf, 0.0, 0.0}); }), "state.d");
  EXPECT_THROW(solver.solve({0.0, kNaN, 0.0}), InputError);
  // The solver is still usable afterwards.
  EXPECT_TRUE(succeeded(solver.solve({0.0, 0.0, 0.0}).status));
}

TEST(MpcSettings, ValidateRefusesBadValuesNamingTheField) {
  struct Case {
    const char* field;
    void (*apply)(MpcSettings&);
  };
  const std::vector<Case> cases = {
      {"Tp", [](MpcSettings& s) { s.Tp = 0.0; }},
      {"Tp", [](MpcSettings& s) { s.Tp = -30.0; }},
      {"Tp", [](MpcSettings& s) { s.Tp = kNaN; }},
      {"Tp", [](MpcSettings& s) { s.Tp = kInf; }},
      {"Tp", [](MpcSettings& s) { s.Tp = 7.19e307; }},  // would spin the roll-out for ever
      {"Tp", [](MpcSettings& s) { s.Tp = 3600.5; }},
      // Issue 17: a horizon too short for its step spun predicted_horizon.
      {"Tp", [](MpcSettings& s) { s.Tp = 1e-300; }},
      {"Tp", [](MpcSettings& s) { s.Tp = 0.09; }},
      {"Tp", [](MpcSettings& s) { s.Tp = 300.5; }},
      {"r_max", [](MpcSettings& s) { s.r_max = 1e300; }},
      {"U", [](MpcSettings& s) { s.U = 1e300; }},
      {"Ts", [](MpcSettings& s) { s.Ts = 1e-9; }},
      {"Kd", [](MpcSettings& s) { s.Kd = 1e300; }},
      {"nu_hat", [](MpcSettings& s) { s.nu_hat = 1e300; }},
      {"d_int_zone", [](MpcSettings& s) { s.d_int_zone = 1e300; }},
      {"beta_bound", [](MpcSettings& s) { s.beta_bound = 4.0; }},
      {"ipopt.max_iter", [](MpcSettings& s) { s.ipopt.max_iter = 10001; }},
      {"ipopt.tol", [](MpcSettings& s) { s.ipopt.tol = 2.0; }},
      {"ipopt.acceptable_tol", [](MpcSettings& s) { s.ipopt.acceptable_tol = 1e300; }},
      {"ipopt.max_solve_time", [](MpcSettings& s) { s.ipopt.max_solve_time = 10.5; }},
      {"Nsteps", [](MpcSettings& s) { s.Nsteps = 0; }},
      {"Nsteps", [](MpcSettings& s) { s.Nsteps = -3; }},
      {"Ts", [](MpcSettings& s) { s.Ts = 0.0; }},
      {"Ts", [](MpcSettings& s) { s.Ts = kNaN; }},
      {"Kd", [](MpcSettings& s) { s.Kd = -1.0; }},
      {"Kd", [](MpcSettings& s) { s.Kd = kNaN; }},
      {"Kbeta", [](MpcSettings& s) { s.Kbeta = -0.001; }},
      {"Kbeta", [](MpcSettings& s) { s.Kbeta = kNaN; }},
      {"Kdint", [](MpcSettings& s) { s.Kdint = -0.01; }},
      {"Kdint", [](MpcSettings& s) { s.Kdint = kNaN; }},
      {"U", [](MpcSettings& s) { s.U = 0.0; }},
      {"U", [](MpcSettings& s) { s.U = kNaN; }},
      {"r_max", [](MpcSettings& s) { s.r_max = 0.0; }},
      {"r_max", [](MpcSettings& s) { s.r_max = -0.1; }},
      {"r_max", [](MpcSettings& s) { s.r_max = kNaN; }},
      {"beta_bound", [](MpcSettings& s) { s.beta_bound = 0.0; }},
      {"nu_hat", [](MpcSettings& s) { s.nu_hat = kNaN; }},
      {"collocation_degree", [](MpcSettings& s) { s.collocation_degree = 0; }},
      {"collocation_degree", [](MpcSettings& s) { s.collocation_degree = 6; }},
      {"elements_per_interval", [](MpcSettings& s) { s.elements_per_interval = 0; }},
      // A bound on the NLP's size: a GuidanceConfig may ask for Nsteps =
      // 2^31 - 1.
      {"Nsteps", [](MpcSettings& s) { s.Nsteps = 201; }},
      {"Nsteps", [](MpcSettings& s) { s.Nsteps = 2147483647; }},
      {"elements_per_interval", [](MpcSettings& s) { s.elements_per_interval = 2147483647; }},
      {"elements_per_interval",
       [](MpcSettings& s) {
         s.Nsteps = 100;
         s.elements_per_interval = 11;
       }},
      {"ipopt.tol", [](MpcSettings& s) { s.ipopt.tol = 0.0; }},
      {"ipopt.max_iter", [](MpcSettings& s) { s.ipopt.max_iter = 0; }},
      {"ipopt.max_solve_time", [](MpcSettings& s) { s.ipopt.max_solve_time = kNaN; }},
      {"ipopt.max_solve_time", [](MpcSettings& s) { s.ipopt.max_solve_time = 1e300; }},
  };
  for (const Case& c : cases) {
    MpcSettings s;
    c.apply(s);
    EXPECT_EQ(field_of([&] { validate(s); }), c.field);
    // The solver validates too, before it sets Ipopt up.
    EXPECT_EQ(field_of([&] { MpcSolver solver(s); }), c.field);
  }
}

TEST(MpcSettings, ValidAndEdgeSettingsPass) {
  MpcSettings s;
  EXPECT_NO_THROW(validate(s));
  s.Kbeta = 0.0;
  s.Kdint = 0.0;  // one positive weight is enough
  EXPECT_NO_THROW(validate(s));
  s.Kd = 0.0;
  EXPECT_EQ(field_of([&] { validate(s); }), "Kd");  // all weights zero: no objective
  MpcSettings t;
  t.use_dint = false;
  t.Kd = 0.0;
  t.Kbeta = 0.0;
  t.Kdint = 1.0;  // Kdint does not count without the integral state
  EXPECT_EQ(field_of([&] { validate(t); }), "Kd");
  MpcSettings one;
  one.Nsteps = 1;
  one.collocation_degree = 5;
  EXPECT_NO_THROW(validate(one));
  MpcSettings largest;  // the size bound itself is accepted: 200 * 2 * 5 points
  largest.Nsteps = 200;
  largest.elements_per_interval = 2;
  largest.collocation_degree = 5;
  ASSERT_EQ(largest.Nsteps * largest.elements_per_interval * largest.collocation_degree,
            kMaxCollocationPoints);
  EXPECT_NO_THROW(validate(largest));
  largest.collocation_degree = 4;
  largest.elements_per_interval = 3;  // 2400
  EXPECT_EQ(field_of([&] { validate(largest); }), "elements_per_interval");
}

TEST(MpcSettings, ParsesModelAndHorizonModeNames) {
  EXPECT_EQ(parse_model("linear"), PredictionModel::kLinear);
  EXPECT_EQ(parse_model("sin"), PredictionModel::kSin);
  EXPECT_EQ(field_of([] { parse_model("sine", "--model"); }), "--model");
  EXPECT_EQ(parse_horizon_mode("acado"), HorizonMode::kAcado);
  EXPECT_EQ(parse_horizon_mode("control-horizon"), HorizonMode::kControlHorizon);
  EXPECT_EQ(field_of([] { parse_horizon_mode("tc"); }), "horizon-mode");
  EXPECT_STREQ(to_string(PredictionModel::kSin), "sin");
  EXPECT_STREQ(to_string(HorizonMode::kControlHorizon), "control-horizon");
}

TEST(MpcSettings, ExtraIpoptOptionsAreAppliedOrRefusedNamingTheOption) {
  MpcSettings good;
  good.ipopt.extra = {{"tol", "1e-9"}, {"mu_strategy", "monotone"}, {"max_iter", "50"}};
  MpcSolver solver(good);
  EXPECT_TRUE(succeeded(solver.solve({0.3, 0.05, 0.0}).status));
  // A value Ipopt does not take is an InputError naming the option, whatever
  // the value looks like.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"no_such_option", "3"}, {"no_such_option", "yes"}, {"max_iter", "abc"},
      {"tol", "abc"},          {"mu_strategy", "bogus"},
  };
  for (const auto& [name, value] : bad) {
    MpcSettings s;
    s.ipopt.extra[name] = value;
    EXPECT_EQ(field_of([&] { MpcSolver rejected(s); }), "ipopt." + name) << name << "=" << value;
  }
}

// ------------------------------------------------------------ warm start

TEST(MpcSolver, WarmStartTakesFewerIterationsAndResetMakesTheNextSolveCold) {
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    const MpcSettings s = stage1(model);
    const ModelState first{2.0, 0.4, 0.0};
    // Where the first plan says the vehicle is one sample later, perturbed a little.
    MpcSolver solver(s);
    const MpcSolution a = solver.solve(first);
    ASSERT_TRUE(succeeded(a.status));
    const std::vector<PredictedPoint> plan = solver.predicted_horizon(s.Ts);
    const ModelState second{plan[1].state.d + 0.002, plan[1].state.beta - 0.001,
                            plan[1].state.d_int};
    const MpcSolution warm = solver.solve(second);
    ASSERT_TRUE(succeeded(warm.status));

    MpcSolver fresh(s);
    const MpcSolution cold = fresh.solve(second);
    ASSERT_TRUE(succeeded(cold.status));
    EXPECT_LT(warm.iterations, cold.iterations);
    EXPECT_NEAR(warm.r_ref, cold.r_ref, 1e-4);

    // After reset() the same solve is a cold one again.
    solver.reset();
    const MpcSolution after_reset = solver.solve(second);
    ASSERT_TRUE(succeeded(after_reset.status));
    EXPECT_EQ(after_reset.iterations, cold.iterations);
    EXPECT_NEAR(after_reset.r_ref, cold.r_ref, 1e-9);
  }
}

TEST(MpcSolver, WarmStartCanBeSwitchedOff) {
  MpcSettings s = stage1();
  s.ipopt.warm_start = false;
  MpcSolver solver(s);
  MpcSolver fresh(s);
  ASSERT_TRUE(succeeded(solver.solve({2.0, 0.4, 0.0}).status));
  const MpcSolution second = solver.solve({1.95, 0.39, 0.25});
  const MpcSolution cold = fresh.solve({1.95, 0.39, 0.25});
  EXPECT_EQ(second.iterations, cold.iterations);
  EXPECT_NEAR(second.r_ref, cold.r_ref, 1e-9);
}

TEST(MpcSolver, ControlHorizonModeSolvesAndStaysBounded) {
  MpcSettings s = stage1(PredictionModel::kLinear);
  s.horizon_mode = HorizonMode::kControlHorizon;
  {
    MpcSolver solver(s);
    const MpcSolution solution = solver.solve({0.0, kPi, 0.0});
    ASSERT_TRUE(succeeded(solution.status)) << to_string(solution.status);
    EXPECT_NEAR(solution.r_ref, -s.r_max, 1e-6);
    const std::vector<PredictedPoint> horizon = solver.predicted_horizon(0.125);
    ASSERT_EQ(horizon.size(), 241u);
    for (const PredictedPoint& p : horizon) {
      EXPECT_LE(std::abs(p.r), s.r_max + 1e-7);
      EXPECT_LE(std::abs(p.state.beta), kPi + 1e-6);
    }
    // After Tc = 1.25 s the last control is held.
    for (std::size_t k = 10; k < horizon.size(); ++k) EXPECT_EQ(horizon[k].r, horizon[10].r);
  }
  s.model = PredictionModel::kSin;
  MpcSolver solver(s);
  const MpcSolution solution = solver.solve({1.0, 0.5, 0.0});
  ASSERT_TRUE(succeeded(solution.status)) << to_string(solution.status);
  EXPECT_LT(solution.r_ref, 0.0);  // left of the line, pointing away: turn right
  EXPECT_LE(std::abs(solution.r_ref), s.r_max);
}

}  // namespace
}  // namespace mpcg::mpc
