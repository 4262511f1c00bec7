// The navigation filter between the position sensor and guidance: dead
// reckoning from the speed log and compass between fixes, a Kalman update at
// each fix, and an innovation (Mahalanobis) gate that throws out outliers
// before guidance ever sees them.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "mpcg/navigation/position_sensor.hpp"

namespace mpcg::navigation {

struct FilterSettings {
  /// Random-walk density of the position beyond dead reckoning (sway,
  /// speed-log error), m / sqrt(s).
  double position_noise = 0.02;
  /// Random-walk density of the current (the dead-reckoning drift), m/s / sqrt(s).
  double current_noise = 0.002;
  /// Prior standard deviation of the current, m/s.
  double initial_current_sigma = 0.1;
  /// Gate on the squared Mahalanobis distance of the innovation: the chi^2
  /// quantile of 2 degrees of freedom at 0.999, so 1 good fix in 1000 is lost.
  double gate = 13.8155;
  /// After this many rejections in a row the filter re-initialises at the
  /// next fix: the estimate, not the sensor, is then the more likely culprit
  /// (e.g. it started from an outlier).
  int max_consecutive_rejections = 5;
};

/// Throws mpcg::InputError naming the field ("filter.gate", ...); `prefix`
/// names the owner's section (the current estimator renames the fields to
/// its keys, "current-estimator-gate").
void validate(const FilterSettings& settings, const std::string& prefix = "filter");

/// The mean water-relative velocity (earth frame) over an interval whose ends
/// have surge u0, u1 (m/s) and heading psi0, psi1 (rad): the trapezoid of
/// (u cos psi, u sin psi), what NavigationFilter::predict takes.
Eigen::Vector2d mean_water_velocity(double u0, double psi0, double u1, double psi1);

/// Whether `c` is a 2x2 covariance: finite, symmetric, positive definite.
bool is_covariance(const Eigen::Matrix2d& c);

enum class FixOutcome { kInitialised, kAccepted, kRejected, kReinitialised };

/// A 4-state Kalman filter on (x, y, c_x, c_y): position and the drift of dead
/// reckoning (the current, plus any speed-log bias), constant between fixes:
///   x' = u cos(psi) + c_x,  y' = u sin(psi) + c_y.
/// u and psi come from the speed log and the compass, taken as clean (their
/// errors are small next to a 0.1-0.3 m fix and are absorbed by the noise).
class NavigationFilter {
 public:
  /// `fix_sigma`: the sensor's standard deviation per axis, m (> 0).
  NavigationFilter(FilterSettings settings, double fix_sigma);

  /// Dead reckoning over dt with the mean water-relative velocity (vx, vy)
  /// of the interval. Does nothing before the first fix.
  void predict(double dt, double vx, double vy);
  /// Gate and, if it passes, fuse one fix.
  FixOutcome update(const Fix& fix);
  /// Forget the estimate: the next fix initialises again (the counters stay).
  void reset() { initialised_ = false; }
  /// The next initialisation (the first fix) starts the current from this
  /// mean and covariance instead of zero and the prior; once. For a
  /// restarted guidance_server going on from its predecessor's estimate.
  void set_current_prior(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance);

  bool initialised() const { return initialised_; }
  double x() const { return state_(0); }
  double y() const { return state_(1); }
  double current_x() const { return state_(2); }
  double current_y() const { return state_(3); }
  /// Covariance of (x, y, c_x, c_y); zero before the first fix.
  const Eigen::Matrix4d& covariance() const { return covariance_; }
  int accepted() const { return accepted_; }
  int rejected() const { return rejected_; }

 private:
  void initialise(const Fix& fix);

  FilterSettings settings_;
  double fix_variance_;
  Eigen::Vector4d state_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d covariance_ = Eigen::Matrix4d::Zero();
  bool initialised_ = false;
  bool has_current_prior_ = false;
  Eigen::Vector2d current_prior_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d current_prior_covariance_ = Eigen::Matrix2d::Zero();
  int consecutive_rejections_ = 0;
  int accepted_ = 0;
  int rejected_ = 0;
};

}  // namespace mpcg::navigation
