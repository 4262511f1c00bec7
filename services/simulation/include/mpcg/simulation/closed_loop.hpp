// The in-process closed loop: guidance -> low-level control -> vehicle, one
// guidance sample every Ts, the vehicle integrated with RK4 in between. The
// same components run as separate DDS processes in the product.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/guidance/guidance_law.hpp"
#include "mpcg/indices/indices.hpp"
#include "mpcg/navigation/navigation_source.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace mpcg::simulation {

/// The guidance's current estimate after one sample (log.csv's nu_*_hat,
/// nu_*_sigma, nu_valid and nu_samples columns).
struct EstimateColumns {
  double nu_x = 0.0, nu_y = 0.0;        ///< m/s, earth frame
  double sigma_x = 0.0, sigma_y = 0.0;  ///< m/s
  bool valid = false;
  int samples = 0;  ///< fixes fused since the estimator last reset
};

/// One row of the run log, SI units (m, s, rad, rad/s).
struct LogRow {
  double t = 0.0;
  double x = 0.0, y = 0.0, psi = 0.0;
  double u = 0.0;      ///< surge speed through the water
  double r = 0.0;      ///< actual yaw rate
  double r_ref = 0.0;  ///< commanded yaw rate
  double s = 0.0, d = 0.0, beta = 0.0, d_int = 0.0;
  int line = 0;
  double solve_ms = 0.0;
  std::string solver_status;
  std::string reference_source;
  int iterations = 0;
  // The columns after iterations: s, d and beta above are the true position's
  // on the active line; guidance saw the navigation estimate below.
  double psi_ref = 0.0;             ///< heading reference (heading laws), else 0
  double x_nav = 0.0, y_nav = 0.0;  ///< the position guidance was given
  int fix = 0;  ///< 0 no fix, 1 accepted, 2 rejected by the gate, 3 (re)initialised
  double fix_x = 0.0, fix_y = 0.0;  ///< the raw fix (NaN in log.csv when there was none)
  /// Only while the guidance estimates the current: a log without any keeps
  /// today's columns, byte for byte.
  std::optional<EstimateColumns> estimate;
  /// A recorder's marks (column `note`, docs/reliability.md): "" for a
  /// plain row, else '+'-joined seq_gap, seq_back, repeated, time_back,
  /// no_guidance. Simulated rows have none.
  std::string note;
};

struct SolverStatistics {
  double median_ms = 0.0;
  double p95_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  int failures = 0;  ///< samples whose solve did not succeed
  int samples = 0;
  double mean_iterations = 0.0;
};

struct LegResult {
  int line = 0;
  indices::EpisodeIndices indices;
};

struct RunResult {
  std::vector<LogRow> log;
  std::vector<LegResult> legs;  ///< one per line visited, in order
  SolverStatistics solver;
  double max_abs_r_ref = 0.0;  ///< rad/s
  bool mission_complete = false;
  double wall_s = 0.0;  ///< wall time of the run
  navigation::NavigationStatistics navigation;
};

/// A law's current estimate as log columns (empty without one).
std::optional<EstimateColumns> estimate_columns(
    const std::optional<navigation::CurrentEstimate>& estimate);

/// The guidance law the scenario asks for, on its mission path.
std::unique_ptr<guidance::GuidanceLaw> make_guidance(const scenarios::Scenario& scenario);

/// Runs the scenario to its duration (or mission end). Throws
/// mpcg::InputError for an invalid scenario.
RunResult run_closed_loop(const scenarios::Scenario& scenario);

/// Splits a log into episodes by line and computes each one's indices.
std::vector<LegResult> evaluate_legs(const std::vector<LogRow>& log,
                                     const indices::IndexOptions& options);

/// How many of the mission's lines the vehicle finished: every line it
/// switched away from, and the last one if the mission is complete.
int lines_completed(const RunResult& result);

/// The nearest-rank percentile of ascending `sorted` values (0 if empty).
double percentile(const std::vector<double>& sorted, double fraction);

/// Solve-time statistics of a log (percentiles by nearest rank).
SolverStatistics solver_statistics(const std::vector<LogRow>& log);

}  // namespace mpcg::simulation
