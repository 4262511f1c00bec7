#include "mpcg/navigation/current_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "mpcg/common/input_error.hpp"
#include "mpcg/common/range.hpp"

namespace mpcg::navigation {

namespace {

/// The fields are named as the scenario keys that set them
/// ("current-estimator-fix-sigma"), so an error names what the user typed.
constexpr const char* kPrefix = "current-estimator-";

/// "filter.initial_current_sigma" style names of the shared filter check,
/// in the keys' style: "current-estimator-initial-current-sigma".
std::string key_style(const std::string& field) {
  std::string key = field;
  std::replace(key.begin(), key.end(), '_', '-');
  std::replace(key.begin(), key.end(), '.', '-');
  return key;
}

const CurrentEstimatorSettings& validated(const CurrentEstimatorSettings& s) {
  validate(s);
  return s;
}

}  // namespace

FilterSettings current_filter_defaults() {
  FilterSettings s;
  s.current_noise = 0.005;        // m/s / sqrt(s): 0.04 m/s drift in a minute
  s.initial_current_sigma = 0.5;  // m/s: about a knot, no prior knowledge
  return s;
}

void validate(const CurrentEstimatorSettings& s) {
  const std::string p = kPrefix;
  // The ranges the scenario keys and GuidanceConfig share (mpcg::ranges), first: they say
  // more than the filter's own "must be > 0".
  require_in(p + "position-noise", s.filter.position_noise, ranges::kPositionNoise, "m/sqrt(s)");
  require_in(p + "current-noise", s.filter.current_noise, ranges::kCurrentNoise, "m/s/sqrt(s)");
  require_in(p + "initial-current-sigma", s.filter.initial_current_sigma, ranges::kCurrentSigma,
             "m/s");
  require_in(p + "gate", s.filter.gate, ranges::kGate, "sigma^2");
  require_in(p + "max-consecutive-rejections", s.filter.max_consecutive_rejections,
             ranges::kMaxRejections);
  // Below a millimetre the fix's variance underflows the filter's innovation.
  require_in(p + "fix-sigma", s.fix_sigma, ranges::kFixSigma, "m");
  require_in(p + "max-gap", s.max_gap, ranges::kMaxGap, "s");
  require_in(p + "min-samples", s.min_samples, ranges::kMinSamples);
  require_in(p + "valid-sigma", s.valid_sigma, ranges::kCurrentSigma, "m/s");
  try {
    validate(s.filter, "filter");
  } catch (const InputError& error) {
    throw InputError(key_style(p + error.field().substr(std::string("filter.").size())),
                     error.reason());
  }
  // Converging below the prior is what `valid` means.
  require_at_most(p + "valid-sigma", s.valid_sigma, s.filter.initial_current_sigma,
                  " m/s (current-estimator-initial-current-sigma)");
}

CurrentEstimator::CurrentEstimator(const CurrentEstimatorSettings& settings)
    : settings_(validated(settings)), filter_(settings_.filter, settings_.fix_sigma) {}

const CurrentEstimate& CurrentEstimator::update(const NavigationSample& sample) {
  require_finite("sample.t", sample.t);
  require_finite("sample.x", sample.x);
  require_finite("sample.y", sample.y);
  require_finite("sample.psi", sample.psi);
  require_finite("sample.u", sample.u);
  if (last_ && !(sample.t > last_->t)) {
    ++estimate_.out_of_order;  // skipped: the last good sample stays the reference
    return estimate_;
  }
  const bool resumed = !last_ && apply_resume(sample.t);
  if (last_ && sample.t - last_->t > settings_.max_gap) {
    filter_.reset();
    ++estimate_.resets;
  } else if (last_) {
    const Eigen::Vector2d v = mean_water_velocity(last_->u, last_->psi, sample.u, sample.psi);
    filter_.predict(sample.t - last_->t, v.x(), v.y());
  }
  last_ = sample;
  switch (filter_.update({sample.t, sample.x, sample.y, false})) {
    case FixOutcome::kRejected:
      ++estimate_.rejected;
      break;
    case FixOutcome::kReinitialised:
      ++estimate_.resets;
      [[fallthrough]];
    case FixOutcome::kInitialised:
      estimate_.samples = resumed ? resume_->earlier.samples : 0;
      [[fallthrough]];
    case FixOutcome::kAccepted:
      ++estimate_.samples;
      ++estimate_.accepted;
      break;
  }
  if (resumed) resume_.reset();
  refresh();
  return estimate_;
}

void CurrentEstimator::resume(const CurrentEstimate& earlier, double t) {
  require_finite("resume.t", t);
  require_finite("resume.nu_x", earlier.nu_x);
  require_finite("resume.nu_y", earlier.nu_y);
  if (!is_covariance(earlier.covariance)) {
    throw InputError("resume.covariance", "must be symmetric positive definite");
  }
  resume_ = Resume{earlier, t};
}

bool CurrentEstimator::apply_resume(double t) {
  if (!resume_) return false;
  const double gap = t - resume_->t;
  if (resume_->earlier.samples <= 0 || !(gap > 0.0) || gap > settings_.max_gap) {
    resume_.reset();
    return false;
  }
  const double q = settings_.filter.current_noise * settings_.filter.current_noise * gap;
  const Eigen::Matrix2d covariance = resume_->earlier.covariance + q * Eigen::Matrix2d::Identity();
  filter_.set_current_prior({resume_->earlier.nu_x, resume_->earlier.nu_y}, covariance);
  return true;
}

void CurrentEstimator::refresh() {
  CurrentEstimate& e = estimate_;
  e.nu_x = filter_.current_x();
  e.nu_y = filter_.current_y();
  e.covariance = filter_.covariance().bottomRightCorner<2, 2>();
  e.sigma_x = std::sqrt(e.covariance(0, 0));
  e.sigma_y = std::sqrt(e.covariance(1, 1));
  const double largest =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(e.covariance, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .maxCoeff();
  e.valid = e.samples >= settings_.min_samples &&
            std::sqrt(std::max(largest, 0.0)) <= settings_.valid_sigma;
}

}  // namespace mpcg::navigation
