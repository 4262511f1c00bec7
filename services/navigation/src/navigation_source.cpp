#include "mpcg/navigation/navigation_source.hpp"

#include <algorithm>
#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::navigation {

namespace {

// splitmix64's increment: decorrelates the noise stream from the sensor's
// stream of the same seed.
constexpr std::uint64_t kNoiseStream = 0x9E3779B97F4A7C15ULL;

bool any_noise(const NavigationSettings& s) {
  return s.position_sigma > 0.0 || s.heading_sigma > 0.0 || s.yaw_rate_sigma > 0.0 ||
         s.surge_sigma > 0.0;
}

}  // namespace

void validate(const NavigationSettings& s) {
  validate(s.filter);
  require_non_negative("position-noise", s.position_sigma);
  require_non_negative("heading-noise-deg", s.heading_sigma);
  require_non_negative("yaw-rate-noise-deg", s.yaw_rate_sigma);
  require_non_negative("surge-noise", s.surge_sigma);
}

NavigationSource::NavigationSource(const NavigationSettings& settings)
    : settings_(settings), noise_(settings.seed ^ kNoiseStream) {
  if (settings_.sensor == SensorKind::kIdeal) return;
  const SensorModel model = sensor_model(settings_.sensor);
  sensor_.emplace(model, settings_.seed);
  filter_.emplace(settings_.filter, model.sigma);
}

Measurement NavigationSource::observe(double t, const vehicle::VehicleState& truth) {
  Measurement out{truth, {}};
  if (sensor_) {
    if (const std::optional<Fix> fix = sensor_->sample(t, truth.x, truth.y)) {
      out.fix.outcome = fuse(*fix);
      out.fix.x = fix->x;
      out.fix.y = fix->y;
    }
    out.state.x = filter_->x();
    out.state.y = filter_->y();
  }
  add_noise(out.state);
  if (sensor_ || settings_.position_sigma > 0.0) {
    const double error = std::hypot(out.state.x - truth.x, out.state.y - truth.y);
    stats_.max_error = std::max(stats_.max_error, error);
    squared_error_ += error * error;
    ++samples_;
  }
  return out;
}

void NavigationSource::add_noise(vehicle::VehicleState& state) {
  if (!any_noise(settings_)) return;
  // Five draws in a fixed order whatever is switched on, so one sigma
  // does not shift the others' noise.
  const double nx = noise_.normal(), ny = noise_.normal();
  const double npsi = noise_.normal(), nr = noise_.normal(), nu = noise_.normal();
  state.x += settings_.position_sigma * nx;
  state.y += settings_.position_sigma * ny;
  state.psi += settings_.heading_sigma * npsi;
  state.r += settings_.yaw_rate_sigma * nr;
  state.u += settings_.surge_sigma * nu;
}

void NavigationSource::propagate(double dt, const vehicle::VehicleState& before,
                                 const vehicle::VehicleState& after) {
  if (!filter_) return;
  const Eigen::Vector2d v = mean_water_velocity(before.u, before.psi, after.u, after.psi);
  filter_->predict(dt, v.x(), v.y());
}

NavigationStatistics NavigationSource::statistics() const {
  NavigationStatistics stats = stats_;
  if (samples_ > 0) stats.rms_error = std::sqrt(squared_error_ / samples_);
  return stats;
}

int NavigationSource::fuse(const Fix& fix) {
  const FixOutcome outcome = filter_->update(fix);
  const bool rejected = outcome == FixOutcome::kRejected;
  ++stats_.fixes;
  stats_.rejected += rejected ? 1 : 0;
  stats_.outliers += fix.outlier ? 1 : 0;
  stats_.outliers_rejected += fix.outlier && rejected ? 1 : 0;
  if (rejected) return 2;
  return outcome == FixOutcome::kAccepted ? 1 : 3;
}

}  // namespace mpcg::navigation
