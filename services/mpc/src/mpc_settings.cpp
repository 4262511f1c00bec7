#include "mpcg/mpc/mpc_settings.hpp"

#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::mpc {

MpcSettings simulated_time_settings() {
  MpcSettings settings;
  settings.ipopt.max_solve_time = 2.0;
  return settings;
}

void validate(const MpcSettings& s) {
  require_positive("Tp", s.Tp);
  require_at_most("Tp", s.Tp, kMaxHorizon, " s");
  if (s.Nsteps < 1) throw InputError("Nsteps", "must be >= 1, got " + std::to_string(s.Nsteps));
  if (s.Nsteps > kMaxIntervalElements) {
    throw InputError("Nsteps", "must be <= " + std::to_string(kMaxIntervalElements) + ", got " +
                                   std::to_string(s.Nsteps));
  }
  require_positive("Ts", s.Ts);
  require_non_negative("Kd", s.Kd);
  require_non_negative("Kbeta", s.Kbeta);
  require_non_negative("Kdint", s.Kdint);
  if (s.Kd + s.Kbeta + (s.use_dint ? s.Kdint : 0.0) <= 0.0) {
    throw InputError("Kd", "at least one cost weight must be > 0");
  }
  require_positive("U", s.U);
  require_positive("r_max", s.r_max);
  require_positive("beta_bound", s.beta_bound);
  require_finite("nu_hat", s.nu_hat);
  require_non_negative("d_int_zone", s.d_int_zone);
  if (s.collocation_degree < kMinCollocationDegree ||
      s.collocation_degree > kMaxCollocationDegree) {
    throw InputError("collocation_degree",
                     "must be in [1, 5], got " + std::to_string(s.collocation_degree));
  }
  if (s.elements_per_interval < 1) {
    throw InputError("elements_per_interval",
                     "must be >= 1, got " + std::to_string(s.elements_per_interval));
  }
  // Nsteps is within 1..kMaxIntervalElements here, so this does not overflow.
  if (s.elements_per_interval > kMaxIntervalElements / s.Nsteps) {
    throw InputError(
        "elements_per_interval",
        "Nsteps * elements_per_interval must be <= " + std::to_string(kMaxIntervalElements) +
            ", got " + std::to_string(s.Nsteps) + " * " + std::to_string(s.elements_per_interval));
  }
  require_positive("ipopt.tol", s.ipopt.tol);
  require_positive("ipopt.acceptable_tol", s.ipopt.acceptable_tol);
  if (s.ipopt.max_iter < 1) throw InputError("ipopt.max_iter", "must be >= 1");
  require_positive("ipopt.max_solve_time", s.ipopt.max_solve_time);
  // The budget becomes a steady_clock duration (integer nanoseconds), which
  // overflows beyond about 292 years; no solve may take an hour anyway.
  require_at_most("ipopt.max_solve_time", s.ipopt.max_solve_time, kMaxHorizon, " s");
}

const char* to_string(PredictionModel model) {
  return model == PredictionModel::kLinear ? "linear" : "sin";
}

const char* to_string(HorizonMode mode) {
  return mode == HorizonMode::kAcado ? "acado" : "control-horizon";
}

PredictionModel parse_model(const std::string& text, const std::string& field) {
  if (text == "linear") return PredictionModel::kLinear;
  if (text == "sin") return PredictionModel::kSin;
  throw InputError(field, "must be 'linear' or 'sin', got '" + text + "'");
}

HorizonMode parse_horizon_mode(const std::string& text, const std::string& field) {
  if (text == "acado") return HorizonMode::kAcado;
  if (text == "control-horizon") return HorizonMode::kControlHorizon;
  throw InputError(field, "must be 'acado' or 'control-horizon', got '" + text + "'");
}

}  // namespace mpcg::mpc
