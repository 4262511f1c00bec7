// The MPC along a path of lines and arcs: MpcSettings::path_model and the
// curvature preview of MpcSolver::solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mpcg/common/input_error.hpp"
#include "mpcg/mpc/mpc_solver.hpp"
#include "mpcg/mpc/transcription.hpp"
#include "support/field_of.hpp"
#include "support/mpc_fixtures.hpp"

namespace mpcg::mpc {
namespace {

// The paper's stage-1 setting, along a path or not.
MpcSettings path_settings(PredictionModel model, bool path_model = true) {
  MpcSettings s = mpcg::test::stage1(model);
  s.path_model = path_model;
  return s;
}

// A line, then from `arc_start` m ahead an arc of curvature `kappa`, passed
// at the paper's 0.5 m/s in still water.
PathPreview arc_ahead(double arc_start, double kappa) {
  PathPreview preview;
  preview.curvature = {{0.0, 0.0}};
  if (arc_start > 0.0) {
    preview.curvature.push_back({arc_start, kappa});
  } else {
    preview.curvature.front().second = kappa;
  }
  preview.along_speed = 0.5;
  return preview;
}

// ------------------------------------------------------------ transcription

TEST(PathModel, LinearModelKeepsTheJacobianAndHessianAndShiftsOnlyTheBetaRows) {
  MpcSettings line = path_settings(PredictionModel::kLinear, false);
  MpcSettings path = path_settings(PredictionModel::kLinear);
  const Transcription a(line);
  Transcription b(path);
  const PathPreview preview = arc_ahead(3.0, 0.2);
  b.set_preview(preview);
  EXPECT_TRUE(b.has_constant_derivatives());
  EXPECT_FALSE(b.path_sin());
  ASSERT_EQ(a.jacobian_nonzeros(), b.jacobian_nonzeros());
  ASSERT_EQ(a.hessian_nonzeros(), b.hessian_nonzeros());

  std::vector<double> z(a.variable_count());
  for (size_t i = 0; i < z.size(); ++i) z[i] = std::sin(0.7 * static_cast<double>(i));
  const int nnz = a.jacobian_nonzeros();
  std::vector<int> ra(nnz), ca(nnz), rb(nnz), cb(nnz);
  std::vector<double> va(nnz), vb(nnz);
  a.jacobian_structure(ra.data(), ca.data());
  b.jacobian_structure(rb.data(), cb.data());
  a.jacobian_values(z.data(), va.data());
  b.jacobian_values(z.data(), vb.data());
  EXPECT_EQ(ra, rb);
  EXPECT_EQ(ca, cb);
  EXPECT_EQ(va, vb);

  std::vector<double> lambda(a.constraint_count(), 0.3), ha(a.hessian_nonzeros()),
      hb(a.hessian_nonzeros());
  a.hessian_values(z.data(), 1.0, lambda.data(), ha.data());
  b.hessian_values(z.data(), 1.0, lambda.data(), hb.data());
  EXPECT_EQ(ha, hb);

  // g_beta = ... - h (r - kappa along_speed): the arc adds h kappa along_speed.
  const ModelState initial{0.4, -0.2, 0.1};
  std::vector<double> ga(a.constraint_count()), gb(a.constraint_count());
  a.constraints(z.data(), initial, ga.data());
  b.constraints(z.data(), initial, gb.data());
  const Eigen::VectorXd& tau = b.collocation().nodes();
  int on_arc = 0;
  for (int e = 0; e < b.element_count(); ++e) {
    for (int j = 1; j <= b.degree(); ++j) {
      const double t = b.element_start(e) + tau(j) * b.element_length(e);
      const double kappa = preview.along_speed * t >= 3.0 ? 0.2 : 0.0;
      on_arc += kappa != 0.0;
      EXPECT_DOUBLE_EQ(b.curvature_at(t), kappa);
      for (int m = 0; m < b.state_dim(); ++m) {
        const int i = b.state_index(e, j, m);
        const double shift =
            m == Transcription::kBeta ? b.element_length(e) * kappa * preview.along_speed : 0.0;
        EXPECT_NEAR(gb[i] - ga[i], shift, 1e-12) << "e " << e << " j " << j << " m " << m;
      }
    }
  }
  EXPECT_GT(on_arc, 20);  // most points lie past 6 s
}

TEST(PathModel, SinModelAddsOneJacobianAndOneHessianEntryPerPointWhateverThePreview) {
  const Transcription line(path_settings(PredictionModel::kSin, false));
  Transcription path(path_settings(PredictionModel::kSin));
  const int points = line.element_count() * line.degree();
  EXPECT_TRUE(path.path_sin());
  EXPECT_EQ(path.jacobian_nonzeros(), line.jacobian_nonzeros() + points);
  EXPECT_EQ(path.hessian_nonzeros(), line.hessian_nonzeros() + points);
  path.set_preview(arc_ahead(0.0, 0.2));
  EXPECT_EQ(path.jacobian_nonzeros(), line.jacobian_nonzeros() + points);
  EXPECT_EQ(path.hessian_nonzeros(), line.hessian_nonzeros() + points);
}

TEST(PathModel, RolloutFollowsTheArcAndSolvesTheLinearCollocationEquations) {
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    Transcription tr(path_settings(model));
    tr.set_preview(arc_ahead(0.0, 0.2));
    std::vector<double> z(tr.variable_count());
    const ModelState initial{0.0, 0.0, 0.0};
    tr.rollout_guess(
        initial, [](const ModelState&) { return 0.0; }, z.data());
    for (int c = 0; c < tr.control_count(); ++c) EXPECT_DOUBLE_EQ(z[tr.control_index(c)], 0.1);
    // Turning at kappa U the errors stay 0: the roll-out uses the path model.
    std::vector<double> g(tr.constraint_count());
    tr.constraints(z.data(), initial, g.data());
    for (int i = 0; i < tr.constraint_count(); ++i) {
      EXPECT_NEAR(z[i], 0.0, 1e-12) << i;
      EXPECT_NEAR(g[i], 0.0, 1e-12) << i;
    }
  }
  // Off the arc's yaw rate the linear roll-out is still a feasible point.
  Transcription tr(path_settings(PredictionModel::kLinear));
  tr.set_preview(arc_ahead(0.0, 0.2));
  std::vector<double> z(tr.variable_count()), g(tr.constraint_count());
  const ModelState initial{0.5, 0.1, 0.0};
  tr.rollout_guess(
      initial, [](const ModelState& x) { return -0.05 * x.d; }, z.data());
  tr.constraints(z.data(), initial, g.data());
  double worst = 0.0, beta_moved = 0.0;
  for (double v : g) worst = std::max(worst, std::abs(v));
  for (int e = 0; e < tr.element_count(); ++e) {
    beta_moved =
        std::max(beta_moved, std::abs(z[tr.state_index(e, 3, Transcription::kBeta)] - 0.1));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(beta_moved, 0.05);
}

TEST(PathModel, ShiftedGuessRollsTheTailOutThroughTheNewPreview) {
  // The plan holds the arc's 0.1 rad/s with all errors 0 over Tp = 30 s; the
  // arc ends 15.5 m (31 s) ahead. Shifted by 1.5 s the arc ends at 29.5 s,
  // in the tail beyond the old horizon: there the held turn leaves the path
  // (extrapolating the old plan would keep beta = 0).
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    Transcription tr(path_settings(model));
    PathPreview preview = arc_ahead(0.0, 0.2);
    preview.curvature.push_back({15.5, 0.0});
    tr.set_preview(preview);
    std::vector<double> previous(tr.variable_count()), z(tr.variable_count());
    const ModelState initial{0.0, 0.0, 0.0};
    tr.rollout_guess(
        initial, [](const ModelState&) { return 0.0; }, previous.data());
    const double shift = 1.5;
    preview.curvature.back().first -= preview.along_speed * shift;
    tr.set_preview(preview);
    tr.shifted_guess(previous.data(), initial, shift, z.data());
    const int last = tr.element_count() - 1, K = tr.degree();
    for (int e = 0; e < tr.element_count(); ++e) {
      for (int j = 1; j <= K; ++j) {
        const double beta = z[tr.state_index(e, j, Transcription::kBeta)];
        // RK4 steps over the arc's end: 1e-3 on the last point.
        if (e == last && j == K) {
          EXPECT_NEAR(beta, 0.1 * 0.5, 1e-3);
        } else {
          EXPECT_NEAR(beta, 0.0, 1e-9) << e << " " << j;
        }
      }
    }
    EXPECT_GT(z[tr.state_index(last, K, Transcription::kD)], 0.0);
  }
}

// ------------------------------------------------------------------ solves

TEST(PathModel, FailedSolveWithoutPlanFallsBackWithThePathsYawRate) {
  MpcSettings s = path_settings(PredictionModel::kSin);
  s.ipopt.max_iter = 1;
  MpcSolver solver(s);
  const ModelState x{0.1, -0.02, 0.0};  // the line-of-sight law alone: -0.03 rad/s
  const MpcSolution solution = solver.solve(x, arc_ahead(0.0, 0.2));
  ASSERT_EQ(solution.source, ReferenceSource::kFallbackLaw);
  EXPECT_DOUBLE_EQ(solution.r_ref, solver.fallback_law(x) + 0.1);
  EXPECT_GT(solution.r_ref, 0.05);
}

TEST(PathModel, EmptyPreviewGivesTheLineModelsReference) {
  const ModelState states[] = {
      {0.0, 0.0, 0.0}, {2.0, 0.3, 0.5}, {-1.5, -0.8, 0.0}, {4.0, 2.5, 1.0}};
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    MpcSettings line = path_settings(model, false), path = path_settings(model);
    line.ipopt.tol = path.ipopt.tol = 1e-12;
    MpcSolver a(line), b(path);
    double largest = 0.0;
    for (const ModelState& x : states) {
      a.reset();
      b.reset();
      const MpcSolution sa = a.solve(x), sb = b.solve(x, PathPreview{});
      ASSERT_TRUE(succeeded(sa.status) && succeeded(sb.status));
      EXPECT_NEAR(sa.r_ref, sb.r_ref, 1e-9) << "d " << x.d << " beta " << x.beta;
      largest = std::max(largest, std::abs(sa.r_ref));
    }
    EXPECT_GT(largest, 0.1);  // not only zeros
  }
}

TEST(PathModel, OnAConstantArcTheReferenceIsTheArcsYawRate) {
  const double kappa = 0.2, U = 0.5;
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    MpcSolver path(path_settings(model));
    const MpcSolution on_arc = path.solve({0.0, 0.0, 0.0}, arc_ahead(0.0, kappa));
    ASSERT_TRUE(succeeded(on_arc.status)) << to_string(on_arc.status);
    EXPECT_NEAR(on_arc.r_ref, kappa * U, 0.01);
    // The plan holds the turn and stays on the arc.
    const std::vector<PredictedPoint> plan = path.predicted_horizon(1.0);
    ASSERT_GE(plan.size(), 30U);
    for (const PredictedPoint& p : plan) {
      EXPECT_NEAR(p.r, kappa * U, 0.01) << "t " << p.t;
      EXPECT_LT(std::abs(p.state.d), 0.05) << "t " << p.t;
    }

    MpcSolver line(path_settings(model, false));
    const MpcSolution straight = line.solve({0.0, 0.0, 0.0}, arc_ahead(0.0, kappa));
    ASSERT_TRUE(succeeded(straight.status));
    EXPECT_LT(std::abs(straight.r_ref), 1e-3);  // the line model ignores the preview
  }
}

// The Serret-Frenet errors of a vehicle turning at r along the preview's
// path, one RK4 step of dt (kappa held over the step).
ModelState frenet_step(const ModelState& x, double r, double kappa, double U, double dt) {
  auto f = [&](const ModelState& y) {
    const double s_dot = U * std::cos(y.beta) / (1.0 - kappa * y.d);
    return ModelState{U * std::sin(y.beta), r - kappa * s_dot, y.d};
  };
  auto add = [](const ModelState& y, const ModelState& k, double h) {
    return ModelState{y.d + h * k.d, y.beta + h * k.beta, y.d_int + h * k.d_int};
  };
  const ModelState k1 = f(x), k2 = f(add(x, k1, dt / 2)), k3 = f(add(x, k2, dt / 2)),
                   k4 = f(add(x, k3, dt));
  return {x.d + dt / 6 * (k1.d + 2 * k2.d + 2 * k3.d + k4.d),
          x.beta + dt / 6 * (k1.beta + 2 * k2.beta + 2 * k3.beta + k4.beta),
          x.d_int + dt / 6 * (k1.d_int + 2 * k2.d_int + 2 * k3.d_int + k4.d_int)};
}

TEST(PathModel, AnArcAheadStartsTheTurnBeforeTheTangentPoint) {
  const double kappa = 0.2, arc_start = 3.0, U = 0.5;
  for (PredictionModel model : {PredictionModel::kLinear, PredictionModel::kSin}) {
    SCOPED_TRACE(to_string(model));
    const MpcSettings s = path_settings(model);
    MpcSolver path(s), line(path_settings(model, false));
    // Closed loop on the line up to the tangent point, the preview sliding.
    // The MPC first swings a few mm wide, then turns in: over the last 1.5 m
    // (3 s) it already turns the arc's way, and it reaches the arc heading
    // into it. The line model sees nothing to do.
    ModelState x;
    double largest = 0.0, late_sum = 0.0;
    int samples = 0, late = 0;
    for (double travelled = 0.0; travelled < arc_start - 1e-9; travelled += U * s.Ts, ++samples) {
      const MpcSolution solution = path.solve(x, arc_ahead(arc_start - travelled, kappa));
      ASSERT_TRUE(succeeded(solution.status)) << to_string(solution.status);
      largest = std::max(largest, solution.r_ref);
      if (arc_start - travelled <= 1.5) {
        late_sum += solution.r_ref;
        ++late;
      }
      EXPECT_LT(
          std::abs(line.solve({0.0, 0.0, 0.0}, arc_ahead(arc_start - travelled, kappa)).r_ref),
          1e-3);
      x = frenet_step(x, solution.r_ref, 0.0, U, s.Ts);
    }
    EXPECT_EQ(samples, 48);  // 3 m at 0.5 m/s in 0.125 s samples
    EXPECT_EQ(late, 24);
    EXPECT_GT(late_sum / late, 0.02);
    EXPECT_GT(largest, 0.04);
    EXPECT_LT(largest, kappa * U);
    EXPECT_GT(x.beta, 0.03);  // heading into the turn at the tangent point
  }
}

// ------------------------------------------------------------------ input

TEST(PathModel, BadPreviewsAreRefusedNamingTheField) {
  using mpcg::test::field_of;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto with = [](auto change) {
    PathPreview p = arc_ahead(3.0, 0.2);
    p.curvature.push_back({10.0, -0.1});
    p.curvature.push_back({14.0, 0.0});
    change(p);
    return p;
  };
  struct Case {
    PathPreview preview;
    const char* field;
  };
  const Case cases[] = {
      {with([](PathPreview& p) { p.curvature[1].first = kNaN; }), "preview.curvature[1]"},
      {with([](PathPreview& p) { p.curvature[2].second = kInf; }), "preview.curvature[2]"},
      {with([](PathPreview& p) { p.curvature[0].first = 0.5; }), "preview.curvature[0]"},
      {with([](PathPreview& p) { p.curvature[3].first = 10.0; }), "preview.curvature[3]"},
      {with([](PathPreview& p) { p.curvature[2].first = 2.0; }), "preview.curvature[2]"},
      {with([](PathPreview& p) { p.curvature[1].second = 10.5; }), "preview.curvature[1]"},
      {with([](PathPreview& p) { p.curvature[3].second = -11.0; }), "preview.curvature[3]"},
      {with([](PathPreview& p) { p.along_speed = -0.1; }), "preview.along_speed"},
      {with([](PathPreview& p) { p.along_speed = kNaN; }), "preview.along_speed"},
      {with([](PathPreview& p) { p.nu_along = kInf; }), "preview.nu_along"},
  };
  for (bool path_model : {true, false}) {
    MpcSolver solver(path_settings(PredictionModel::kSin, path_model));
    for (const Case& c : cases) {
      EXPECT_EQ(field_of([&] { validate(c.preview); }), c.field);
      EXPECT_EQ(field_of([&] { solver.solve({0.0, 0.0, 0.0}, c.preview); }), c.field);
    }
    // The edges pass, and the solver is still usable.
    const PathPreview edge =
        with([](PathPreview& p) { p.curvature[1].second = kMaxPreviewCurvature; });
    EXPECT_NO_THROW(validate(edge));
    EXPECT_NO_THROW(validate(PathPreview{}));
    EXPECT_TRUE(succeeded(solver.solve({0.0, 0.0, 0.0}, with([](PathPreview&) {})).status));
  }
}

}  // namespace
}  // namespace mpcg::mpc
