// Physical ranges of numeric settings, and the one table of them.
//
// Every numeric setting mpcg takes (a flag, a YAML key, a GuidanceConfig or
// Mission field) is checked against a range from `ranges` below, so the
// command line, config files and the DDS topics refuse the same values with
// the same bound (docs/scenarios.md, "Ranges"). The scenario table
// (scenarios::scenario_settings) shows them in each key's help; mpc::validate,
// navigation::validate and the message checks apply them.
#pragma once

#include <string>

#include "mpcg/common/angles.hpp"

namespace mpcg {

/// low..high, both included unless `low_open` (then low < v). In SI units
/// and radians; a key given in degrees shows it converted (degrees()).
struct Range {
  double low;
  double high;
  bool low_open = false;
  /// "(0, 300]" or "[1, 200]".
  std::string text() const;
  /// A NaN is in no range.
  bool contains(double value) const;
  /// The same range in degrees (for a key given in degrees).
  Range degrees() const;
};

/// (low, high] and [low, high].
constexpr Range above(double low, double high) {
  return {low, high, true};
}
constexpr Range within(double low, double high) {
  return {low, high, false};
}

/// A number as a user would type it, for messages: "300", "0.001", "1e+06".
std::string format_number(double value);

/// Throws mpcg::InputError(field, "must be in (0, 300] s, got 1e+300")
/// unless `value` is in `range`; `unit` ("s", "m/s", "" for none) follows it.
void require_in(const std::string& field, double value, const Range& range,
                const std::string& unit = "");

/// The physical ranges, one per quantity: a marine vehicle's speeds, rates
/// and distances, a horizon one solve can cover, the solver's budget.
/// Outside them a value is a typo, a unit mistake or an attack, never a
/// setting someone needs; inside them no value can make a solve or a run
/// unbounded (docs/reliability.md).
namespace ranges {
// The MPC (mpc::MpcSettings).
inline constexpr Range kHorizon = within(0.1, 300.0);      ///< Tp, s
inline constexpr Range kIntervals = within(1, 200);        ///< Nsteps
inline constexpr Range kSampleTime = within(0.001, 10.0);  ///< Ts, s
inline constexpr Range kWeight = within(0.0, 1e6);         ///< Kd, Kbeta, Kdint
inline constexpr Range kSurgeSpeed = above(0.0, 10.0);     ///< U, Mission.surge_speed, m/s
/// r_max, rad/s: 90 deg/s, beyond the turn rate of any vehicle mpcg steers (a
/// guidance bound above the vehicle's is a reference its controller refuses,
/// or worse, one a third-party controller passes on).
inline constexpr Range kYawRateBound = above(0.0, kPi / 2);
inline constexpr Range kHeadingErrorBound = above(0.0, kPi);  ///< beta_bound, rad
inline constexpr Range kCurrentSpeed = within(-5.0, 5.0);     ///< nu_hat, current-x/y, m/s
inline constexpr Range kDintZone = within(0.0, 1000.0);       ///< d_int_zone, m
inline constexpr Range kCollocationDegree = within(1, 5);     ///< Radau IIA points per element
inline constexpr Range kElementsPerInterval = within(1, 100);
inline constexpr Range kTolerance = within(1e-12, 1.0);  ///< Ipopt tol, acceptable_tol
inline constexpr Range kIterations = within(1, 10000);   ///< Ipopt max_iter per solve
inline constexpr Range kSolveTime = above(0.0, 10.0);    ///< wall-time budget per solve, s
// The mission (Scenario, msg::Mission).
inline constexpr Range kSwitchDistance = within(0.0, 1000.0);  ///< m
inline constexpr Range kTurnRadius = within(0.0, 1000.0);      ///< m
inline constexpr Range kDuration = above(0.0, 86400.0);        ///< simulated time, s
/// Waypoints and positions, m from the earth-frame origin (checks::NavLimits).
inline constexpr Range kPosition = within(-1e6, 1e6);
inline constexpr Range kLegLength = above(0.0, 1e5);     ///< a lawnmower's legs, m
inline constexpr Range kLegSpacing = within(-1e5, 1e5);  ///< between them (sign: side), m
// The current estimator (navigation::CurrentEstimatorSettings).
inline constexpr Range kFixSigma = within(0.001, 100.0);    ///< m
inline constexpr Range kPositionNoise = above(0.0, 10.0);   ///< m/sqrt(s)
inline constexpr Range kCurrentNoise = above(0.0, 1.0);     ///< m/s/sqrt(s)
inline constexpr Range kCurrentSigma = above(0.0, 5.0);     ///< prior and valid sigma, m/s
inline constexpr Range kGate = above(0.0, 1000.0);          ///< sigma^2
inline constexpr Range kMaxRejections = within(1, 100000);  ///< in a row
inline constexpr Range kMaxGap = above(0.0, 3600.0);        ///< s
inline constexpr Range kMinSamples = within(2, 100000);
}  // namespace ranges

}  // namespace mpcg
