#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/mpc/transcription.hpp"
#include "support/mpc_fixtures.hpp"

namespace mpcg::mpc {
namespace {

MpcSettings paper_settings(PredictionModel model = PredictionModel::kLinear, bool use_dint = true) {
  MpcSettings s;
  s.Tp = 30.0;
  s.Nsteps = 10;
  s.collocation_degree = 3;
  s.model = model;
  s.use_dint = use_dint;
  validate(s);
  return s;
}

MpcSettings control_horizon_settings(bool use_dint = true) {
  MpcSettings s = paper_settings(PredictionModel::kLinear, use_dint);
  s.horizon_mode = HorizonMode::kControlHorizon;  // Tc = 10 * 0.125 s = 1.25 s < Tp
  validate(s);
  return s;
}

using mpcg::test::exact_linear;

// Line, arc to port, line, arc to starboard: at U = 0.5 m/s the pieces start
// at 0, 6, 16 and 24 s, inside different collocation elements.
PathPreview winding_preview() {
  PathPreview preview;
  preview.curvature = {{0.0, 0.0}, {3.0, 0.15}, {8.0, 0.0}, {12.0, -0.1}};
  preview.along_speed = 0.5;
  preview.nu_along = 0.03;
  validate(preview);
  return preview;
}

// The cases the derivative tests run: both models, with and without d_int,
// the sin model also along a path.
struct DerivativeCase {
  PredictionModel model;
  bool dint;
  bool path;
};
std::vector<DerivativeCase> derivative_cases() {
  std::vector<DerivativeCase> cases;
  for (PredictionModel model : {PredictionModel::kSin, PredictionModel::kLinear}) {
    for (bool dint : {true, false}) {
      for (bool path : {false, true}) cases.push_back({model, dint, path});
    }
  }
  return cases;
}

std::string case_name(const DerivativeCase& c) {
  return std::string(to_string(c.model)) + (c.dint ? " d_int" : "") + (c.path ? " path" : "");
}

// The case's transcription (settings adjusted by `tune`), with the winding
// preview along a path.
template <typename Tune>
Transcription case_transcription(const DerivativeCase& c, const Tune& tune) {
  MpcSettings s = paper_settings(c.model, c.dint);
  s.path_model = c.path;
  tune(s);
  Transcription tr(s);
  if (c.path) tr.set_preview(winding_preview());
  return tr;
}

// The exact solution of the linear model under the piecewise-constant
// controls `u`, written into z at the collocation points.
void fill_exact(const Transcription& tr, const ModelState& initial, const std::vector<double>& u,
                std::vector<double>& z) {
  const MpcSettings& s = tr.settings();
  const Eigen::VectorXd& tau = tr.collocation().nodes();
  z.assign(tr.variable_count(), 0.0);
  ModelState x = initial;
  for (int e = 0; e < tr.element_count(); ++e) {
    const double h = tr.element_length(e);
    const double control = u[tr.element_control(e)];
    for (int j = 1; j <= tr.degree(); ++j) {
      const ModelState at = exact_linear(x, control, tau(j) * h, s.U, s.nu_hat);
      z[tr.state_index(e, j, Transcription::kD)] = at.d;
      z[tr.state_index(e, j, Transcription::kBeta)] = at.beta;
      if (tr.state_dim() == 3) z[tr.state_index(e, j, Transcription::kDint)] = at.d_int;
    }
    x = exact_linear(x, control, h, s.U, s.nu_hat);
  }
  for (int c = 0; c < tr.control_count(); ++c) z[tr.control_index(c)] = u[c];
}

// The closed-form state at time t from `initial` under the controls `u`
// switched at tr.control_start().
ModelState exact_at(const Transcription& tr, const ModelState& initial,
                    const std::vector<double>& u, double t) {
  const MpcSettings& s = tr.settings();
  const std::vector<double>& start = tr.control_start();
  ModelState x = initial;
  double now = 0.0;
  for (int c = 0; c < tr.control_count(); ++c) {
    const double end = c + 1 < tr.control_count() ? start[c + 1] : 1e300;
    const double stop = std::min(end, t);
    if (stop > now) x = exact_linear(x, u[c], stop - now, s.U, s.nu_hat);
    now = stop;
    if (now >= t) break;
  }
  return x;
}

std::vector<double> some_controls(int n, double r_max) {
  std::vector<double> u(n);
  for (int c = 0; c < n; ++c) u[c] = r_max * std::sin(1.3 * c + 0.4);
  return u;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

std::vector<double> random_point(const Transcription& tr, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> z(tr.variable_count());
  for (int e = 0; e < tr.element_count(); ++e) {
    for (int j = 1; j <= tr.degree(); ++j) {
      z[tr.state_index(e, j, Transcription::kD)] = 5.0 * uniform(rng);
      z[tr.state_index(e, j, Transcription::kBeta)] = 3.0 * uniform(rng);
      if (tr.state_dim() == 3) z[tr.state_index(e, j, Transcription::kDint)] = 20.0 * uniform(rng);
    }
  }
  for (int c = 0; c < tr.control_count(); ++c) {
    z[tr.control_index(c)] = tr.settings().r_max * uniform(rng);
  }
  return z;
}

// The Jacobian as a dense matrix, from the sparse triplets (duplicates summed).
Eigen::MatrixXd dense_jacobian(const Transcription& tr, const std::vector<double>& z) {
  const int nnz = tr.jacobian_nonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> values(nnz);
  tr.jacobian_structure(rows.data(), cols.data());
  tr.jacobian_values(z.data(), values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(tr.constraint_count(), tr.variable_count());
  for (int k = 0; k < nnz; ++k) J(rows[k], cols[k]) += values[k];
  return J;
}

// grad_z of sigma f + lambda^T g.
std::vector<double> lagrangian_gradient(const Transcription& tr, const std::vector<double>& z,
                                        double sigma, const std::vector<double>& lambda) {
  std::vector<double> gradient(tr.variable_count());
  tr.objective_gradient(z.data(), gradient.data());
  const Eigen::MatrixXd J = dense_jacobian(tr, z);
  for (int i = 0; i < tr.variable_count(); ++i) {
    double v = sigma * gradient[i];
    for (int r = 0; r < tr.constraint_count(); ++r) v += lambda[r] * J(r, i);
    gradient[i] = v;
  }
  return gradient;
}

// ---------------------------------------------------------------- sizes

TEST(Transcription, SizesForThePaperSettingWithIntegralState) {
  const Transcription tr(paper_settings());
  EXPECT_EQ(tr.state_dim(), 3);
  EXPECT_EQ(tr.degree(), 3);
  EXPECT_EQ(tr.element_count(), 10);
  EXPECT_EQ(tr.control_count(), 10);
  // 10 elements x 3 points x 3 states + 10 controls.
  EXPECT_EQ(tr.variable_count(), 100);
  EXPECT_EQ(tr.constraint_count(), 90);
  // Per row: the K states of the same component in the element, the previous
  // element's end (not in element 0), and one coupling entry
  // (d: beta, beta: u, d_int: d). 9 rows x 4 + 9 elements x 9 rows x 5.
  EXPECT_EQ(tr.jacobian_nonzeros(), 9 * 4 + 9 * 9 * 5);
  EXPECT_EQ(tr.hessian_nonzeros(), 90);
  EXPECT_EQ(tr.control_index(0), 90);
  EXPECT_EQ(tr.state_index(9, 3, Transcription::kDint), 89);
  EXPECT_TRUE(tr.has_constant_derivatives());
  for (int e = 0; e < 10; ++e) {
    EXPECT_NEAR(tr.element_start(e), 3.0 * e, 1e-12);
    EXPECT_NEAR(tr.element_length(e), 3.0, 1e-12);
    EXPECT_EQ(tr.element_control(e), e);
  }
}

TEST(Transcription, SizesForThePaperSettingWithoutIntegralState) {
  const Transcription tr(paper_settings(PredictionModel::kSin, false));
  EXPECT_EQ(tr.state_dim(), 2);
  EXPECT_EQ(tr.element_count(), 10);
  EXPECT_EQ(tr.variable_count(), 10 * 3 * 2 + 10);
  EXPECT_EQ(tr.constraint_count(), 60);
  EXPECT_EQ(tr.jacobian_nonzeros(), 6 * 4 + 9 * 6 * 5);
  EXPECT_EQ(tr.hessian_nonzeros(), 60);
  EXPECT_FALSE(tr.has_constant_derivatives());
}

TEST(Transcription, JacobianStructureHasNoDuplicatesAndStaysInRange) {
  for (const DerivativeCase& c : derivative_cases()) {
    SCOPED_TRACE(case_name(c));
    const Transcription tr = case_transcription(c, [](MpcSettings&) {});
    std::vector<int> rows(tr.jacobian_nonzeros()), cols(tr.jacobian_nonzeros());
    tr.jacobian_structure(rows.data(), cols.data());
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < tr.jacobian_nonzeros(); ++k) {
      ASSERT_GE(rows[k], 0);
      ASSERT_LT(rows[k], tr.constraint_count());
      ASSERT_GE(cols[k], 0);
      ASSERT_LT(cols[k], tr.variable_count());
      EXPECT_TRUE(seen.insert({rows[k], cols[k]}).second) << rows[k] << "," << cols[k];
    }
  }
}

TEST(Transcription, ElementsPerIntervalSplitsEveryControlInterval) {
  MpcSettings s = paper_settings();
  s.elements_per_interval = 2;
  const Transcription tr(s);
  EXPECT_EQ(tr.element_count(), 20);
  EXPECT_EQ(tr.control_count(), 10);
  EXPECT_EQ(tr.variable_count(), 20 * 9 + 10);
  for (int e = 0; e < 20; ++e) {
    EXPECT_NEAR(tr.element_start(e), 1.5 * e, 1e-12);
    EXPECT_NEAR(tr.element_length(e), 1.5, 1e-12);
    EXPECT_EQ(tr.element_control(e), e / 2);
  }
}

TEST(Transcription, ControlHorizonModeHoldsTheLastControlOverTheTail) {
  for (bool dint : {true, false}) {
    SCOPED_TRACE(dint ? "with d_int" : "without d_int");
    const Transcription tr(control_horizon_settings(dint));
    const int dim = dint ? 3 : 2;
    EXPECT_EQ(tr.control_count(), 10);
    ASSERT_EQ(tr.control_start().size(), 10u);
    for (int c = 0; c < 10; ++c) EXPECT_NEAR(tr.control_start()[c], 0.125 * c, 1e-12);
    // 10 elements of Ts, then the tail of 30 - 1.25 = 28.75 s in pieces no
    // longer than Tp / Nsteps = 3 s: ceil(28.75 / 3) = 10 pieces of 2.875 s.
    ASSERT_EQ(tr.element_count(), 20);
    EXPECT_EQ(tr.variable_count(), 20 * 3 * dim + 10);
    EXPECT_EQ(tr.constraint_count(), 20 * 3 * dim);
    EXPECT_EQ(tr.jacobian_nonzeros(), 3 * dim * 4 + 19 * 3 * dim * 5);
    for (int e = 0; e < 10; ++e) {
      EXPECT_NEAR(tr.element_length(e), 0.125, 1e-12);
      EXPECT_EQ(tr.element_control(e), e);
    }
    for (int e = 10; e < 20; ++e) {
      EXPECT_NEAR(tr.element_length(e), 2.875, 1e-12);
      EXPECT_LE(tr.element_length(e), 3.0 + 1e-12);
      EXPECT_EQ(tr.element_control(e), 9);
    }
    // The elements tile [0, Tp] contiguously, controls never decrease.
    EXPECT_EQ(tr.element_start(0), 0.0);
    for (int e = 0; e + 1 < tr.element_count(); ++e) {
      EXPECT_NEAR(tr.element_start(e + 1), tr.element_start(e) + tr.element_length(e), 1e-12);
      EXPECT_GE(tr.element_control(e + 1), tr.element_control(e));
      EXPECT_GT(tr.element_length(e), 0.0);
    }
    const int last = tr.element_count() - 1;
    EXPECT_NEAR(tr.element_start(last) + tr.element_length(last), 30.0, 1e-12);
  }
}

TEST(Transcription, ControlHorizonModeWithTcBeyondTpIsTheEqualSplit) {
  MpcSettings s = control_horizon_settings();
  s.Tp = 1.0;  // Tc = 1.25 s >= Tp
  const Transcription tr(s);
  EXPECT_EQ(tr.element_count(), 10);
  for (int e = 0; e < 10; ++e) {
    EXPECT_NEAR(tr.element_start(e), 0.1 * e, 1e-12);
    EXPECT_NEAR(tr.element_length(e), 0.1, 1e-12);
    EXPECT_EQ(tr.element_control(e), e);
  }
}

TEST(Transcription, VariableBoundsAreBetaAndYawRate) {
  const Transcription tr(paper_settings());
  std::vector<double> lower(tr.variable_count()), upper(tr.variable_count());
  tr.variable_bounds(lower.data(), upper.data());
  const double r_max = tr.settings().r_max;
  for (int e = 0; e < tr.element_count(); ++e) {
    for (int j = 1; j <= tr.degree(); ++j) {
      const int b = tr.state_index(e, j, Transcription::kBeta);
      EXPECT_EQ(lower[b], -kPi);
      EXPECT_EQ(upper[b], kPi);
      for (int m : {Transcription::kD, Transcription::kDint}) {
        const int i = tr.state_index(e, j, m);
        EXPECT_LE(lower[i], -1e19);
        EXPECT_GE(upper[i], 1e19);
      }
    }
  }
  for (int c = 0; c < tr.control_count(); ++c) {
    EXPECT_EQ(lower[tr.control_index(c)], -r_max);
    EXPECT_EQ(upper[tr.control_index(c)], r_max);
  }
}

// ------------------------------------------- exactness of the collocation

// Radau K = 3 is exact for cubic state polynomials: the linear model's exact
// solution under piecewise-constant controls (beta linear, d quadratic, d_int
// cubic) satisfies the collocation equations.
TEST(Transcription, ExactLinearSolutionSatisfiesTheCollocationEquations) {
  std::vector<MpcSettings> cases;
  for (bool dint : {true, false}) {
    MpcSettings s = paper_settings(PredictionModel::kLinear, dint);
    s.nu_hat = 0.07;
    cases.push_back(s);
    s.horizon_mode = HorizonMode::kControlHorizon;
    cases.push_back(s);
    s.horizon_mode = HorizonMode::kAcado;
    s.elements_per_interval = 3;
    cases.push_back(s);
  }
  for (const MpcSettings& s : cases) {
    SCOPED_TRACE(std::string(to_string(s.horizon_mode)) + (s.use_dint ? " d_int" : "") +
                 " elements/interval " + std::to_string(s.elements_per_interval));
    const Transcription tr(s);
    const ModelState initial{1.7, -0.6, 0.4};
    const std::vector<double> u = some_controls(tr.control_count(), s.r_max);
    std::vector<double> z;
    fill_exact(tr, initial, u, z);
    std::vector<double> g(tr.constraint_count(), 1.0);
    tr.constraints(z.data(), initial, g.data());
    EXPECT_LT(max_abs(g), 1e-9);
    // ... and a perturbation is seen.
    z[tr.state_index(2, 2, Transcription::kD)] += 1e-3;
    tr.constraints(z.data(), initial, g.data());
    EXPECT_GT(max_abs(g), 1e-4);
  }
}

TEST(Transcription, DegreeTwoIsNotExactForTheCubicIntegralState) {
  MpcSettings s = paper_settings();
  s.collocation_degree = 2;
  const Transcription tr(s);
  const ModelState initial{1.7, -0.6, 0.4};
  std::vector<double> z;
  fill_exact(tr, initial, some_controls(tr.control_count(), s.r_max), z);
  std::vector<double> g(tr.constraint_count());
  tr.constraints(z.data(), initial, g.data());
  double d_part = 0.0, dint_part = 0.0;
  for (int e = 0; e < tr.element_count(); ++e) {
    for (int j = 1; j <= 2; ++j) {
      d_part = std::max(d_part, std::abs(g[tr.state_index(e, j, Transcription::kD)]));
      dint_part = std::max(dint_part, std::abs(g[tr.state_index(e, j, Transcription::kDint)]));
    }
  }
  EXPECT_LT(d_part, 1e-9);     // quadratic: still exact
  EXPECT_GT(dint_part, 1e-3);  // cubic: not
}

TEST(Transcription, InitialStateEntersTheFirstElement) {
  const Transcription tr(paper_settings());
  const ModelState initial{1.7, -0.6, 0.4};
  std::vector<double> z;
  fill_exact(tr, initial, some_controls(10, tr.settings().r_max), z);
  std::vector<double> g(tr.constraint_count());
  tr.constraints(z.data(), {1.8, -0.6, 0.4}, g.data());
  EXPECT_GT(max_abs(g), 1e-3);
}

// ----------------------------------------------------------- derivatives

TEST(Transcription, JacobianMatchesCentralDifferencesForBothModels) {
  std::mt19937 rng(42);
  for (const DerivativeCase& c : derivative_cases()) {
    SCOPED_TRACE(case_name(c));
    const Transcription tr = case_transcription(c, [](MpcSettings& s) { s.nu_hat = -0.05; });
    const std::vector<double> z = random_point(tr, rng);
    const ModelState initial{0.8, 2.9, -1.2};
    const Eigen::MatrixXd J = dense_jacobian(tr, z);
    const double step = 1e-6;
    std::vector<double> plus(tr.constraint_count()), minus(tr.constraint_count());
    double worst = 0.0;
    for (int i = 0; i < tr.variable_count(); ++i) {
      std::vector<double> zp = z, zm = z;
      zp[i] += step;
      zm[i] -= step;
      tr.constraints(zp.data(), initial, plus.data());
      tr.constraints(zm.data(), initial, minus.data());
      for (int r = 0; r < tr.constraint_count(); ++r) {
        const double fd = (plus[r] - minus[r]) / (2.0 * step);
        worst = std::max(worst, std::abs(fd - J(r, i)));
      }
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(J.cwiseAbs().maxCoeff(), 0.5);  // not vacuous
    // Along a path the sin model's beta rows depend on d where kappa != 0.
    double turn = 0.0;
    for (int e = 0; e < tr.element_count(); ++e) {
      for (int j = 1; j <= tr.degree(); ++j) {
        turn += std::abs(
            J(tr.state_index(e, j, Transcription::kBeta), tr.state_index(e, j, Transcription::kD)));
      }
    }
    if (tr.path_sin()) {
      EXPECT_GT(turn, 0.05);
    } else {
      EXPECT_EQ(turn, 0.0);
    }
  }
}

TEST(Transcription, ObjectiveGradientMatchesCentralDifferences) {
  std::mt19937 rng(7);
  MpcSettings s = paper_settings(PredictionModel::kSin);
  s.Kbeta = 0.3;
  const Transcription tr(s);
  const std::vector<double> z = random_point(tr, rng);
  std::vector<double> gradient(tr.variable_count());
  tr.objective_gradient(z.data(), gradient.data());
  for (int i = 0; i < tr.variable_count(); ++i) {
    std::vector<double> zp = z, zm = z;
    zp[i] += 1e-6;
    zm[i] -= 1e-6;
    const double fd = (tr.objective(zp.data()) - tr.objective(zm.data())) / 2e-6;
    EXPECT_NEAR(gradient[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "variable " << i;
  }
}

TEST(Transcription, HessianMatchesDifferencesOfTheLagrangianGradient) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0);
  for (const DerivativeCase& c : derivative_cases()) {
    SCOPED_TRACE(case_name(c));
    const Transcription tr = case_transcription(c, [](MpcSettings& s) {
      s.Kbeta = 0.2;
      s.Kdint = 0.05;
    });
    const std::vector<double> z = random_point(tr, rng);
    std::vector<double> lambda(tr.constraint_count());
    for (double& l : lambda) l = uniform(rng);
    const double sigma = 0.7;

    const int nnz = tr.hessian_nonzeros();
    std::vector<int> rows(nnz), cols(nnz);
    std::vector<double> values(nnz);
    tr.hessian_structure(rows.data(), cols.data());
    tr.hessian_values(z.data(), sigma, lambda.data(), values.data());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(tr.variable_count(), tr.variable_count());
    int off_diagonal = 0;
    for (int k = 0; k < nnz; ++k) {
      ASSERT_GE(rows[k], cols[k]);  // the lower triangle; off it only along a path
      H(rows[k], cols[k]) += values[k];
      if (rows[k] != cols[k]) {
        H(cols[k], rows[k]) += values[k];
        ++off_diagonal;
      }
    }
    EXPECT_EQ(off_diagonal, tr.path_sin() ? tr.element_count() * tr.degree() : 0);
    double cross = 0.0;
    for (int k = 0; k < nnz; ++k) cross += rows[k] != cols[k] ? std::abs(values[k]) : 0.0;
    if (tr.path_sin()) {
      EXPECT_GT(cross, 1e-3);  // the (beta, d) entries are really there
    }

    const double step = 1e-6;
    double worst = 0.0;
    for (int i = 0; i < tr.variable_count(); ++i) {
      std::vector<double> zp = z, zm = z;
      zp[i] += step;
      zm[i] -= step;
      const std::vector<double> gp = lagrangian_gradient(tr, zp, sigma, lambda);
      const std::vector<double> gm = lagrangian_gradient(tr, zm, sigma, lambda);
      for (int k = 0; k < tr.variable_count(); ++k) {
        worst = std::max(worst, std::abs((gp[k] - gm[k]) / (2.0 * step) - H(k, i)));
      }
    }
    EXPECT_LT(worst, 1e-6);
    if (c.model == PredictionModel::kSin) {
      // The constraint curvature is really there: the beta entries differ
      // from the objective's alone.
      std::vector<double> objective_only(nnz);
      tr.hessian_values(z.data(), sigma, nullptr, objective_only.data());
      double difference = 0.0;
      for (int k = 0; k < nnz; ++k) difference += std::abs(values[k] - objective_only[k]);
      EXPECT_GT(difference, 1.0);
    }
  }
}

// ------------------------------------------------------------- objective

TEST(Transcription, ObjectiveOfAConstantStateIsTpTimesTheStageCost) {
  for (bool control_horizon : {false, true}) {
    MpcSettings s = control_horizon ? control_horizon_settings() : paper_settings();
    s.Kd = 1.0;
    s.Kbeta = 0.5;
    s.Kdint = 0.01;
    const Transcription tr(s);
    std::vector<double> z(tr.variable_count(), 0.25);  // controls play no part
    for (int e = 0; e < tr.element_count(); ++e) {
      for (int j = 1; j <= tr.degree(); ++j) {
        z[tr.state_index(e, j, Transcription::kD)] = 0.4;
        z[tr.state_index(e, j, Transcription::kBeta)] = -0.2;
        z[tr.state_index(e, j, Transcription::kDint)] = 1.5;
      }
    }
    // 30 s x (1 * 0.16 + 0.5 * 0.04 + 0.01 * 2.25) = 30 x 0.2025 = 6.075
    EXPECT_NEAR(tr.objective(z.data()), 6.075, 1e-12);
  }
}

TEST(Transcription, ObjectiveIntegratesPolynomialStatesExactly) {
  MpcSettings s = paper_settings();
  s.Kd = 2.0;
  s.Kbeta = 0.5;
  s.Kdint = 0.1;
  const Transcription tr(s);
  const Eigen::VectorXd& tau = tr.collocation().nodes();
  std::vector<double> z(tr.variable_count(), 0.0);
  for (int e = 0; e < tr.element_count(); ++e) {
    for (int j = 1; j <= tr.degree(); ++j) {
      const double t = tr.element_start(e) + tau(j) * tr.element_length(e);
      z[tr.state_index(e, j, Transcription::kD)] = t / 10.0;
      z[tr.state_index(e, j, Transcription::kBeta)] = 0.1 * t - 1.0;
      z[tr.state_index(e, j, Transcription::kDint)] = t * t / 100.0;
    }
  }
  // int_0^30 (t/10)^2 = 90, int_0^30 (0.1 t - 1)^2 = 30, int_0^30 t^4 / 1e4 = 486.
  EXPECT_NEAR(tr.objective(z.data()), 2.0 * 90.0 + 0.5 * 30.0 + 0.1 * 486.0, 1e-10);
}

TEST(Transcription, ObjectiveIgnoresDintWithoutTheIntegralState) {
  MpcSettings s = paper_settings(PredictionModel::kLinear, false);
  s.Kdint = 100.0;
  const Transcription tr(s);
  std::vector<double> z(tr.variable_count(), 0.0);
  for (int e = 0; e < tr.element_count(); ++e) {
    for (int j = 1; j <= tr.degree(); ++j) {
      z[tr.state_index(e, j, Transcription::kD)] = 1.0;
      z[tr.state_index(e, j, Transcription::kBeta)] = 0.0;
    }
  }
  EXPECT_NEAR(tr.objective(z.data()), 30.0, 1e-12);
}

// ------------------------------------------------------------ interpolation

TEST(Transcription, StateAtAndControlAtInterpolateThePlan) {
  for (bool control_horizon : {false, true}) {
    SCOPED_TRACE(control_horizon ? "control horizon" : "acado");
    MpcSettings s = control_horizon ? control_horizon_settings() : paper_settings();
    s.nu_hat = 0.03;
    const Transcription tr(s);
    const ModelState initial{-2.0, 0.9, 1.0};
    const std::vector<double> u = some_controls(tr.control_count(), s.r_max);
    std::vector<double> z;
    fill_exact(tr, initial, u, z);

    const ModelState at0 = tr.state_at(z.data(), initial, 0.0);
    EXPECT_NEAR(at0.d, initial.d, 1e-12);
    EXPECT_NEAR(at0.beta, initial.beta, 1e-12);
    EXPECT_NEAR(at0.d_int, initial.d_int, 1e-12);
    for (double t : {0.01, 0.06, 0.125, 0.3, 1.0, 1.25, 2.9, 3.0, 7.7, 15.0, 22.2, 29.99, 30.0}) {
      const ModelState expected = exact_at(tr, initial, u, t);
      const ModelState got = tr.state_at(z.data(), initial, t);
      EXPECT_NEAR(got.d, expected.d, 1e-9) << "t = " << t;
      EXPECT_NEAR(got.beta, expected.beta, 1e-9) << "t = " << t;
      EXPECT_NEAR(got.d_int, expected.d_int, 1e-8) << "t = " << t;
    }
    // Piecewise constant, switching at control_start, the last one beyond.
    for (int c = 0; c < tr.control_count(); ++c) {
      const double begin = tr.control_start()[c];
      EXPECT_EQ(tr.control_at(z.data(), begin), u[c]) << "control " << c;
      EXPECT_EQ(tr.control_at(z.data(), begin + 0.06), u[c]) << "control " << c;
    }
    EXPECT_EQ(tr.control_at(z.data(), 29.0), u.back());
    EXPECT_EQ(tr.control_at(z.data(), 35.0), u.back());
  }
}

TEST(Transcription, StateAtReportsZeroDintWithoutTheIntegralState) {
  const Transcription tr(paper_settings(PredictionModel::kLinear, false));
  const ModelState initial{1.0, 0.2, 5.0};
  std::vector<double> z;
  const std::vector<double> u(10, 0.0);
  fill_exact(tr, initial, u, z);
  const ModelState x = tr.state_at(z.data(), initial, 4.0);
  EXPECT_EQ(x.d_int, 0.0);
  EXPECT_NEAR(x.d, 1.0 + 0.5 * 0.2 * 4.0, 1e-12);
  EXPECT_NEAR(x.beta, 0.2, 1e-12);
}

// ----------------------------------------------------------------- guesses

TEST(Transcription, RolloutGuessClampsControlsAndBeta) {
  for (double command : {10.0, -10.0}) {
    SCOPED_TRACE(command);
    const Transcription tr(paper_settings(PredictionModel::kSin));
    const double r_max = tr.settings().r_max;
    std::vector<double> z(tr.variable_count(), 0.0);
    tr.rollout_guess(
        {0.0, 0.0, 0.0}, [command](const ModelState&) { return command; }, z.data());
    for (int c = 0; c < tr.control_count(); ++c) {
      EXPECT_EQ(z[tr.control_index(c)], command > 0 ? r_max : -r_max);
    }
    // 30 s at 20 deg/s would be 600 deg: beta stops at the bound.
    for (int e = 0; e < tr.element_count(); ++e) {
      for (int j = 1; j <= tr.degree(); ++j) {
        const double beta = z[tr.state_index(e, j, Transcription::kBeta)];
        EXPECT_LE(std::abs(beta), kPi);
        EXPECT_TRUE(std::isfinite(z[tr.state_index(e, j, Transcription::kD)]));
      }
    }
    EXPECT_EQ(std::abs(z[tr.state_index(9, 3, Transcription::kBeta)]), kPi);
  }
}

TEST(Transcription, RolloutGuessOfTheLinearModelSolvesTheCollocationEquations) {
  // RK4 is exact for the linear model (a nilpotent chain) under a constant
  // control, as is Radau K = 3: a roll-out that stays inside the beta bound
  // is a feasible point.
  struct Case {
    bool control_horizon;
    Transcription::Policy policy;
    double first_control;
  };
  const ModelState initial{2.0, 0.3, -0.5};
  const std::vector<Case> cases = {
      {false, [](const ModelState& x) { return -0.4 * x.beta - 0.05 * x.d; }, -0.22},
      // In the control-horizon mode the last control is held for 28.75 s: a
      // small one keeps beta inside the bound.
      {true, [](const ModelState&) { return 0.002; }, 0.002},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.control_horizon ? "control horizon" : "acado");
    MpcSettings s = c.control_horizon ? control_horizon_settings() : paper_settings();
    s.nu_hat = 0.1;
    const Transcription tr(s);
    std::vector<double> z(tr.variable_count(), 0.0);
    int calls = 0;
    tr.rollout_guess(
        initial,
        [&](const ModelState& x) {
          ++calls;
          return c.policy(x);
        },
        z.data());
    EXPECT_EQ(calls, tr.control_count());  // once per control interval
    std::vector<double> g(tr.constraint_count());
    tr.constraints(z.data(), initial, g.data());
    EXPECT_LT(max_abs(g), 1e-8);
    for (int k = 0; k < tr.control_count(); ++k) {
      EXPECT_LE(std::abs(z[tr.control_index(k)]), s.r_max);
    }
    // The first control is the policy at the initial state.
    EXPECT_NEAR(z[tr.control_index(0)], c.first_control, 1e-15);
  }
}

TEST(Transcription, ShiftedGuessIsThePreviousPlanLaterWithBetaClamped) {
  MpcSettings s = paper_settings();
  const Transcription tr(s);
  // A plan whose beta reaches pi - 0.01 at Tp while still rising at 0.3 rad/s:
  // extrapolated 0.125 s beyond the horizon it would leave the bound.
  std::vector<double> u(10, 0.0);
  u[9] = 0.3;
  const ModelState initial{0.5, kPi - 0.91, 0.0};
  std::vector<double> previous;
  fill_exact(tr, initial, u, previous);
  std::vector<double> z(tr.variable_count(), -99.0);
  const double shift = 0.125;
  tr.shifted_guess(previous.data(), initial, shift, z.data());

  const Eigen::VectorXd& tau = tr.collocation().nodes();
  for (int e = 0; e < tr.element_count(); ++e) {
    for (int j = 1; j <= tr.degree(); ++j) {
      const double t = tr.element_start(e) + tau(j) * tr.element_length(e) + shift;
      const ModelState expected = exact_at(tr, initial, u, t);
      const double beta = z[tr.state_index(e, j, Transcription::kBeta)];
      EXPECT_LE(beta, kPi);
      EXPECT_NEAR(beta, std::min(expected.beta, kPi), 1e-9) << "e " << e << " j " << j;
      EXPECT_NEAR(z[tr.state_index(e, j, Transcription::kD)], expected.d, 1e-8);
      EXPECT_NEAR(z[tr.state_index(e, j, Transcription::kDint)], expected.d_int, 1e-7);
    }
  }
  EXPECT_EQ(z[tr.state_index(9, 3, Transcription::kBeta)], kPi);
  for (int c = 0; c < tr.control_count(); ++c) {
    const double control = z[tr.control_index(c)];
    EXPECT_LE(std::abs(control), s.r_max);
    EXPECT_EQ(control, u[c]);  // interval starts + 0.125 s stay inside their intervals
  }
}

TEST(Transcription, ShiftedGuessInControlHorizonModeMovesControlsForward) {
  const Transcription tr(control_horizon_settings());
  const double r_max = tr.settings().r_max;
  std::vector<double> u(10);
  for (int c = 0; c < 10; ++c) u[c] = r_max * (c % 2 == 0 ? 1.0 : -1.0);
  std::vector<double> previous;
  fill_exact(tr, {0.0, 0.0, 0.0}, u, previous);
  std::vector<double> z(tr.variable_count(), 0.0);
  tr.shifted_guess(previous.data(), {0.0, 0.0, 0.0}, 0.125, z.data());
  // Intervals are Ts long: a shift of Ts moves every control one slot forward.
  for (int c = 0; c + 1 < 10; ++c) EXPECT_EQ(z[tr.control_index(c)], u[c + 1]) << c;
  EXPECT_EQ(z[tr.control_index(9)], u[9]);
  for (int c = 0; c < 10; ++c) EXPECT_LE(std::abs(z[tr.control_index(c)]), r_max);
}

}  // namespace
}  // namespace mpcg::mpc
