#include "mpcg/mpc/mpc_settings.hpp"

#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/common/range.hpp"

namespace mpcg::mpc {

MpcSettings simulated_time_settings() {
  MpcSettings settings;
  settings.ipopt.max_solve_time = 2.0;
  return settings;
}

void validate(const MpcSettings& s) {
  require_in("Tp", s.Tp, ranges::kHorizon, "s");
  require_in("Nsteps", s.Nsteps, ranges::kIntervals);
  require_in("Ts", s.Ts, ranges::kSampleTime, "s");
  require_in("Kd", s.Kd, ranges::kWeight);
  require_in("Kbeta", s.Kbeta, ranges::kWeight);
  require_in("Kdint", s.Kdint, ranges::kWeight);
  if (s.Kd + s.Kbeta + (s.use_dint ? s.Kdint : 0.0) <= 0.0) {
    throw InputError("Kd", "at least one cost weight must be > 0");
  }
  require_in("U", s.U, ranges::kSurgeSpeed, "m/s");
  require_in("r_max", s.r_max, ranges::kYawRateBound, "rad/s");
  require_in("beta_bound", s.beta_bound, ranges::kHeadingErrorBound, "rad");
  require_in("nu_hat", s.nu_hat, ranges::kCurrentSpeed, "m/s");
  require_in("d_int_zone", s.d_int_zone, ranges::kDintZone, "m");
  require_in("collocation_degree", s.collocation_degree, ranges::kCollocationDegree);
  require_in("elements_per_interval", s.elements_per_interval, ranges::kElementsPerInterval);
  // Each factor is within its range here (at most 200 * 100 * 5): no overflow.
  const int points = s.Nsteps * s.elements_per_interval * s.collocation_degree;
  if (points > kMaxCollocationPoints) {
    throw InputError("elements_per_interval",
                     "Nsteps * elements_per_interval * collocation_degree must be <= " +
                         std::to_string(kMaxCollocationPoints) + " collocation points, got " +
                         std::to_string(s.Nsteps) + " * " +
                         std::to_string(s.elements_per_interval) + " * " +
                         std::to_string(s.collocation_degree) + " = " + std::to_string(points));
  }
  require_in("ipopt.tol", s.ipopt.tol, ranges::kTolerance);
  require_in("ipopt.acceptable_tol", s.ipopt.acceptable_tol, ranges::kTolerance);
  require_in("ipopt.max_iter", s.ipopt.max_iter, ranges::kIterations);
  require_in("ipopt.max_solve_time", s.ipopt.max_solve_time, ranges::kSolveTime, "s");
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
