// mpcg simulate: one in-process closed-loop run, its indices and its log.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "plot_command.hpp"

namespace mpcg::cli {

namespace {

void print_value(const char* name, const std::optional<double>& value, const char* unit) {
  if (value) {
    std::printf("  %-9s %10.4f %s\n", name, *value, unit);
  } else {
    std::printf("  %-9s %10s %s\n", name, "n/a", unit);
  }
}

void print_report(const scenarios::Scenario& scenario, const simulation::RunResult& result,
                  const std::filesystem::path& out) {
  std::printf(
      "mpcg simulate: %s model, Tp = %g s, Nsteps = %d (%s), Kd = %g, Kbeta = %g, Kdint = %g%s\n",
      mpc::to_string(scenario.mpc.model), scenario.mpc.Tp, scenario.mpc.Nsteps,
      mpc::to_string(scenario.mpc.horizon_mode), scenario.mpc.Kd, scenario.mpc.Kbeta,
      scenario.mpc.Kdint, scenario.mpc.use_dint ? "" : ", no d_int");
  std::printf(
      "  d0 = %g m, beta0 = %g rad, U = %g m/s, current = (%g, %g) m/s, |r| <= %g deg/s, %g s\n",
      scenario.d0, scenario.beta0, scenario.U, scenario.current.x, scenario.current.y,
      rad_to_deg(scenario.r_max), scenario.duration);
  for (const simulation::LegResult& leg : result.legs) {
    const indices::EpisodeIndices& e = leg.indices;
    std::printf("line %d: %s\n", leg.line,
                e.settled
                    ? "settled in the zone"
                    : (e.entered_zone ? "entered the zone, left it" : "did not reach the zone"));
    print_value("H_par", e.H_par, "m");
    print_value("H_perp", e.H_perp, "m");
    print_value("A1", e.A1, "m s");
    print_value("A2", e.A2, "m s");
    print_value("chi_mean", e.chi_mean, "m/s^2");
    print_value("chi_max", e.chi_max, "m/s^2");
    print_value("H2", e.H2, "m");
    print_value("A3_star", e.A3_star, "m");
    print_value("t_s", e.t_s, "s");
    print_value("dr_mean", e.dr_mean, "deg/s");
  }
  const simulation::SolverStatistics& s = result.solver;
  std::printf(
      "solver: median %.3f ms, p95 %.3f ms, p99 %.3f ms, max %.3f ms, %d failures in %d solves, "
      "%.2f iterations/solve\n",
      s.median_ms, s.p95_ms, s.p99_ms, s.max_ms, s.failures, s.samples, s.mean_iterations);
  std::printf("max |r_ref| = %.4f deg/s; run took %.3f s wall\n", rad_to_deg(result.max_abs_r_ref),
              result.wall_s);
  std::printf("wrote %s and %s\n", (out / "log.csv").c_str(), (out / "summary.json").c_str());
}

}  // namespace

CommandRunner add_simulate_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("simulate", "Run one in-process closed-loop simulation");
  auto options = std::make_shared<scenarios::ScenarioOptions>();
  auto out = std::make_shared<std::string>("runs/simulate");
  options->add_to(*command);
  command->add_option("--out", *out, "output directory for log.csv and summary.json")
      ->type_name("DIR");
  auto plot = std::make_shared<bool>(false);
  add_plot_flag(*command, *plot);
  return [command, options, out, plot]() {
    if (!command->parsed()) return -1;
    const scenarios::Scenario scenario = options->build();
    // Refused before the run, by its flag: a file, or a previous run's
    // results (a new run never leaves its files beside an older one's).
    simulation::prepare_run_directory(*out, "out");
    const simulation::RunResult result = simulation::run_closed_loop(scenario);
    simulation::write_run(*out, scenario, result);
    print_report(scenario, result, *out);
    plot_if_asked(*plot, std::filesystem::path(*out) / "log.csv");
    return 0;
  };
}

}  // namespace mpcg::cli
