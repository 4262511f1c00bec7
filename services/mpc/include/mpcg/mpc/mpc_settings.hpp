// Parameters of the line-following MPC (paper eqs. (1)-(3), (7)-(9)).
#pragma once

#include <map>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/range.hpp"

namespace mpcg::mpc {

/// The prediction model's cross-track dynamics.
enum class PredictionModel {
  kLinear,  ///< d' = U beta + nu_hat           (paper eq. 1, linearised)
  kSin,     ///< d' = U sin(beta) + nu_hat      (paper eq. 1, full)
};

/// How Nsteps splits the horizon (docs/scenarios.md).
enum class HorizonMode {
  /// ACADO's OCP(0, Tp, Nsteps): Nsteps equal control intervals of Tp / Nsteps.
  kAcado,
  /// The paper's other reading, Tc = Nsteps * Ts: Nsteps control intervals of
  /// Ts, the last control held over the rest of the horizon.
  kControlHorizon,
};

/// Radau IIA points per collocation element that the transcription supports.
inline constexpr int kMinCollocationDegree = static_cast<int>(ranges::kCollocationDegree.low);
inline constexpr int kMaxCollocationDegree = static_cast<int>(ranges::kCollocationDegree.high);

struct IpoptSettings {
  double tol = 1e-6;             ///< Ipopt "tol"
  double acceptable_tol = 1e-4;  ///< Ipopt "acceptable_tol"
  int max_iter = 100;            ///< Ipopt "max_iter"
  /// s of wall time one solve may take before it is stopped and counted as
  /// over budget. Enforced in Ipopt's intermediate callback, not with Ipopt's
  /// max_cpu_time: Ipopt 3.11 counts that from the application's first solve,
  /// so with ReOptimizeTNLP every later solve would be "over time".
  double max_solve_time = 0.1;
  bool warm_start = true;  ///< start from the shifted previous solution
  int print_level = 0;
  /// Further Ipopt options by name, passed as they are (numbers as text);
  /// they override the ones above.
  std::map<std::string, std::string> extra;
};

struct MpcSettings {
  double Tp = 30.0;  ///< s, prediction horizon
  int Nsteps = 10;   ///< control intervals
  HorizonMode horizon_mode = HorizonMode::kAcado;
  double Ts =
      0.125;  ///< s, sampling time (used by the control-horizon mode and the warm-start shift)
  PredictionModel model = PredictionModel::kLinear;
  bool use_dint = true;  ///< include the integral state d_int (eq. 3)
  double Kd = 1.0;
  double Kbeta = 0.001;
  double Kdint = 0.01;
  double U = 0.5;                   ///< m/s, surge speed through the water
  double r_max = deg_to_rad(20.0);  ///< rad/s, |r| <= r_max (eq. 9)
  double beta_bound = kPi;          ///< rad, |beta| <= beta_bound (eq. 8)
  double nu_hat = 0.0;              ///< m/s, current estimate across the line
  /// m, anti-windup of d_int: the guidance integrates d only while |d| is
  /// below this (0: always, the paper's eq. 3). Far from the line the linear
  /// model's d' = U beta is wrong and d_int would wind up (docs/mpc.md).
  double d_int_zone = 0.0;
  /// Predict along a path of lines and arcs (Serret-Frenet errors, the
  /// curvature ahead from MpcSolver::solve's PathPreview; docs/mpc.md). Off:
  /// the paper's straight-line model, bit-identical to before the option.
  bool path_model = false;
  int collocation_degree = 3;     ///< Radau IIA points per element, 1..5
  int elements_per_interval = 1;  ///< collocation elements per control interval
  IpoptSettings ipopt;
};

/// The settings for simulated time (mpcg simulate, lock-step runs). The
/// per-solve wall-time budget is 2 s instead of the real-time 0.1 s: a
/// simulated run must give the same trajectory however loaded the machine is
/// (parallel tuning, CI), and its solve-time statistics still show what real
/// time would have cost.
MpcSettings simulated_time_settings();

/// Most collocation points (Nsteps * elements_per_interval *
/// collocation_degree) validate() accepts: the NLP's size, and so the work of
/// one Ipopt iteration, is bounded by it (the control-horizon tail at most
/// doubles it). Each of the three is within its range (mpcg::ranges) and
/// their product within this, so no configuration message can make guidance
/// allocate gigabytes or spend seconds per iteration. The paper's OCP has 30.
inline constexpr int kMaxCollocationPoints = 2000;

/// Throws mpcg::InputError naming the first bad field ("Tp: must be in
/// [0.1, 300] s, got 1e+300"): every number outside its physical range
/// (mpcg::ranges: Tp, Nsteps, Ts, the weights, U, r_max, beta_bound, nu_hat,
/// d_int_zone, degree, elements, the Ipopt tolerances, iterations and
/// wall-time budget), all weights zero, or more than kMaxCollocationPoints.
/// Within these one solve is bounded in work and wall time (docs/reliability.md).
void validate(const MpcSettings& settings);

const char* to_string(PredictionModel model);
const char* to_string(HorizonMode mode);
/// Parse "linear"/"sin" and "acado"/"control-horizon"; throw InputError(field).
PredictionModel parse_model(const std::string& text, const std::string& field = "model");
HorizonMode parse_horizon_mode(const std::string& text, const std::string& field = "horizon-mode");

}  // namespace mpcg::mpc
