// Direct collocation of the line-following optimal control problem.
//
// The horizon [0, Tp] is cut into control intervals with one constant yaw
// rate each, every interval into `elements_per_interval` collocation
// elements of Radau IIA degree K. The decision vector z holds, element by
// element, the state at the K collocation points (the last one is the
// element's end, so continuity is built in), followed by the controls:
//
//   z = [x_{0,1} .. x_{0,K}, x_{1,1} .. x_{E-1,K}, u_0 .. u_{N-1}],
//   x = (d, beta[, d_int]).
//
// Constraints, for every element e and point j (h_e the element length):
//   sum_l D(j, l) x_{e,l} - h_e f(x_{e,j}, u_e) = 0,   x_{0,0} = the measured state,
// objective: the Radau quadrature of eq. (7),
//   J = sum_e h_e sum_j b_j (Kd d^2 + Kbeta beta^2 + Kdint d_int^2).
// For the linear model the constraints are linear and J quadratic: constant
// derivatives, which the solver is told.
//
// With settings.path_model the prediction follows a path of lines and arcs:
// every collocation point at time t gets the curvature kappa(along_speed t)
// of a PathPreview, and
//   linear: beta' = r - kappa along_speed   (affine: derivatives stay constant)
//   sin:    beta' = r - kappa (U cos(beta) + nu_along) / (1 - kappa d),
// the Serret-Frenet heading error; the sin model's beta rows then depend on
// d, and its Hessian has a (beta, d) entry per point (docs/mpc.md).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/mpc/radau.hpp"

namespace mpcg::mpc {

/// The model's state (d, beta, d_int); d_int is ignored without the integral state.
struct ModelState {
  double d = 0.0;
  double beta = 0.0;
  double d_int = 0.0;
};

/// The curvature of the path ahead, for settings.path_model.
struct PathPreview {
  /// (m ahead along the path, kappa 1/m) from which each piece starts,
  /// ascending, the first at 0 m; empty: straight.
  std::vector<std::pair<double, double>> curvature;
  double along_speed = 0.0;  ///< m/s, U + the current along the path: places the pieces in time
  double nu_along = 0.0;     ///< m/s, the current along the path (the sin model's s')
  /// m/s, the current across the path (an estimate); empty: MpcSettings::nu_hat.
  std::optional<double> nu_across;
};

/// Largest |kappa| a preview may hold, 1/m.
inline constexpr double kMaxPreviewCurvature = 10.0;

/// Throws mpcg::InputError naming the first bad field ("preview.curvature[3]",
/// "preview.along_speed", ...): a non-finite value, a first piece not at 0 m,
/// distances not ascending, |kappa| > kMaxPreviewCurvature, along_speed < 0.
void validate(const PathPreview& preview);

class Transcription {
 public:
  enum Component { kD = 0, kBeta = 1, kDint = 2 };

  /// `settings` must have passed validate().
  explicit Transcription(const MpcSettings& settings);

  const MpcSettings& settings() const { return settings_; }
  const RadauCollocation& collocation() const { return collocation_; }
  int state_dim() const { return state_dim_; }
  int degree() const { return collocation_.degree(); }
  int element_count() const { return static_cast<int>(element_start_.size()); }
  int control_count() const { return control_count_; }
  int variable_count() const { return element_count() * degree() * state_dim_ + control_count_; }
  int constraint_count() const { return element_count() * degree() * state_dim_; }
  bool has_constant_derivatives() const { return settings_.model == PredictionModel::kLinear; }
  /// The sin model along a path: beta rows depend on d and beta.
  bool path_sin() const { return settings_.path_model && settings_.model == PredictionModel::kSin; }

  /// The curvature ahead for every later call (used with settings.path_model
  /// only); `preview` must have passed validate().
  void set_preview(const PathPreview& preview);
  const PathPreview& preview() const { return preview_; }
  /// kappa of the preview at time t (0 without path_model).
  double curvature_at(double t) const;
  /// The yaw rate that follows the path at time t, kappa along_speed (0
  /// without path_model): the feed-forward of roll-outs and the fallback.
  double path_yaw_rate(double t) const { return curvature_at(t) * preview_.along_speed; }

  int state_index(int element, int point, int component) const {
    return (element * degree() + point - 1) * state_dim_ + component;  // point in 1..K
  }
  int control_index(int control) const { return element_count() * degree() * state_dim_ + control; }
  double element_start(int element) const { return element_start_[element]; }
  double element_length(int element) const { return element_length_[element]; }
  int element_control(int element) const { return element_control_[element]; }
  /// The start time of every control interval (size control_count()).
  const std::vector<double>& control_start() const { return control_start_; }

  void variable_bounds(double* lower, double* upper) const;

  double objective(const double* z) const;
  void objective_gradient(const double* z, double* gradient) const;
  void constraints(const double* z, const ModelState& initial, double* g) const;

  int jacobian_nonzeros() const { return static_cast<int>(jacobian_rows_.size()); }
  void jacobian_structure(int* rows, int* cols) const;
  void jacobian_values(const double* z, double* values) const;

  /// The Lagrangian Hessian is diagonal on the state variables, followed
  /// (path_sin() only) by one (beta, d) entry per collocation point.
  int hessian_nonzeros() const {
    const int points = element_count() * degree();
    return points * state_dim_ + (path_sin() ? points : 0);
  }
  void hessian_structure(int* rows, int* cols) const;
  void hessian_values(const double* z, double objective_factor, const double* multipliers,
                      double* values) const;

  /// The state polynomial at time t in [0, Tp] (extrapolated beyond Tp).
  ModelState state_at(const double* z, const ModelState& initial, double t) const;
  /// The piecewise-constant control at time t (the last one beyond Tp).
  double control_at(const double* z, double t) const;

  /// A primal guess: the model rolled out under `policy` (a yaw rate from the
  /// state, held over each control interval and clamped to the bound; along
  /// a path plus path_yaw_rate() at the interval's start).
  using Policy = std::function<double(const ModelState&)>;
  void rollout_guess(const ModelState& initial, const Policy& policy, double* z) const;
  /// A primal guess: the previous solution `previous_z` (for `previous_initial`)
  /// evaluated `shift` seconds later, the tail extrapolated.
  void shifted_guess(const double* previous_z, const ModelState& previous_initial, double shift,
                     double* z) const;

 private:
  Eigen::Vector3d dynamics(const Eigen::Vector3d& x, double u, double kappa) const;
  /// The RK4 roll-out of x from t to `target` under the constant control u.
  void integrate(Eigen::Vector3d& x, double u, double& t, double target) const;
  double point_curvature(int element, int point) const {
    return point_kappa_[static_cast<size_t>(element * degree() + point - 1)];
  }
  Eigen::Vector3d element_state(const double* z, const ModelState& initial, int element,
                                int point) const;
  void build_grid();
  void build_jacobian_structure();

  MpcSettings settings_;
  RadauCollocation collocation_;
  int state_dim_;
  int control_count_ = 0;
  std::vector<double> element_start_, element_length_, control_start_;
  std::vector<int> element_control_;
  std::vector<int> jacobian_rows_, jacobian_cols_;
  std::vector<double> jacobian_constant_;  // values that do not depend on z
  std::vector<int> jacobian_coupling_;     // where the d-row entry wrt beta sits, per (e, j)
  // path_sin() only, per (e, j): the beta-row entries wrt beta and wrt d.
  std::vector<int> jacobian_turn_beta_, jacobian_turn_d_;
  PathPreview preview_;
  std::vector<double> point_kappa_;  // kappa per (e, j); all 0 without a preview
};

}  // namespace mpcg::mpc
