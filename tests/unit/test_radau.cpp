#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/mpc/radau.hpp"
#include "support/field_of.hpp"

namespace mpcg::mpc {
namespace {

using mpcg::test::field_of;

// sum_j b_j tau_j^m, the Radau quadrature of t^m on [0, 1].
double quadrature_of_power(const RadauCollocation& radau, int m) {
  double sum = 0.0;
  for (int j = 1; j <= radau.degree(); ++j) {
    sum += radau.quadrature_weights()(j - 1) * std::pow(radau.nodes()(j), m);
  }
  return sum;
}

TEST(Radau, DegreeThreeNodesAndWeightsAreTheClassicalOnes) {
  const RadauCollocation radau(3);
  const double s6 = std::sqrt(6.0);
  ASSERT_EQ(radau.nodes().size(), 4);
  EXPECT_EQ(radau.nodes()(0), 0.0);
  EXPECT_NEAR(radau.nodes()(1), (4.0 - s6) / 10.0, 1e-12);
  EXPECT_NEAR(radau.nodes()(2), (4.0 + s6) / 10.0, 1e-12);
  EXPECT_NEAR(radau.nodes()(3), 1.0, 1e-12);
  // Radau IIA order-5 tableau: b = ((16 - sqrt 6)/36, (16 + sqrt 6)/36, 1/9).
  ASSERT_EQ(radau.quadrature_weights().size(), 3);
  EXPECT_NEAR(radau.quadrature_weights()(0), (16.0 - s6) / 36.0, 1e-12);
  EXPECT_NEAR(radau.quadrature_weights()(1), (16.0 + s6) / 36.0, 1e-12);
  EXPECT_NEAR(radau.quadrature_weights()(2), 1.0 / 9.0, 1e-12);
}

TEST(Radau, DegreeOneIsImplicitEuler) {
  const RadauCollocation radau(1);
  ASSERT_EQ(radau.nodes().size(), 2);
  EXPECT_EQ(radau.nodes()(0), 0.0);
  EXPECT_NEAR(radau.nodes()(1), 1.0, 1e-15);
  ASSERT_EQ(radau.quadrature_weights().size(), 1);
  EXPECT_NEAR(radau.quadrature_weights()(0), 1.0, 1e-15);
  // x_1 - x_0 = h f(x_1): derivative row (-1, 1).
  ASSERT_EQ(radau.derivative().rows(), 1);
  ASSERT_EQ(radau.derivative().cols(), 2);
  EXPECT_NEAR(radau.derivative()(0, 0), -1.0, 1e-14);
  EXPECT_NEAR(radau.derivative()(0, 1), 1.0, 1e-14);
}

TEST(Radau, DegreeTwoNodesAndWeights) {
  const RadauCollocation radau(2);
  ASSERT_EQ(radau.nodes().size(), 3);
  EXPECT_EQ(radau.nodes()(0), 0.0);
  EXPECT_NEAR(radau.nodes()(1), 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(radau.nodes()(2), 1.0, 1e-14);
  // Radau IIA order 3: b = (3/4, 1/4).
  EXPECT_NEAR(radau.quadrature_weights()(0), 0.75, 1e-14);
  EXPECT_NEAR(radau.quadrature_weights()(1), 0.25, 1e-14);
}

TEST(Radau, NodesAreIncreasingInsideTheUnitIntervalAndEndAtOne) {
  for (int K = RadauCollocation::kMinDegree; K <= RadauCollocation::kMaxDegree; ++K) {
    SCOPED_TRACE("degree " + std::to_string(K));
    const RadauCollocation radau(K);
    EXPECT_EQ(radau.degree(), K);
    ASSERT_EQ(radau.nodes().size(), K + 1);
    ASSERT_EQ(radau.derivative().rows(), K);
    ASSERT_EQ(radau.derivative().cols(), K + 1);
    ASSERT_EQ(radau.quadrature_weights().size(), K);
    EXPECT_EQ(radau.nodes()(0), 0.0);
    EXPECT_NEAR(radau.nodes()(K), 1.0, 1e-14);
    for (int j = 1; j <= K; ++j) EXPECT_GT(radau.nodes()(j), radau.nodes()(j - 1) + 1e-3);
    for (int j = 0; j < K; ++j) EXPECT_GT(radau.quadrature_weights()(j), 0.0);
  }
}

TEST(Radau, QuadratureIsExactUpToDegreeTwoKMinusTwoAndNotBeyond) {
  for (int K = RadauCollocation::kMinDegree; K <= RadauCollocation::kMaxDegree; ++K) {
    SCOPED_TRACE("degree " + std::to_string(K));
    const RadauCollocation radau(K);
    EXPECT_NEAR(radau.quadrature_weights().sum(), 1.0, 1e-13);
    for (int m = 0; m <= 2 * K - 2; ++m) {
      EXPECT_NEAR(quadrature_of_power(radau, m), 1.0 / (m + 1.0), 1e-12) << "t^" << m;
    }
    // Radau with K points has degree of exactness exactly 2K - 2.
    const int m = 2 * K - 1;
    EXPECT_GT(std::abs(quadrature_of_power(radau, m) - 1.0 / (m + 1.0)), 1e-6) << "t^" << m;
  }
}

TEST(Radau, DerivativeMatrixDifferentiatesPolynomialsOfDegreeKExactly) {
  for (int K = RadauCollocation::kMinDegree; K <= RadauCollocation::kMaxDegree; ++K) {
    SCOPED_TRACE("degree " + std::to_string(K));
    const RadauCollocation radau(K);
    const Eigen::VectorXd& tau = radau.nodes();
    for (int degree = 0; degree <= K; ++degree) {
      // p(t) = sum_m c_m t^m with fixed, non-trivial coefficients.
      Eigen::VectorXd c(degree + 1);
      for (int m = 0; m <= degree; ++m) c(m) = 0.7 - 0.3 * m + 0.11 * m * m;
      auto p = [&](double t) {
        double v = 0.0;
        for (int m = 0; m <= degree; ++m) v += c(m) * std::pow(t, m);
        return v;
      };
      auto dp = [&](double t) {
        double v = 0.0;
        for (int m = 1; m <= degree; ++m) v += m * c(m) * std::pow(t, m - 1);
        return v;
      };
      Eigen::VectorXd values(K + 1);
      for (int l = 0; l <= K; ++l) values(l) = p(tau(l));
      const Eigen::VectorXd slopes = radau.derivative() * values;
      for (int j = 1; j <= K; ++j) {
        EXPECT_NEAR(slopes(j - 1), dp(tau(j)), 1e-10) << "polynomial degree " << degree;
      }
    }
    // The rows of D annihilate constants.
    for (int j = 0; j < K; ++j) EXPECT_NEAR(radau.derivative().row(j).sum(), 0.0, 1e-11);
  }
}

TEST(Radau, BasisIsAPartitionOfUnityAndInterpolates) {
  for (int K = RadauCollocation::kMinDegree; K <= RadauCollocation::kMaxDegree; ++K) {
    SCOPED_TRACE("degree " + std::to_string(K));
    const RadauCollocation radau(K);
    const Eigen::VectorXd& tau = radau.nodes();
    for (double t : {0.0, 0.05, 0.37, 0.5, 0.81, 1.0, 1.3}) {
      const Eigen::VectorXd L = radau.basis(t);
      ASSERT_EQ(L.size(), K + 1);
      EXPECT_NEAR(L.sum(), 1.0, 1e-11) << "tau = " << t;
      // It reproduces t^K (and hence every polynomial of degree <= K).
      double interpolated = 0.0;
      for (int l = 0; l <= K; ++l) interpolated += L(l) * std::pow(tau(l), K);
      EXPECT_NEAR(interpolated, std::pow(t, K), 1e-10) << "tau = " << t;
    }
    for (int i = 0; i <= K; ++i) {
      const Eigen::VectorXd L = radau.basis(tau(i));
      for (int l = 0; l <= K; ++l) {
        EXPECT_NEAR(L(l), i == l ? 1.0 : 0.0, 1e-11) << "node " << i << ", basis " << l;
      }
    }
  }
}

TEST(Radau, DegreesOutsideOneToFiveAreRefused) {
  EXPECT_EQ(field_of([] { RadauCollocation radau(0); }), "collocation_degree");
  EXPECT_EQ(field_of([] { RadauCollocation radau(6); }), "collocation_degree");
  EXPECT_EQ(field_of([] { RadauCollocation radau(-1); }), "collocation_degree");
  EXPECT_THROW(RadauCollocation(0), InputError);
  EXPECT_THROW(RadauCollocation(6), InputError);
}

}  // namespace
}  // namespace mpcg::mpc
