#include "mpcg/simulation/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "mpcg/guidance/make_guidance.hpp"
#include "mpcg/path/path_follower.hpp"

namespace mpcg::simulation {

namespace {

/// One log row. s, d and beta are the true position's on the line guidance
/// is following, so the indices grade where the vehicle was, not where its
/// navigation thought it was.
LogRow make_row(double t, const vehicle::VehicleState& state, const guidance::GuidanceOutput& out,
                const path::Segment& segment, path::Point seen, const navigation::FixRecord& fix) {
  LogRow row;
  row.t = t;
  row.x = state.x;
  row.y = state.y;
  row.psi = state.psi;
  row.u = state.u;
  row.r = state.r;
  row.r_ref = out.r_ref;
  const path::LineFrame truth = segment.frame({state.x, state.y}, state.psi);
  row.s = truth.s;
  row.d = truth.d;
  row.beta = truth.beta;
  row.d_int = out.d_int;
  row.line = static_cast<int>(out.line);
  row.solve_ms = out.solve_ms;
  // The text of log.csv: a law without a solver is "none", its reference the law's.
  row.solver_status = out.solver ? mpc::to_string(out.solver->status) : "none";
  row.reference_source = out.solver ? mpc::to_string(out.solver->source) : "law";
  row.iterations = out.iterations;
  row.psi_ref = out.kind == guidance::ReferenceKind::kHeading ? out.heading_ref : 0.0;
  row.x_nav = seen.x;
  row.y_nav = seen.y;
  row.fix = fix.outcome;
  row.fix_x = fix.x;
  row.fix_y = fix.y;
  return row;
}

}  // namespace

std::optional<EstimateColumns> estimate_columns(
    const std::optional<navigation::CurrentEstimate>& estimate) {
  if (!estimate) return std::nullopt;
  return EstimateColumns{estimate->nu_x,    estimate->nu_y,  estimate->sigma_x,
                         estimate->sigma_y, estimate->valid, estimate->samples};
}

std::unique_ptr<guidance::GuidanceLaw> make_guidance(const scenarios::Scenario& scenario) {
  guidance::LawSettings law;
  law.kind = scenario.guidance;
  law.mpc = scenarios::effective_mpc(scenario);
  law.lcf = scenario.lcf;
  law.ilos = scenario.ilos;
  if (scenario.current_estimation) law.current_estimator = scenario.current_estimator;
  path::PathFollower path(scenarios::mission_path(scenario), scenario.switch_distance);
  return guidance::make_guidance(law, std::move(path), scenario.U);
}

double percentile(const std::vector<double>& sorted, double fraction) {
  if (sorted.empty()) return 0.0;
  const auto rank =
      static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

int lines_completed(const RunResult& result) {
  if (result.log.empty()) return 0;
  return result.log.back().line + (result.mission_complete ? 1 : 0);
}

RunResult run_closed_loop(const scenarios::Scenario& scenario) {
  scenarios::validate(scenario);
  const auto wall_start = std::chrono::steady_clock::now();
  std::unique_ptr<guidance::GuidanceLaw> guidance = make_guidance(scenario);
  std::unique_ptr<vehicle::VehicleModel> vehicle = scenarios::make_vehicle(scenario);
  control::LowLevelController low_level(vehicle->actuation(), scenario.low_level,
                                        scenario.dynamics);
  vehicle::VehicleState state = scenarios::initial_state(scenario);
  const path::Path path = scenarios::mission_path(scenario);
  navigation::NavigationSource navigation(scenario.navigation);

  RunResult result;
  const auto samples = static_cast<long>(std::floor(scenario.duration / scenario.Ts + 1e-9));
  result.log.reserve(static_cast<std::size_t>(samples) + 1);
  for (long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) * scenario.Ts;  // no drift from repeated sums
    // Guidance and the low-level controller both act on what the sensors
    // report (the truth unless the scenario adds a sensor or noise).
    const navigation::Measurement seen = navigation.observe(t, state);
    const vehicle::VehicleState& m = seen.state;
    const guidance::GuidanceOutput out = guidance->step({t, m.x, m.y, m.psi, m.u, m.r});
    result.log.push_back(
        make_row(t, state, out, path.segments().at(out.line).geometry, {m.x, m.y}, seen.fix));
    result.log.back().estimate = estimate_columns(guidance->current_estimate());
    result.max_abs_r_ref = std::max(result.max_abs_r_ref, std::abs(out.r_ref));
    result.mission_complete = out.mission_complete;
    if (scenario.stop_when_complete && out.mission_complete) break;

    control::LowLevelReference reference;
    reference.surge_speed = out.surge_ref;
    reference.yaw_rate = out.r_ref;
    reference.heading = out.heading_ref;
    const control::YawMode mode = out.kind == guidance::ReferenceKind::kHeading
                                      ? control::YawMode::kHeading
                                      : control::YawMode::kYawRate;
    const vehicle::ActuatorCommand command = low_level.step(reference, mode, m, scenario.Ts);
    const vehicle::VehicleState before = state;
    state = vehicle->step(state, command, scenario.Ts, scenario.rk4_substeps);
    navigation.propagate(scenario.Ts, before, state);
  }
  result.navigation = navigation.statistics();
  result.legs = evaluate_legs(result.log, {scenario.epsilon, scenario.r_max});
  result.solver = solver_statistics(result.log);
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

std::vector<LegResult> evaluate_legs(const std::vector<LogRow>& log,
                                     const indices::IndexOptions& options) {
  std::vector<LegResult> legs;
  std::size_t begin = 0;
  while (begin < log.size()) {
    std::size_t end = begin;
    while (end < log.size() && log[end].line == log[begin].line) ++end;
    std::vector<indices::Sample> episode;
    for (std::size_t i = begin; i < end; ++i) {
      episode.push_back({log[i].t, log[i].s, log[i].d, log[i].r_ref, log[i].r});
    }
    if (episode.size() >= 2)
      legs.push_back({log[begin].line, indices::compute_indices(episode, options)});
    begin = end;
  }
  return legs;
}

SolverStatistics solver_statistics(const std::vector<LogRow>& log) {
  SolverStatistics stats;
  std::vector<double> times;
  double iterations = 0.0;
  for (const LogRow& row : log) {
    if (row.solver_status == "none") continue;  // a law without a solver
    times.push_back(row.solve_ms);
    iterations += row.iterations;
    if (row.solver_status != "solved" && row.solver_status != "acceptable") ++stats.failures;
  }
  stats.samples = static_cast<int>(times.size());
  if (times.empty()) return stats;
  std::sort(times.begin(), times.end());
  stats.median_ms = percentile(times, 0.50);
  stats.p95_ms = percentile(times, 0.95);
  stats.p99_ms = percentile(times, 0.99);
  stats.max_ms = times.back();
  stats.mean_iterations = iterations / static_cast<double>(times.size());
  return stats;
}

}  // namespace mpcg::simulation
