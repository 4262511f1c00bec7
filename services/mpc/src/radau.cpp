#include "mpcg/mpc/radau.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::mpc {

namespace {

// Legendre polynomial P_n and its derivative at x, by the three-term recurrence.
void legendre(int n, double x, double& value, double& slope) {
  double p_prev = 1.0, p = x;
  if (n == 0) {
    value = 1.0;
    slope = 0.0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const double p_next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * p_prev) / k;
    p_prev = p;
    p = p_next;
  }
  value = p;
  // (x^2 - 1) P_n' = n (x P_n - P_{n-1}); only used inside (-1, 1).
  slope = n * (x * p - p_prev) / (x * x - 1.0);
}

// Interior right-Radau points on (-1, 1): the K - 1 roots of
// q(x) = (P_K(x) - P_{K-1}(x)) / (x - 1), found by Newton's method from
// Chebyshev-like guesses with deflation of the known root x = 1.
Eigen::VectorXd right_radau_points(int degree) {
  Eigen::VectorXd tau(degree);
  tau(degree - 1) = 1.0;
  for (int i = 0; i < degree - 1; ++i) {
    // Initial guess between Gauss-Radau's asymptotic positions.
    double x = -std::cos((2.0 * i + 1.0) * M_PI / (2.0 * degree - 1.0));
    for (int iteration = 0; iteration < 100; ++iteration) {
      double pk, dpk, pk1, dpk1;
      legendre(degree, x, pk, dpk);
      legendre(degree - 1, x, pk1, dpk1);
      const double f = pk - pk1;
      const double df = dpk - dpk1;
      // Deflate the root at 1 and the roots already found.
      double correction = f / df;
      double deflation = 1.0 / (x - 1.0);
      for (int j = 0; j < i; ++j) deflation += 1.0 / (x - (2.0 * tau(j) - 1.0));
      correction = correction / (1.0 - correction * deflation);
      x -= correction;
      if (std::abs(correction) < 1e-15) break;
    }
    tau(i) = 0.5 * (x + 1.0);
  }
  std::sort(tau.data(), tau.data() + degree);
  return tau;
}

}  // namespace

RadauCollocation::RadauCollocation(int degree) : degree_(degree) {
  if (degree < kMinDegree || degree > kMaxDegree) {
    throw InputError("collocation_degree", "must be in [1, 5], got " + std::to_string(degree));
  }
  const int n = degree + 1;
  nodes_.resize(n);
  nodes_(0) = 0.0;
  nodes_.tail(degree) = right_radau_points(degree);

  // Lagrange basis through tau_0..tau_K in monomial form: V c_l = e_l.
  Eigen::MatrixXd vandermonde(n, n);
  for (int i = 0; i < n; ++i)
    for (int m = 0; m < n; ++m) vandermonde(i, m) = std::pow(nodes_(i), m);
  lagrange_coefficients_ = vandermonde.fullPivLu().inverse();

  derivative_.resize(degree, n);
  for (int j = 1; j <= degree; ++j) {
    for (int l = 0; l < n; ++l) {
      double slope = 0.0;
      for (int m = 1; m < n; ++m)
        slope += m * lagrange_coefficients_(m, l) * std::pow(nodes_(j), m - 1);
      derivative_(j - 1, l) = slope;
    }
  }

  // Quadrature on tau_1..tau_K alone: sum_j b_j tau_j^m = 1 / (m + 1).
  Eigen::MatrixXd moments(degree, degree);
  Eigen::VectorXd exact(degree);
  for (int m = 0; m < degree; ++m) {
    for (int j = 0; j < degree; ++j) moments(m, j) = std::pow(nodes_(j + 1), m);
    exact(m) = 1.0 / (m + 1.0);
  }
  weights_ = moments.fullPivLu().solve(exact);
}

Eigen::VectorXd RadauCollocation::basis(double tau) const {
  const int n = degree_ + 1;
  Eigen::VectorXd powers(n);
  powers(0) = 1.0;
  for (int m = 1; m < n; ++m) powers(m) = powers(m - 1) * tau;
  return lagrange_coefficients_.transpose() * powers;
}

}  // namespace mpcg::mpc
