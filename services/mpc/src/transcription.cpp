#include "mpcg/mpc/transcription.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::mpc {

namespace {
// Ipopt treats bounds beyond 1e19 as infinite.
constexpr double kInfinity = 2e19;
// Step of the RK4 roll-out that builds primal guesses, s.
constexpr double kRolloutStep = 0.05;
}  // namespace

void validate(const PathPreview& preview) {
  require_finite("preview.along_speed", preview.along_speed);
  require_non_negative("preview.along_speed", preview.along_speed);
  require_finite("preview.nu_along", preview.nu_along);
  if (preview.nu_across) require_finite("preview.nu_across", *preview.nu_across);
  for (size_t i = 0; i < preview.curvature.size(); ++i) {
    const std::string field = "preview.curvature[" + std::to_string(i) + "]";
    const auto [distance, kappa] = preview.curvature[i];
    require_finite(field, distance);
    require_finite(field, kappa);
    if (i == 0 && distance != 0.0) {
      throw InputError(field, "the first piece must start at 0 m, got " + std::to_string(distance));
    }
    if (i > 0 && distance <= preview.curvature[i - 1].first) {
      throw InputError(field, "distances must be ascending, got " + std::to_string(distance) +
                                  " after " + std::to_string(preview.curvature[i - 1].first));
    }
    if (std::abs(kappa) > kMaxPreviewCurvature) {
      throw InputError(field, "|kappa| must be <= " + std::to_string(kMaxPreviewCurvature) +
                                  " 1/m, got " + std::to_string(kappa));
    }
  }
}

Transcription::Transcription(const MpcSettings& settings)
    : settings_(settings),
      collocation_(settings.collocation_degree),
      state_dim_(settings.use_dint ? 3 : 2) {
  build_grid();
  build_jacobian_structure();
  point_kappa_.assign(static_cast<size_t>(element_count() * degree()), 0.0);
}

void Transcription::set_preview(const PathPreview& preview) {
  preview_ = preview;
  const Eigen::VectorXd& tau = collocation_.nodes();
  for (int e = 0, k = 0; e < element_count(); ++e) {
    for (int j = 1; j <= degree(); ++j, ++k) {
      point_kappa_[static_cast<size_t>(k)] =
          curvature_at(element_start_[e] + tau(j) * element_length_[e]);
    }
  }
}

double Transcription::curvature_at(double t) const {
  const auto& pieces = preview_.curvature;
  if (!settings_.path_model || pieces.empty()) return 0.0;
  const double ahead = preview_.along_speed * t;
  // The last piece starting at or before `ahead` (the first starts at 0).
  const auto after = std::upper_bound(pieces.begin(), pieces.end(), ahead,
                                      [](double s, const auto& piece) { return s < piece.first; });
  return after == pieces.begin() ? pieces.front().second : std::prev(after)->second;
}

void Transcription::build_grid() {
  const int n = settings_.Nsteps;
  const int split = settings_.elements_per_interval;
  auto add_interval = [&](double start, double length, int control) {
    for (int k = 0; k < split; ++k) {
      element_start_.push_back(start + k * length / split);
      element_length_.push_back(length / split);
      element_control_.push_back(control);
    }
  };
  const double control_horizon = n * settings_.Ts;
  const bool equal_split =
      settings_.horizon_mode == HorizonMode::kAcado || control_horizon >= settings_.Tp - 1e-12;
  const double interval = equal_split ? settings_.Tp / n : settings_.Ts;
  for (int c = 0; c < n; ++c) {
    control_start_.push_back(c * interval);
    add_interval(c * interval, interval, c);
  }
  if (!equal_split) {
    // The tail [Tc, Tp] holds the last control; it gets elements no longer
    // than the ACADO interval Tp / Nsteps so the sin model stays accurate.
    const double tail = settings_.Tp - control_horizon;
    const int pieces = std::max(1, static_cast<int>(std::ceil(tail / (settings_.Tp / n) - 1e-9)));
    for (int k = 0; k < pieces; ++k) {
      add_interval(control_horizon + k * tail / pieces, tail / pieces, n - 1);
    }
  }
  control_count_ = n;
}

void Transcription::build_jacobian_structure() {
  const int K = degree();
  const Eigen::MatrixXd& D = collocation_.derivative();
  for (int e = 0; e < element_count(); ++e) {
    const double h = element_length_[e];
    for (int j = 1; j <= K; ++j) {
      for (int m = 0; m < state_dim_; ++m) {
        const int row = state_index(e, j, m);
        auto add = [&](int col, double value) {
          jacobian_rows_.push_back(row);
          jacobian_cols_.push_back(col);
          jacobian_constant_.push_back(value);
        };
        for (int l = 1; l <= K; ++l) {
          if (m == kBeta && l == j && path_sin()) {
            jacobian_turn_beta_.push_back(static_cast<int>(jacobian_rows_.size()));
          }
          add(state_index(e, l, m), D(j - 1, l));
        }
        if (e > 0) add(state_index(e - 1, K, m), D(j - 1, 0));
        if (m == kD) {
          jacobian_coupling_.push_back(static_cast<int>(jacobian_rows_.size()));
          add(state_index(e, j, kBeta), -h * settings_.U);  // linear model; sin: updated
        } else if (m == kBeta) {
          add(control_index(element_control_[e]), -h);
          if (path_sin()) {
            jacobian_turn_d_.push_back(static_cast<int>(jacobian_rows_.size()));
            add(state_index(e, j, kD), 0.0);  // updated
          }
        } else {
          add(state_index(e, j, kD), -h);
        }
      }
    }
  }
}

void Transcription::variable_bounds(double* lower, double* upper) const {
  for (int i = 0; i < constraint_count(); ++i) {
    const bool is_beta = i % state_dim_ == kBeta;
    lower[i] = is_beta ? -settings_.beta_bound : -kInfinity;
    upper[i] = is_beta ? settings_.beta_bound : kInfinity;
  }
  for (int c = 0; c < control_count_; ++c) {
    lower[control_index(c)] = -settings_.r_max;
    upper[control_index(c)] = settings_.r_max;
  }
}

double Transcription::objective(const double* z) const {
  const Eigen::VectorXd& b = collocation_.quadrature_weights();
  const double weight[3] = {settings_.Kd, settings_.Kbeta, settings_.Kdint};
  double cost = 0.0;
  for (int e = 0; e < element_count(); ++e) {
    for (int j = 1; j <= degree(); ++j) {
      for (int m = 0; m < state_dim_; ++m) {
        const double x = z[state_index(e, j, m)];
        cost += element_length_[e] * b(j - 1) * weight[m] * x * x;
      }
    }
  }
  return cost;
}

void Transcription::objective_gradient(const double* z, double* gradient) const {
  const Eigen::VectorXd& b = collocation_.quadrature_weights();
  const double weight[3] = {settings_.Kd, settings_.Kbeta, settings_.Kdint};
  for (int e = 0; e < element_count(); ++e) {
    for (int j = 1; j <= degree(); ++j) {
      for (int m = 0; m < state_dim_; ++m) {
        const int i = state_index(e, j, m);
        gradient[i] = 2.0 * element_length_[e] * b(j - 1) * weight[m] * z[i];
      }
    }
  }
  std::fill(gradient + control_index(0), gradient + variable_count(), 0.0);
}

Eigen::Vector3d Transcription::dynamics(const Eigen::Vector3d& x, double u, double kappa) const {
  const bool linear = settings_.model == PredictionModel::kLinear;
  const double beta_term = linear ? x(kBeta) : std::sin(x(kBeta));
  double beta_rate = u;
  if (settings_.path_model) {
    // The heading error turns with the path: linear about r = kappa U, beta = d = 0.
    beta_rate -= linear ? kappa * preview_.along_speed
                        : kappa * (settings_.U * std::cos(x(kBeta)) + preview_.nu_along) /
                              (1.0 - kappa * x(kD));
  }
  return {settings_.U * beta_term + preview_.nu_across.value_or(settings_.nu_hat), beta_rate,
          x(kD)};
}

void Transcription::integrate(Eigen::Vector3d& x, double u, double& t, double target) const {
  while (t < target - 1e-12) {
    const double dt = std::min(kRolloutStep, target - t);
    const double kappa_start = curvature_at(t), kappa_mid = curvature_at(t + 0.5 * dt);
    const Eigen::Vector3d k1 = dynamics(x, u, kappa_start);
    const Eigen::Vector3d k2 = dynamics(x + 0.5 * dt * k1, u, kappa_mid);
    const Eigen::Vector3d k3 = dynamics(x + 0.5 * dt * k2, u, kappa_mid);
    const Eigen::Vector3d k4 = dynamics(x + dt * k3, u, curvature_at(t + dt));
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    x(kBeta) = std::clamp(x(kBeta), -settings_.beta_bound, settings_.beta_bound);
    t += dt;
  }
}

Eigen::Vector3d Transcription::element_state(const double* z, const ModelState& initial,
                                             int element, int point) const {
  if (point == 0) {
    if (element == 0) return {initial.d, initial.beta, initial.d_int};
    return element_state(z, initial, element - 1, degree());
  }
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int m = 0; m < state_dim_; ++m) x(m) = z[state_index(element, point, m)];
  return x;
}

void Transcription::constraints(const double* z, const ModelState& initial, double* g) const {
  const int K = degree();
  const Eigen::MatrixXd& D = collocation_.derivative();
  for (int e = 0; e < element_count(); ++e) {
    const double u = z[control_index(element_control_[e])];
    // Fixed capacity (degree <= 5): no allocation in the hot path.
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, RadauCollocation::kMaxDegree + 1> x(3, K + 1);
    for (int l = 0; l <= K; ++l) x.col(l) = element_state(z, initial, e, l);
    for (int j = 1; j <= K; ++j) {
      const Eigen::Vector3d residual =
          x * D.row(j - 1).transpose() -
          element_length_[e] * dynamics(x.col(j), u, point_curvature(e, j));
      for (int m = 0; m < state_dim_; ++m) g[state_index(e, j, m)] = residual(m);
    }
  }
}

void Transcription::jacobian_structure(int* rows, int* cols) const {
  std::copy(jacobian_rows_.begin(), jacobian_rows_.end(), rows);
  std::copy(jacobian_cols_.begin(), jacobian_cols_.end(), cols);
}

void Transcription::jacobian_values(const double* z, double* values) const {
  std::copy(jacobian_constant_.begin(), jacobian_constant_.end(), values);
  if (settings_.model == PredictionModel::kLinear) return;
  for (int e = 0, k = 0; e < element_count(); ++e) {
    for (int j = 1; j <= degree(); ++j, ++k) {
      const double beta = z[state_index(e, j, kBeta)];
      values[jacobian_coupling_[k]] = -element_length_[e] * settings_.U * std::cos(beta);
      if (!path_sin()) continue;
      // g_beta = ... - h (r - q), q = kappa (U cos(beta) + nu_t) / (1 - kappa d).
      const double kappa = point_curvature(e, j);
      const double w = 1.0 / (1.0 - kappa * z[state_index(e, j, kD)]);
      const double along = settings_.U * std::cos(beta) + preview_.nu_along;
      values[jacobian_turn_beta_[k]] -=
          element_length_[e] * kappa * settings_.U * std::sin(beta) * w;
      values[jacobian_turn_d_[k]] = element_length_[e] * kappa * kappa * along * w * w;
    }
  }
}

void Transcription::hessian_structure(int* rows, int* cols) const {
  const int diagonal = element_count() * degree() * state_dim_;
  for (int i = 0; i < diagonal; ++i) rows[i] = cols[i] = i;
  if (!path_sin()) return;
  for (int e = 0, k = diagonal; e < element_count(); ++e) {
    for (int j = 1; j <= degree(); ++j, ++k) {
      rows[k] = state_index(e, j, kBeta);  // lower triangle: beta follows d
      cols[k] = state_index(e, j, kD);
    }
  }
}

void Transcription::hessian_values(const double* z, double objective_factor,
                                   const double* multipliers, double* values) const {
  const Eigen::VectorXd& b = collocation_.quadrature_weights();
  const double weight[3] = {settings_.Kd, settings_.Kbeta, settings_.Kdint};
  const bool sin_model = settings_.model == PredictionModel::kSin;
  for (int e = 0; e < element_count(); ++e) {
    const double h = element_length_[e];
    for (int j = 1; j <= degree(); ++j) {
      for (int m = 0; m < state_dim_; ++m) {
        const int i = state_index(e, j, m);
        values[i] = objective_factor * 2.0 * h * b(j - 1) * weight[m];
        if (sin_model && m == kBeta && multipliers != nullptr) {
          // g_d = ... - h (U sin(beta) + nu): d2 g_d / d beta2 = h U sin(beta).
          values[i] += multipliers[state_index(e, j, kD)] * h * settings_.U * std::sin(z[i]);
        }
      }
    }
  }
  if (!path_sin()) return;
  // The beta row's h q, q = kappa (U cos(beta) + nu_t) w, w = 1 / (1 - kappa d).
  for (int e = 0, k = element_count() * degree() * state_dim_; e < element_count(); ++e) {
    const double h = element_length_[e];
    for (int j = 1; j <= degree(); ++j, ++k) {
      const double lambda = multipliers == nullptr ? 0.0 : multipliers[state_index(e, j, kBeta)];
      const double kappa = point_curvature(e, j);
      const double beta = z[state_index(e, j, kBeta)];
      const double w = 1.0 / (1.0 - kappa * z[state_index(e, j, kD)]);
      const double along = settings_.U * std::cos(beta) + preview_.nu_along;
      const double scale = lambda * h * kappa;
      values[state_index(e, j, kBeta)] -= scale * settings_.U * std::cos(beta) * w;
      values[state_index(e, j, kD)] += scale * 2.0 * kappa * kappa * along * w * w * w;
      values[k] = -scale * kappa * settings_.U * std::sin(beta) * w * w;
    }
  }
}

ModelState Transcription::state_at(const double* z, const ModelState& initial, double t) const {
  int e = 0;
  while (e + 1 < element_count() && t >= element_start_[e + 1]) ++e;
  const double tau = (t - element_start_[e]) / element_length_[e];
  const Eigen::VectorXd basis = collocation_.basis(tau);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int l = 0; l <= degree(); ++l) x += basis(l) * element_state(z, initial, e, l);
  return {x(kD), x(kBeta), state_dim_ == 3 ? x(kDint) : 0.0};
}

double Transcription::control_at(const double* z, double t) const {
  int c = 0;
  while (c + 1 < control_count_ && t >= control_start_[c + 1]) ++c;
  return z[control_index(c)];
}

void Transcription::rollout_guess(const ModelState& initial, const Policy& policy,
                                  double* z) const {
  Eigen::Vector3d x(initial.d, initial.beta, state_dim_ == 3 ? initial.d_int : 0.0);
  double t = 0.0;
  int control = -1;
  double u = 0.0;
  const Eigen::VectorXd& tau = collocation_.nodes();
  for (int e = 0; e < element_count(); ++e) {
    if (element_control_[e] != control) {
      control = element_control_[e];
      u = policy({x(kD), x(kBeta), x(kDint)});
      if (settings_.path_model) u += path_yaw_rate(element_start_[e]);
      u = std::clamp(u, -settings_.r_max, settings_.r_max);
      z[control_index(control)] = u;
    }
    for (int j = 1; j <= degree(); ++j) {
      integrate(x, u, t, element_start_[e] + tau(j) * element_length_[e]);
      for (int m = 0; m < state_dim_; ++m) z[state_index(e, j, m)] = x(m);
    }
  }
}

void Transcription::shifted_guess(const double* previous_z, const ModelState& previous_initial,
                                  double shift, double* z) const {
  const Eigen::VectorXd& tau = collocation_.nodes();
  // Along a path the tail beyond the previous horizon is rolled out under the
  // last control through the curvature ahead, not extrapolated.
  const ModelState end =
      settings_.path_model ? state_at(previous_z, previous_initial, settings_.Tp) : ModelState{};
  Eigen::Vector3d tail(end.d, end.beta, end.d_int);
  double tail_t = settings_.Tp - shift;
  const double last_control = previous_z[control_index(control_count_ - 1)];
  for (int e = 0; e < element_count(); ++e) {
    for (int j = 1; j <= degree(); ++j) {
      const double t = element_start_[e] + tau(j) * element_length_[e] + shift;
      ModelState x = state_at(previous_z, previous_initial, t);
      if (settings_.path_model && t > settings_.Tp) {
        integrate(tail, last_control, tail_t, t - shift);
        x = {tail(kD), tail(kBeta), tail(kDint)};
      }
      const double values[3] = {
          x.d, std::clamp(x.beta, -settings_.beta_bound, settings_.beta_bound), x.d_int};
      for (int m = 0; m < state_dim_; ++m) z[state_index(e, j, m)] = values[m];
    }
  }
  for (int c = 0; c < control_count_; ++c) {
    z[control_index(c)] = control_at(previous_z, control_start_[c] + shift);
  }
}

}  // namespace mpcg::mpc
