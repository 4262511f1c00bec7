#include "mpcg/control/pid.hpp"

#include <algorithm>
#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::control {

void validate(const PidGains& gains) {
  require_non_negative("kp", gains.kp);
  require_non_negative("ki", gains.ki);
  require_non_negative("kd", gains.kd);
  // Infinite limits are allowed (no saturation); NaN never is.
  if (std::isnan(gains.output_min)) throw InputError("output_min", "must not be NaN");
  if (std::isnan(gains.output_max)) throw InputError("output_max", "must not be NaN");
  if (!(gains.output_min < gains.output_max)) {
    throw InputError("output_max", "must be greater than output_min");
  }
}

Pid::Pid(PidGains gains) : gains_(gains) {
  validate(gains_);
}

double Pid::update(double error, double dt, double feedforward, const double* measurement_rate) {
  // Check everything before touching the state: a rejected call changes nothing.
  require_finite("error", error);
  require_positive("dt", dt);
  require_finite("feedforward", feedforward);
  if (measurement_rate != nullptr) require_finite("measurement_rate", *measurement_rate);

  const double p = gains_.kp * error;
  double d = 0.0;
  if (measurement_rate != nullptr) {
    d = -gains_.kd * *measurement_rate;  // d(error)/dt = -d(measurement)/dt for a fixed reference
  } else if (has_previous_) {
    d = gains_.kd * (error - previous_error_) / dt;
  }
  previous_error_ = error;
  has_previous_ = true;

  // Conditional integration: take the step (backward Euler, includes this
  // error) unless the output would then sit in saturation with the error
  // pushing further into it. Skipped when ki == 0 so the state stays bounded.
  if (gains_.ki > 0.0) {
    const double candidate = integral_ + error * dt;
    const double unsaturated = p + gains_.ki * candidate + d + feedforward;
    const bool winds_up = (unsaturated > gains_.output_max && error > 0.0) ||
                          (unsaturated < gains_.output_min && error < 0.0);
    if (!winds_up) integral_ = candidate;
  }
  const double output = p + gains_.ki * integral_ + d + feedforward;
  return std::clamp(output, gains_.output_min, gains_.output_max);
}

void Pid::reset() {
  integral_ = 0.0;
  previous_error_ = 0.0;
  has_previous_ = false;
}

}  // namespace mpcg::control
