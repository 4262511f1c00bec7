#include "mpcg/navigation/navigation_filter.hpp"

#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::navigation {

void validate(const FilterSettings& s, const std::string& prefix) {
  require_positive(prefix + ".position_noise", s.position_noise);
  require_positive(prefix + ".current_noise", s.current_noise);
  require_positive(prefix + ".initial_current_sigma", s.initial_current_sigma);
  require_positive(prefix + ".gate", s.gate);
  if (s.max_consecutive_rejections < 1)
    throw InputError(prefix + ".max_consecutive_rejections", "must be >= 1");
}

Eigen::Vector2d mean_water_velocity(double u0, double psi0, double u1, double psi1) {
  return 0.5 * Eigen::Vector2d(u0 * std::cos(psi0) + u1 * std::cos(psi1),
                               u0 * std::sin(psi0) + u1 * std::sin(psi1));
}

NavigationFilter::NavigationFilter(FilterSettings settings, double fix_sigma)
    : settings_(settings), fix_variance_(fix_sigma * fix_sigma) {
  validate(settings_);
  require_positive("filter.fix_sigma", fix_sigma);
}

void NavigationFilter::predict(double dt, double vx, double vy) {
  require_positive("filter.dt", dt);
  require_finite("filter.vx", vx);
  require_finite("filter.vy", vy);
  if (!initialised_) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = dt;
  F(1, 3) = dt;
  state_(0) += (vx + state_(2)) * dt;
  state_(1) += (vy + state_(3)) * dt;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  const double qp = settings_.position_noise * settings_.position_noise * dt;
  const double qc = settings_.current_noise * settings_.current_noise * dt;
  Q.diagonal() << qp, qp, qc, qc;
  covariance_ = F * covariance_ * F.transpose() + Q;
}

bool is_covariance(const Eigen::Matrix2d& c) {
  return c.allFinite() && c(0, 1) == c(1, 0) && c(0, 0) > 0.0 && c.determinant() > 0.0;
}

void NavigationFilter::set_current_prior(const Eigen::Vector2d& mean,
                                         const Eigen::Matrix2d& covariance) {
  require_finite("filter.current_prior.x", mean.x());
  require_finite("filter.current_prior.y", mean.y());
  if (!is_covariance(covariance)) {
    throw InputError("filter.current_prior.covariance", "must be symmetric positive definite");
  }
  current_prior_ = mean;
  current_prior_covariance_ = covariance;
  has_current_prior_ = true;
}

void NavigationFilter::initialise(const Fix& fix) {
  state_ << fix.x, fix.y, 0.0, 0.0;
  const double qc = settings_.initial_current_sigma * settings_.initial_current_sigma;
  covariance_.setZero();
  covariance_.diagonal() << fix_variance_, fix_variance_, qc, qc;
  if (has_current_prior_) {
    state_.tail<2>() = current_prior_;
    covariance_.bottomRightCorner<2, 2>() = current_prior_covariance_;
    has_current_prior_ = false;
  }
  initialised_ = true;
  consecutive_rejections_ = 0;
}

FixOutcome NavigationFilter::update(const Fix& fix) {
  require_finite("fix.x", fix.x);
  require_finite("fix.y", fix.y);
  if (!initialised_) {
    initialise(fix);
    ++accepted_;
    return FixOutcome::kInitialised;
  }
  const Eigen::Vector2d innovation(fix.x - state_(0), fix.y - state_(1));
  const Eigen::Matrix2d S =
      covariance_.topLeftCorner<2, 2>() + fix_variance_ * Eigen::Matrix2d::Identity();
  // The squared Mahalanobis distance of the innovation.
  const double distance2 = innovation.dot(S.ldlt().solve(innovation));
  if (distance2 > settings_.gate) {
    if (++consecutive_rejections_ <= settings_.max_consecutive_rejections) {
      ++rejected_;
      return FixOutcome::kRejected;
    }
    initialise(fix);
    ++accepted_;
    return FixOutcome::kReinitialised;
  }
  consecutive_rejections_ = 0;
  // K = P H' S^-1 with H = [I 0]: the first two columns of P.
  const Eigen::Matrix<double, 4, 2> PHt = covariance_.leftCols<2>();
  const Eigen::Matrix<double, 4, 2> K = PHt * S.inverse();
  state_ += K * innovation;
  // Joseph form keeps P symmetric positive definite over thousands of updates.
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Eigen::Matrix4d I_KH = Eigen::Matrix4d::Identity() - K * H;
  covariance_ = I_KH * covariance_ * I_KH.transpose() + fix_variance_ * K * K.transpose();
  ++accepted_;
  return FixOutcome::kAccepted;
}

}  // namespace mpcg::navigation
