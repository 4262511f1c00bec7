// Radau IIA collocation on the unit interval.
//
// The K collocation points tau_1 < ... < tau_K = 1 are the right Radau points
// (roots of P_K(x) - P_{K-1}(x) mapped from [-1, 1] to [0, 1]); with the
// element's start tau_0 = 0 they carry the Lagrange basis of the state
// polynomial. Radau IIA is A-stable and of order 2K - 1 at the element end.
#pragma once

#include <Eigen/Dense>

#include "mpcg/mpc/mpc_settings.hpp"

namespace mpcg::mpc {

class RadauCollocation {
 public:
  static constexpr int kMinDegree = kMinCollocationDegree;
  static constexpr int kMaxDegree = kMaxCollocationDegree;

  /// Throws mpcg::InputError (field "collocation_degree") outside [1, 5].
  explicit RadauCollocation(int degree);

  int degree() const { return degree_; }
  /// tau_0 = 0, tau_1..tau_K (size K + 1).
  const Eigen::VectorXd& nodes() const { return nodes_; }
  /// derivative(j, l) = L_l'(tau_j), j = 1..K in rows 0..K-1, l = 0..K.
  /// The collocation equations of an element of length h read
  /// sum_l derivative(j, l) x_l = h f(x_j).
  const Eigen::MatrixXd& derivative() const { return derivative_; }
  /// Radau quadrature weights b_1..b_K: int_0^1 g ~= sum_j b_j g(tau_j),
  /// exact for polynomials of degree 2K - 2.
  const Eigen::VectorXd& quadrature_weights() const { return weights_; }
  /// L_0(tau)..L_K(tau): interpolates the state polynomial at any tau.
  Eigen::VectorXd basis(double tau) const;

 private:
  int degree_;
  Eigen::VectorXd nodes_;
  Eigen::MatrixXd lagrange_coefficients_;  // column l: monomial coefficients of L_l
  Eigen::MatrixXd derivative_;
  Eigen::VectorXd weights_;
};

}  // namespace mpcg::mpc
