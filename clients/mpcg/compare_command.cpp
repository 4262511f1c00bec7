// mpcg compare: the paper's section V comparison in simulation. Runs MPC-PID,
// LCF-PID and ILOS-PID on one scenario (same seed, same vehicle, same
// navigation) and writes compare.json, report.md, each scheme's log.csv and
// summary.json, and the figures if python3 with matplotlib is there.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"

#ifndef MPCG_PLOT_SCRIPT
#define MPCG_PLOT_SCRIPT "clients/plot/compare_plots.py"
#endif

namespace mpcg::cli {

namespace {

namespace fs = std::filesystem;
using scenarios::Scenario;
using simulation::RunResult;

/// How far above the bound the actual yaw rate of MPC-PID may go: the
/// reference is clamped to the bound and the P loop with damping
/// feed-forward tracks a first-order plant without overshoot, so only
/// integration and sampling effects remain (docs/baselines.md).
constexpr double kTrackingMarginDeg = 0.5;

struct CompareOptions {
  std::string scenario;
  std::string out = "runs/compare";
  std::vector<std::string> schemes = {"mpc", "lcf", "ilos"};
  std::string plot_script = MPCG_PLOT_SCRIPT;
  bool no_plots = false;
};

struct SchemeRun {
  std::string name;
  Scenario scenario;
  RunResult result;
};

/// A YAML file if one exists at `spec`, else a built-in experiment's name.
Scenario base_scenario(const std::string& spec) {
  if (fs::is_regular_file(spec)) {
    Scenario scenario;
    scenarios::apply_yaml_file(scenario, spec);
    return scenario;
  }
  return scenarios::experiment_scenario(spec);
}

struct BoundStatistics {
  double max_abs_r_deg = 0.0;
  double max_abs_r_ref_deg = 0.0;
  double frac_over_bound = 0.0;
  double mean_abs_d = 0.0;
};

BoundStatistics bound_statistics(const RunResult& result, double bound) {
  BoundStatistics stats;
  int over = 0;
  for (const simulation::LogRow& row : result.log) {
    stats.max_abs_r_deg = std::max(stats.max_abs_r_deg, rad_to_deg(std::abs(row.r)));
    stats.max_abs_r_ref_deg = std::max(stats.max_abs_r_ref_deg, rad_to_deg(std::abs(row.r_ref)));
    over += std::abs(row.r) > bound ? 1 : 0;
    stats.mean_abs_d += std::abs(row.d);
  }
  if (!result.log.empty()) {
    const auto n = static_cast<double>(result.log.size());
    stats.frac_over_bound = over / n;
    stats.mean_abs_d /= n;
  }
  return stats;
}

nlohmann::json scheme_json(const SchemeRun& run) {
  const double bound = run.scenario.r_max;
  const double bound_deg = rad_to_deg(bound);
  const BoundStatistics stats = bound_statistics(run.result, bound);
  const nlohmann::json summary = simulation::summary_json(run.scenario, run.result);
  return {
      {"guidance", run.name},
      {"log", run.name + "/log.csv"},
      {"max_abs_r_deg", stats.max_abs_r_deg},
      {"max_abs_r_ref_deg", stats.max_abs_r_ref_deg},
      {"frac_over_bound", stats.frac_over_bound},
      {"over_bound_max_pct", std::max(0.0, 100.0 * (stats.max_abs_r_deg / bound_deg - 1.0))},
      {"within_bound_plus_margin", stats.max_abs_r_deg <= bound_deg + kTrackingMarginDeg},
      {"legs_completed", simulation::lines_completed(run.result)},
      {"lines_total", static_cast<int>(path::lines_from_waypoints(run.scenario.waypoints).size())},
      {"mission_complete", run.result.mission_complete},
      {"end_time_s", run.result.log.empty() ? 0.0 : run.result.log.back().t},
      {"mean_abs_d_m", stats.mean_abs_d},
      {"legs", summary["legs"]},
      {"navigation", summary["navigation"]},
      {"solver", summary["solver"]}};
}

nlohmann::json compare_json(const std::string& spec, const std::vector<SchemeRun>& runs) {
  const Scenario& scenario = runs.front().scenario;
  nlohmann::json schemes = nlohmann::json::object();
  nlohmann::json order = nlohmann::json::array();
  for (const SchemeRun& run : runs) {
    schemes[run.name] = scheme_json(run);
    order.push_back(run.name);
  }
  nlohmann::json scenario_keys = simulation::scenario_json(scenario);
  scenario_keys.erase("guidance");  // differs per scheme
  return {{"scenario", spec},
          {"bound_deg", rad_to_deg(scenario.r_max)},
          {"tracking_margin_deg", kTrackingMarginDeg},
          {"order", order},
          {"schemes", schemes},
          {"settings", scenario_keys}};
}

std::string format_optional(const nlohmann::json& value, const char* format) {
  if (value.is_null()) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value.get<double>());
  return buffer;
}

void write_summary_table(std::ostream& md, const nlohmann::json& compare) {
  md << "| scheme | lines completed | end [s] | max abs(r) [deg/s] | over the bound by | "
        "samples over | max abs(r_ref) [deg/s] | mean abs(d) [m] |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& name : compare["order"]) {
    const nlohmann::json& s = compare["schemes"][name.get<std::string>()];
    char row[512];
    std::snprintf(row, sizeof row,
                  "| %s | %d of %d | %.1f | %.2f | %.0f %% | %.1f %% | %.2f | %.3f |\n",
                  name.get<std::string>().c_str(), s["legs_completed"].get<int>(),
                  s["lines_total"].get<int>(), s["end_time_s"].get<double>(),
                  s["max_abs_r_deg"].get<double>(), s["over_bound_max_pct"].get<double>(),
                  100.0 * s["frac_over_bound"].get<double>(), s["max_abs_r_ref_deg"].get<double>(),
                  s["mean_abs_d_m"].get<double>());
    md << row;
  }
}

void write_leg_tables(std::ostream& md, const nlohmann::json& compare) {
  static const char* keys[] = {"H_par", "H_perp", "A2", "H2", "A3_star", "t_s", "dr_mean"};
  for (const auto& name : compare["order"]) {
    const nlohmann::json& s = compare["schemes"][name.get<std::string>()];
    md << "\n### " << name.get<std::string>() << ": indices per line\n\n| line |";
    for (const char* key : keys) md << ' ' << key << " |";
    md << " settled | max abs(r) |\n| --- |";
    for (std::size_t i = 0; i < std::size(keys); ++i) md << " --- |";
    md << " --- | --- |\n";
    for (const nlohmann::json& leg : s["legs"]) {
      md << "| " << leg["line"].get<int>() << " |";
      for (const char* key : keys) md << ' ' << format_optional(leg[key], "%.3f") << " |";
      md << ' ' << (leg["settled"].get<bool>() ? "yes" : "no") << " | "
         << format_optional(leg["max_abs_r_deg"], "%.2f") << " |\n";
    }
  }
}

void write_report(const fs::path& file, const nlohmann::json& compare, bool with_figures) {
  std::ofstream md(file);
  md << "# mpcg compare: " << compare["scenario"].get<std::string>() << "\n\n"
     << "Yaw-rate bound " << compare["bound_deg"].get<double>()
     << " deg/s; MPC-PID may exceed it by the tracking margin of "
     << compare["tracking_margin_deg"].get<double>()
     << " deg/s. Indices from the true position (docs/indices.md); guidance saw the "
     << compare["settings"]["navigation"].get<std::string>() << " navigation estimate.\n\n";
  write_summary_table(md, compare);
  write_leg_tables(md, compare);
  md << "\n## Figures\n\n";
  if (with_figures) {
    md << "![paths](paths.png)\n\n![MPC yaw rate](yaw_rate_mpc.png)\n\n"
          "![baselines' yaw rate](yaw_rate_baselines.png)\n";
  } else {
    md << "Not drawn: python3 with matplotlib was not available.\n";
  }
  if (!md) throw std::runtime_error("error writing " + file.string());
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Draws the figures with the python script; false (and a message) if python3
/// or matplotlib or the script is missing.
bool draw_figures(const CompareOptions& options) {
  if (options.no_plots) return false;
  if (!fs::is_regular_file(options.plot_script)) {
    std::printf("figures skipped: no plot script at %s\n", options.plot_script.c_str());
    return false;
  }
  // The first interpreter on PATH may be a virtual environment without
  // matplotlib while the system one has it (Debian's python3-matplotlib).
  std::string python;
  for (const char* candidate : {"python3", "/usr/bin/python3"}) {
    const std::string probe = std::string(candidate) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) {
      python = candidate;
      break;
    }
  }
  if (python.empty()) {
    std::printf("figures skipped: python3 with matplotlib is not available\n");
    return false;
  }
  const std::string command =
      python + " " + quoted(options.plot_script) + " " + quoted(options.out);
  if (std::system(command.c_str()) != 0) {
    std::printf("figures: the plot script failed (%s)\n", command.c_str());
    return false;
  }
  return true;
}

int run_compare(const CompareOptions& options, const scenarios::ScenarioOptions& settings) {
  const Scenario base = settings.build(base_scenario(options.scenario));
  std::vector<SchemeRun> runs;
  for (const std::string& name : options.schemes) {
    Scenario scenario = base;
    scenario.guidance = guidance::parse_law(name, "schemes");
    std::printf("running %s ...\n", name.c_str());
    std::fflush(stdout);
    runs.push_back({name, scenario, simulation::run_closed_loop(scenario)});
    simulation::write_run(fs::path(options.out) / name, scenario, runs.back().result);
  }
  const nlohmann::json compare = compare_json(options.scenario, runs);
  std::ofstream(fs::path(options.out) / "compare.json") << compare.dump(2) << '\n';
  const bool figures = draw_figures(options);
  write_report(fs::path(options.out) / "report.md", compare, figures);
  std::ostringstream table;
  write_summary_table(table, compare);
  std::printf("%s", table.str().c_str());
  std::printf("wrote %s/compare.json, report.md and one directory per scheme\n",
              options.out.c_str());
  return 0;
}

}  // namespace

CommandRunner add_compare_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "compare", "Run MPC-PID, LCF-PID and ILOS-PID on one scenario and report (section V)");
  auto options = std::make_shared<CompareOptions>();
  auto settings = std::make_shared<scenarios::ScenarioOptions>();
  command
      ->add_option("scenario", options->scenario,
                   "YAML scenario file, or 'surface' / 'underwater' (the paper's experiments)")
      ->required();
  command->add_option("--out", options->out, "output directory")->capture_default_str();
  command->add_option("--schemes", options->schemes, "guidance laws to run (mpc lcf ilos los)")
      ->capture_default_str();
  command->add_option("--plot-script", options->plot_script, "the figure script")
      ->capture_default_str();
  command->add_flag("--no-plots", options->no_plots, "do not draw the figures");
  settings->add_to(*command);  // any scenario setting overrides the file's
  return [command, options, settings]() {
    if (!command->parsed()) return -1;
    if (options->schemes.empty()) throw InputError("schemes", "must name at least one law");
    return run_compare(*options, *settings);
  };
}

}  // namespace mpcg::cli
