// mpcg bench: closed-loop per-sample solve times over a Tp x Nsteps grid
// (the paper's Fig. 2d), for both prediction models.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "commands.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/closed_loop.hpp"

namespace mpcg::cli {

namespace {

struct BenchOptions {
  std::vector<double> tp_values{1, 5, 10, 20, 30, 60};
  std::vector<int> nsteps_values{1, 5, 10, 15, 20};
  std::vector<std::string> models{"linear", "sin"};
  int repeat = 10;
  std::string json_file;
};

nlohmann::json distribution(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  return {{"samples", times.size()},
          {"min_ms", times.front()},
          {"p05_ms", simulation::percentile(times, 0.05)},
          {"p25_ms", simulation::percentile(times, 0.25)},
          {"median_ms", simulation::percentile(times, 0.50)},
          {"p75_ms", simulation::percentile(times, 0.75)},
          {"p95_ms", simulation::percentile(times, 0.95)},
          {"p99_ms", simulation::percentile(times, 0.99)},
          {"max_ms", times.back()}};
}

// All solve times of `repeat` closed-loop runs of one cell.
nlohmann::json bench_cell(scenarios::Scenario scenario, int repeat, int& failures) {
  std::vector<double> times;
  failures = 0;
  for (int r = 0; r < repeat; ++r) {
    const simulation::RunResult run = simulation::run_closed_loop(scenario);
    for (const simulation::LogRow& row : run.log) times.push_back(row.solve_ms);
    failures += run.solver.failures;
  }
  nlohmann::json cell = distribution(times);
  cell["failures"] = failures;
  return cell;
}

scenarios::Scenario cell_scenario(const scenarios::Scenario& base, const std::string& model,
                                  double tp, int nsteps) {
  scenarios::Scenario scenario = base;
  scenario.mpc.model = mpc::parse_model(model, "models");
  scenario.mpc.Tp = tp;
  scenario.mpc.Nsteps = nsteps;
  return scenario;
}

/// Every cell checked before the first run, so a bad grid value stops the
/// bench at once, named by its flag (--Tp-list, --Nsteps-list).
void check_grid(const BenchOptions& options, const scenarios::Scenario& base) {
  if (options.repeat < 1) throw InputError("repeat", "must be >= 1");
  for (const std::string& model : options.models) {
    for (double tp : options.tp_values) {
      for (int nsteps : options.nsteps_values) {
        try {
          scenarios::validate(cell_scenario(base, model, tp, nsteps));
        } catch (const InputError& error) {
          const std::string field = error.field() == "Tp"       ? "Tp-list"
                                    : error.field() == "Nsteps" ? "Nsteps-list"
                                                                : error.field();
          throw InputError(field, error.reason());
        }
      }
    }
  }
}

int run_bench(const BenchOptions& options, const scenarios::Scenario& base) {
  check_grid(options, base);
  nlohmann::json cells = nlohmann::json::array();
  std::printf("%-7s %6s %7s %10s %10s %10s %9s\n", "model", "Tp[s]", "Nsteps", "median[ms]",
              "p95[ms]", "max[ms]", "failures");
  for (const std::string& model : options.models) {
    for (double tp : options.tp_values) {
      for (int nsteps : options.nsteps_values) {
        const scenarios::Scenario scenario = cell_scenario(base, model, tp, nsteps);
        int failures = 0;
        nlohmann::json cell = bench_cell(scenario, options.repeat, failures);
        cell["model"] = model;
        cell["Tp"] = tp;
        cell["Nsteps"] = nsteps;
        std::printf("%-7s %6g %7d %10.3f %10.3f %10.3f %9d\n", model.c_str(), tp, nsteps,
                    cell["median_ms"].get<double>(), cell["p95_ms"].get<double>(),
                    cell["max_ms"].get<double>(), failures);
        std::fflush(stdout);
        cells.push_back(cell);
      }
    }
  }
  if (!options.json_file.empty()) {
    std::ofstream out(options.json_file);
    if (!out) throw std::runtime_error("cannot write " + options.json_file);
    out << nlohmann::json{{"repeat", options.repeat},
                          {"horizon_mode", mpc::to_string(base.mpc.horizon_mode)},
                          {"duration", base.duration},
                          {"d0", base.d0},
                          {"cells", cells}}
               .dump(2)
        << '\n';
  }
  return 0;
}

}  // namespace

CommandRunner add_bench_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "bench", "Closed-loop per-sample MPC solve times over a Tp x Nsteps grid (Fig. 2d)");
  auto options = std::make_shared<BenchOptions>();
  auto scenario = std::make_shared<scenarios::ScenarioOptions>();
  scenario->add_to(*command);
  command->add_option("--Tp-list", options->tp_values, "prediction horizons [s], Tp's range");
  command->add_option("--Nsteps-list", options->nsteps_values, "control intervals, Nsteps's range");
  command->add_option("--models", options->models, "prediction models: linear | sin");
  command->add_option("--repeat", options->repeat, "closed-loop runs per cell, >= 1");
  command->add_option("--json", options->json_file, "write the distributions to this JSON file");
  return [command, options, scenario]() {
    if (!command->parsed()) return -1;
    return run_bench(*options, scenario->build());
  };
}

}  // namespace mpcg::cli
