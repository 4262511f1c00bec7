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
#include "compare_common.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/files.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "survey_command.hpp"

#ifndef MPCG_PLOT_SCRIPT
#define MPCG_PLOT_SCRIPT "clients/plot/compare_plots.py"
#endif
#ifndef MPCG_SURVEY_PLOT_SCRIPT
#define MPCG_SURVEY_PLOT_SCRIPT "clients/plot/survey_plots.py"
#endif

namespace mpcg::cli {

namespace {

namespace fs = std::filesystem;
using scenarios::Scenario;
using simulation::RunResult;

struct CompareOptions {
  std::string scenario;
  std::string out = "runs/compare";
  std::vector<std::string> schemes = {"mpc", "lcf", "ilos"};
  std::string plot_script = MPCG_PLOT_SCRIPT;
  bool no_plots = false;
  std::string suite;  ///< a suite file instead of one scenario (docs/survey.md)
  int jobs = 0;
  bool logs = false;
};

struct SchemeRun {
  std::string name;
  Scenario scenario;
  RunResult result;
};

/// A YAML file if one exists at `spec`, else a built-in experiment's name.
Scenario base_scenario(const std::string& spec) {
  if (fs::is_regular_file(spec)) {
    Scenario scenario = scenarios::preset_scenario();  // what `mpcg simulate` starts from
    scenarios::apply_yaml_file(scenario, spec);
    return scenario;
  }
  return scenarios::experiment_scenario(spec);
}

nlohmann::json compare_json(const std::string& spec, const std::vector<SchemeRun>& runs) {
  const Scenario& scenario = runs.front().scenario;
  nlohmann::json schemes = nlohmann::json::object();
  nlohmann::json order = nlohmann::json::array();
  for (const SchemeRun& run : runs) {
    schemes[run.name] = scheme_json(run.name, run.scenario, run.result);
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

/// Every scheme's scenario, each law parsed and the scenario checked, before
/// anything runs (InputError "schemes" for an unknown law).
std::vector<SchemeRun> planned_runs(const CompareOptions& options,
                                    const scenarios::ScenarioOptions& settings) {
  const Scenario base = settings.build(base_scenario(options.scenario));
  std::vector<SchemeRun> runs;
  for (const std::string& name : options.schemes) {
    Scenario scenario = base;
    scenario.guidance = guidance::parse_law(name, "schemes");
    scenarios::validate(scenario);
    runs.push_back({name, scenario, {}});
  }
  return runs;
}

/// The files of a previous comparison in --out (refused, as a run directory).
std::vector<std::string> compare_result_files(const CompareOptions& options) {
  std::vector<std::string> files = {"compare.json", "report.md"};
  for (const std::string& name : options.schemes) files.push_back(name + "/log.csv");
  return files;
}

int run_compare(const CompareOptions& options, const scenarios::ScenarioOptions& settings) {
  std::vector<SchemeRun> runs = planned_runs(options, settings);
  simulation::prepare_run_directory(options.out, "out", compare_result_files(options));
  // All runs first: one that throws leaves nothing written.
  for (SchemeRun& run : runs) {
    std::printf("running %s ...\n", run.name.c_str());
    std::fflush(stdout);
    run.result = simulation::run_closed_loop(run.scenario);
  }
  for (const SchemeRun& run : runs) {
    simulation::write_run(fs::path(options.out) / run.name, run.scenario, run.result);
  }
  const nlohmann::json compare = compare_json(options.scenario, runs);
  mpcg::write_file_atomically(fs::path(options.out) / "compare.json", compare.dump(2) + "\n");
  const bool figures = !options.no_plots && draw_figures(options.plot_script, options.out);
  write_report(fs::path(options.out) / "report.md", compare, figures);
  std::ostringstream table;
  write_summary_table(table, compare);
  std::printf("%s", table.str().c_str());
  std::printf("wrote %s/compare.json, report.md and one directory per scheme\n",
              options.out.c_str());
  return 0;
}

// `mpcg compare --suite FILE`: the survey benchmark over a suite of scenarios.
int run_suite(CLI::App& command, const CompareOptions& options,
              const scenarios::ScenarioOptions& settings) {
  SurveyRequest request;
  request.suite_file = options.suite;
  request.out = command.count("--out") ? options.out : "runs/survey";
  if (command.count("--schemes")) request.schemes = options.schemes;
  request.jobs = options.jobs;
  request.logs = options.logs;
  request.no_plots = options.no_plots;
  request.plot_script =
      command.count("--plot-script") ? options.plot_script : MPCG_SURVEY_PLOT_SCRIPT;
  return run_survey(request, settings);
}

}  // namespace

CommandRunner add_compare_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "compare",
      "Run MPC-PID, LCF-PID and ILOS-PID on one scenario and report (section V), or every "
      "scheme on every scenario of a suite (--suite, docs/survey.md)");
  auto options = std::make_shared<CompareOptions>();
  auto settings = std::make_shared<scenarios::ScenarioOptions>();
  command->add_option("scenario", options->scenario,
                      "YAML scenario file, or 'surface' / 'underwater' (the paper's experiments)");
  command->add_option("--suite", options->suite, "a suite of scenarios (config/survey.yaml)")
      ->check(CLI::ExistingFile);
  command->add_option("--out", options->out, "output directory")->capture_default_str();
  command
      ->add_option("--schemes", options->schemes,
                   "guidance laws to run (mpc lcf ilos los; a suite's default: mpc ilos los lcf)")
      ->capture_default_str();
  command->add_option("--jobs", options->jobs, "suite: worker processes (0 = every core)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--logs", options->logs, "suite: also write every run's log.csv");
  command->add_option("--plot-script", options->plot_script, "the figure script")
      ->capture_default_str();
  command->add_flag("--no-plots", options->no_plots, "do not draw the figures");
  settings->add_to(*command);  // any scenario setting overrides the file's
  // The defaults shown are the mission preset's, where a YAML scenario
  // starts; the paper's experiments start from their own.
  const scenarios::Scenario defaults = scenarios::preset_scenario();
  command->footer(
      "The defaults above are a YAML scenario's (the mission preset). The paper's experiments "
      "start from their own:\n  surface:    " +
      scenarios::changed_settings(defaults, scenarios::experiment_scenario("surface")) +
      "\n  underwater: " +
      scenarios::changed_settings(defaults, scenarios::experiment_scenario("underwater")));
  return [command, options, settings]() {
    if (!command->parsed()) return -1;
    if (options->schemes.empty()) throw InputError("schemes", "must name at least one law");
    if (options->suite.empty() == options->scenario.empty()) {
      throw InputError("scenario", "give either a scenario or --suite FILE, not both or neither");
    }
    if (!options->suite.empty()) return run_suite(*command, *options, *settings);
    for (const char* flag : {"--jobs", "--logs"}) {
      if (command->count(flag)) throw InputError(flag + 2, "only with --suite");
    }
    return run_compare(*options, *settings);
  };
}

}  // namespace mpcg::cli
