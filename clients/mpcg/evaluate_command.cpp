// mpcg evaluate: the indices per line of any recorded log, ours or a real
// vehicle's, with the same code (and so the same numbers) as mpcg simulate.
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/files.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "plot_command.hpp"

namespace mpcg::cli {

namespace {

struct EvaluateOptions {
  std::string log;
  std::string json_file;
  double epsilon = 0.1;
  double rmax_deg = 0.0;
  bool plot = false;
};

std::string cell(const std::optional<double>& value) {
  if (!value) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", *value);
  return buffer;
}

void print_table(const std::vector<simulation::LegResult>& legs) {
  std::printf("%4s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %8s %9s\n", "line", "H_par", "H_perp",
              "A1", "A2", "chi_mean", "chi_max", "H2", "A3_star", "t_s", "dr_mean", "settled",
              "max|r|");
  for (const simulation::LegResult& leg : legs) {
    const indices::EpisodeIndices& e = leg.indices;
    std::printf("%4d %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %8s %9.4f\n", leg.line,
                cell(e.H_par).c_str(), cell(e.H_perp).c_str(), cell(e.A1).c_str(),
                cell(e.A2).c_str(), cell(e.chi_mean).c_str(), cell(e.chi_max).c_str(),
                cell(e.H2).c_str(), cell(e.A3_star).c_str(), cell(e.t_s).c_str(),
                cell(e.dr_mean).c_str(), e.settled ? "yes" : "no", e.max_abs_r_deg);
  }
  std::printf("units: m, m, m s, m s, m/s^2, m/s^2, m, m, s, deg/s; max|r| in deg/s\n");
}

int run_evaluate(const EvaluateOptions& options) {
  require_positive("epsilon", options.epsilon);
  require_non_negative("rmax-deg", options.rmax_deg);
  const std::vector<simulation::LogRow> all = simulation::read_log_csv(options.log);
  // A recorder's rows without guidance and rows back in time (a repeated or
  // late NavState) are left out, as the recorder's summary.json leaves them.
  simulation::SkippedRows skipped;
  const std::vector<simulation::LogRow> log = simulation::usable_rows(all, &skipped);
  if (skipped.total() > 0) {
    std::printf(
        "mpcg evaluate: %zu of %zu rows left out: %zu without guidance (no_guidance), %zu "
        "not after the row before (time_back)\n",
        skipped.total(), all.size(), skipped.no_guidance, skipped.time_back);
  }
  if (log.size() < 2) throw InputError("log", "needs at least two usable rows");
  const std::vector<simulation::LegResult> legs =
      simulation::evaluate_legs(log, {options.epsilon, deg_to_rad(options.rmax_deg)});
  std::printf("mpcg evaluate: %s, %zu rows, %zu lines, epsilon = %g m\n", options.log.c_str(),
              log.size(), legs.size(), options.epsilon);
  print_table(legs);
  if (!options.json_file.empty()) {
    const nlohmann::json out = {
        {"log", options.log},
        {"rows", log.size()},
        {"rows_skipped", {{"no_guidance", skipped.no_guidance}, {"time_back", skipped.time_back}}},
        {"epsilon", options.epsilon},
        {"rmax_deg", options.rmax_deg},
        {"indices",
         legs.empty() ? nlohmann::json(nullptr) : simulation::indices_json(legs.front().indices)},
        {"legs", simulation::legs_json(legs)}};
    mpcg::write_file_atomically(options.json_file, out.dump(2) + "\n");
    std::printf("wrote %s\n", options.json_file.c_str());
  }
  plot_if_asked(options.plot, options.log);
  return 0;
}

}  // namespace

CommandRunner add_evaluate_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "evaluate", "Indices per line of a recorded log (columns t, s, d, r_ref, r, line at least)");
  auto options = std::make_shared<EvaluateOptions>();
  command->add_option("log", options->log, "log.csv")->required()->check(CLI::ExistingFile);
  command->add_option("--json", options->json_file, "also write the indices to this JSON file");
  add_plot_flag(*command, options->plot);
  command->add_option("--epsilon", options->epsilon, "steady-state zone [m]")
      ->capture_default_str();
  command
      ->add_option("--rmax-deg", options->rmax_deg,
                   "yaw-rate bound for frac_over_bound [deg/s]; 0: not counted")
      ->capture_default_str();
  return [command, options]() {
    if (!command->parsed()) return -1;
    return run_evaluate(*options);
  };
}

}  // namespace mpcg::cli
