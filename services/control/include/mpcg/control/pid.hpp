// A discrete PID controller with output saturation and anti-windup.
#pragma once

namespace mpcg::control {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double output_min = -1e300;  ///< saturation of the output
  double output_max = 1e300;
};

/// Throws mpcg::InputError naming the field (kp, ki, kd, output_min/max).
void validate(const PidGains& gains);

/// u = kp e + ki int(e) + kd e' + feedforward, saturated to [min, max].
/// The integrator is frozen while the output is saturated and the error
/// would drive it further into saturation (conditional integration).
/// The derivative acts on the measurement when one is given (no kick on
/// set-point steps), otherwise on the error.
///
/// Discretisation: the integral is backward Euler (int += e dt, this call's
/// error included); the derivative on the error is the backward difference
/// (e - e_prev) / dt, and zero on the first call after construction/reset().
class Pid {
 public:
  explicit Pid(PidGains gains);

  /// error = reference - measurement. `measurement_rate` is d(measurement)/dt
  /// if known (then D = -kd * measurement_rate). Throws mpcg::InputError
  /// ("error", "dt", "feedforward", "measurement_rate") for a non-finite value
  /// or dt <= 0, leaving the controller state unchanged.
  double update(double error, double dt, double feedforward = 0.0,
                const double* measurement_rate = nullptr);
  void reset();
  const PidGains& gains() const { return gains_; }
  /// The integral of the error (not multiplied by ki), for tests and logs.
  double integral() const { return integral_; }

 private:
  PidGains gains_;
  double integral_ = 0.0;
  double previous_error_ = 0.0;
  bool has_previous_ = false;
};

}  // namespace mpcg::control
