// What the vehicle's own sensors report: the truth, or a position sensor's
// fixes through the navigation filter (NavigationSettings::sensor), plus, if
// asked for, white Gaussian noise on the position, heading, yaw rate and
// surge speed. One component for both paths: `mpcg simulate` feeds its
// guidance and low-level controller from it, vehicle_sim publishes it as
// NavState, so a lock-step run with the same seed sees the same numbers.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "mpcg/navigation/navigation_filter.hpp"
#include "mpcg/navigation/position_sensor.hpp"
#include "mpcg/navigation/random.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::navigation {

/// What the vehicle's sensors report (NavigationSource): the position from
/// the truth (ideal) or a sensor's fixes through the navigation filter; on
/// top, optional white Gaussian noise per sample (sigmas, default 0: off) on
/// position, heading, yaw rate and surge.
struct NavigationSettings {
  SensorKind sensor = SensorKind::kIdeal;
  std::uint64_t seed = 1;  ///< of the sensor noise: same seed, same run
  FilterSettings filter;
  double position_sigma = 0.0;  ///< m per axis
  double heading_sigma = 0.0;   ///< rad
  double yaw_rate_sigma = 0.0;  ///< rad/s
  double surge_sigma = 0.0;     ///< m/s
};

/// Throws mpcg::InputError naming the first bad field.
void validate(const NavigationSettings& settings);

/// What the position sensor and the navigation filter did over a run.
struct NavigationStatistics {
  int fixes = 0;
  int rejected = 0;           ///< by the innovation gate
  int outliers = 0;           ///< fixes the sensor displaced (ground truth)
  int outliers_rejected = 0;  ///< of those, how many the gate threw out
  double max_error = 0.0;     ///< m, largest |estimate - truth| guidance saw
  double rms_error = 0.0;     ///< m
};

/// The raw fix of one sample and what the filter made of it (LogRow::fix).
struct FixRecord {
  int outcome = 0;  ///< 0 no fix, 1 accepted, 2 rejected, 3 (re)initialised
  double x = std::numeric_limits<double>::quiet_NaN();
  double y = std::numeric_limits<double>::quiet_NaN();
};

/// One sample as measured.
struct Measurement {
  vehicle::VehicleState state;  ///< x, y, psi, u, r as the sensors give them
  FixRecord fix;
};

class NavigationSource {
 public:
  /// `settings` must be valid (validate).
  explicit NavigationSource(const NavigationSettings& settings);

  /// The measurement at sample time t of the true state. Call once per
  /// sample: each call draws the sample's noise.
  Measurement observe(double t, const vehicle::VehicleState& truth);

  /// Dead reckoning over one sample with the mean water-relative velocity
  /// from the speed log and the compass (taken as clean, as the filter's
  /// model assumes: the added heading and surge noise is on what is reported).
  void propagate(double dt, const vehicle::VehicleState& before,
                 const vehicle::VehicleState& after);

  NavigationStatistics statistics() const;

 private:
  int fuse(const Fix& fix);
  void add_noise(vehicle::VehicleState& state);

  NavigationSettings settings_;
  std::optional<PositionSensor> sensor_;
  std::optional<NavigationFilter> filter_;
  // A stream of its own, so switching the added noise on leaves the
  // sensor's fixes (and every existing gps/usbl run) as they were.
  Random noise_;
  NavigationStatistics stats_;
  double squared_error_ = 0.0;
  int samples_ = 0;
};

}  // namespace mpcg::navigation
