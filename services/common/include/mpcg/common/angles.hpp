// Angle conventions shared by every component.
//
// Headings are in radians, measured counter-clockwise from the earth x axis
// (the frame of the paper's eqs. (4)-(6)); a positive yaw rate turns to port.
#pragma once

#include <cmath>

namespace mpcg {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

/// Wraps an angle into (-pi, pi].
///
/// The half-open side matters for the heading error beta: a vehicle pointing
/// exactly backwards along the line gets beta = +pi, never -pi, so the
/// bounded MPC (-pi <= beta <= pi) can only reduce beta, i.e. turn to
/// starboard (r < 0). `tie_tolerance` absorbs rounding: anything within it of
/// -pi is reported as +pi, so 3*pi/2 - pi/2 computed in floating point still
/// lands on +pi.
inline double wrap_to_pi(double angle, double tie_tolerance = 1e-9) {
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [-pi, pi]
  if (wrapped <= -kPi + tie_tolerance) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace mpcg
