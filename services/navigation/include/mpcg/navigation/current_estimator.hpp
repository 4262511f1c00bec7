// The water current from position fixes and dead reckoning: what the
// vehicle made good over the ground minus what the speed log and compass say
// it made through the water. For the MPC's prediction model (the current
// across and along the path) and for the operators' display; plain C++, no
// DDS, no I/O.
#pragma once

#include <Eigen/Dense>
#include <optional>

#include "mpcg/navigation/navigation_filter.hpp"

namespace mpcg::navigation {

/// The Kalman filter's tuning for the current: as FilterSettings, but with
/// no prior on the current beyond "a few knots" and a current that may turn
/// within minutes (a tidal stream at a headland, the lee of a pier).
FilterSettings current_filter_defaults();

struct CurrentEstimatorSettings {
  /// The filter (process noise, prior, gate, recovery); fields named
  /// "current-estimator-position-noise", "current-estimator-gate", ...
  FilterSettings filter = current_filter_defaults();
  /// Standard deviation of a position fix per axis, m (GPS: 0.3).
  double fix_sigma = 0.3;
  /// A sample more than this after the previous one resets the estimate
  /// (dead reckoning over the gap is not trusted), s.
  double max_gap = 10.0;
  /// Valid once this many fixes have been fused since the last reset ...
  int min_samples = 30;
  /// ... and the larger principal standard deviation of the current is
  /// below this, m/s.
  double valid_sigma = 0.03;
};

/// Throws mpcg::InputError naming the field ("current-estimator-fix-sigma",
/// ...): positive and within physical ranges (fix sigma <= 100 m, current
/// prior sigma <= 5 m/s, max_gap <= 3600 s, valid_sigma <= the prior).
void validate(const CurrentEstimatorSettings& settings);

/// One navigation sample: a position fix with the speed log and compass.
struct NavigationSample {
  double t = 0.0;    ///< s
  double x = 0.0;    ///< m, earth frame
  double y = 0.0;    ///< m
  double psi = 0.0;  ///< rad, counter-clockwise from x
  double u = 0.0;    ///< m/s, surge through the water
};

struct CurrentEstimate {
  double nu_x = 0.0;  ///< m/s, earth frame
  double nu_y = 0.0;  ///< m/s
  /// Covariance of (nu_x, nu_y), (m/s)^2; zero before the first sample.
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  double sigma_x = 0.0;  ///< m/s, sqrt of the diagonal
  double sigma_y = 0.0;  ///< m/s
  /// Enough samples since the last reset and the covariance small enough
  /// (CurrentEstimatorSettings::min_samples, valid_sigma).
  bool valid = false;
  int samples = 0;       ///< fixes fused since the last reset
  int accepted = 0;      ///< all fixes fused (first ones after resets included)
  int rejected = 0;      ///< fixes thrown out by the innovation gate
  int out_of_order = 0;  ///< samples skipped: time not after the previous one
  int resets = 0;        ///< gaps > max_gap and re-initialisations of the filter
};

/// Estimates a slowly varying current (nu_x, nu_y) (a random walk) with a
/// NavigationFilter on (x, y, nu_x, nu_y):
///   x' = u cos(psi) + nu_x,  y' = u sin(psi) + nu_y.
/// Each sample predicts from the previous one with the trapezoid of
/// (u cos psi, u sin psi) over the interval, then gates and fuses the fix.
/// A sample not after the previous one is skipped (counted out_of_order); a
/// gap longer than max_gap, or max_consecutive_rejections gated fixes in a
/// row, starts again from the sample's fix with the prior on the current
/// (counted in resets, valid false until it has converged again).
class CurrentEstimator {
 public:
  /// Throws mpcg::InputError if `settings` is invalid (validate).
  explicit CurrentEstimator(const CurrentEstimatorSettings& settings);

  /// Fuse one sample. Throws mpcg::InputError naming the non-finite field
  /// ("sample.t", "sample.x", "sample.y", "sample.psi", "sample.u"); the
  /// estimator is then unchanged.
  const CurrentEstimate& update(const NavigationSample& sample);

  const CurrentEstimate& estimate() const { return estimate_; }
  const CurrentEstimatorSettings& settings() const { return settings_; }

  /// Go on from `earlier`, another estimator's estimate at time `t` (s, the
  /// samples' clock): a restarted guidance_server and its predecessor's. The
  /// first sample then starts the filter from that current, its covariance
  /// grown by the random walk over the time between, and keeps its count of
  /// fused fixes, so a converged estimate stays valid. Not used if that
  /// first sample is more than max_gap after `t` (as a gap resets), not
  /// after it at all, or if `earlier` has fused no fix. Call before update().
  void resume(const CurrentEstimate& earlier, double t);

 private:
  void refresh();
  /// Applies resume_ to the first sample (true if it was used).
  bool apply_resume(double t);

  CurrentEstimatorSettings settings_;
  NavigationFilter filter_;
  std::optional<NavigationSample> last_;
  CurrentEstimate estimate_;
  struct Resume {
    CurrentEstimate earlier;
    double t = 0.0;
  };
  std::optional<Resume> resume_;
};

}  // namespace mpcg::navigation
