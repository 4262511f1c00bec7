// The in-process closed loop: guidance -> low-level control -> vehicle, one
// guidance sample every Ts, the vehicle integrated with RK4 in between. The
// same components run as separate DDS processes in the product.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mpcg/guidance/guidance_law.hpp"
#include "mpcg/indices/indices.hpp"
#include "mpcg/simulation/scenario.hpp"

namespace mpcg::simulation {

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
};

/// The guidance law a scenario asks for (the MPC, for now).
std::unique_ptr<guidance::GuidanceLaw> make_guidance(const Scenario& scenario);

/// Runs the scenario to its duration (or mission end). Throws
/// mpcg::InputError for an invalid scenario.
RunResult run_closed_loop(const Scenario& scenario);

/// Splits a log into episodes by line and computes each one's indices.
std::vector<LegResult> evaluate_legs(const std::vector<LogRow>& log,
                                     const indices::IndexOptions& options);

/// The nearest-rank percentile of ascending `sorted` values (0 if empty).
double percentile(const std::vector<double>& sorted, double fraction);

/// Solve-time statistics of a log (percentiles by nearest rank).
SolverStatistics solver_statistics(const std::vector<LogRow>& log);

}  // namespace mpcg::simulation
