#include "survey_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "compare_common.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "mpcg/tuning/runner.hpp"
#include "survey_suite.hpp"

namespace mpcg::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string> kDefaultSchemes = {"mpc", "ilos", "los", "lcf"};
/// The track a figure draws: one row per second is plenty at 0.5 m/s.
constexpr std::size_t kTrackStride = 8;

struct Plan {
  Suite suite;
  std::vector<std::string> schemes;
  std::vector<scenarios::Scenario> runs;  ///< scenario i, scheme j at i * schemes + j
};

Plan make_plan(const SurveyRequest& request, const scenarios::ScenarioOptions& overrides) {
  Plan plan{load_suite(request.suite_file, overrides), request.schemes, {}};
  if (plan.schemes.empty()) plan.schemes = plan.suite.schemes;
  if (plan.schemes.empty()) plan.schemes = kDefaultSchemes;
  for (const SuiteScenario& entry : plan.suite.scenarios) {
    for (const std::string& scheme : plan.schemes) {
      scenarios::Scenario scenario = entry.scenario;
      scenario.guidance = guidance::parse_law(scheme, "schemes");
      plan.runs.push_back(scenario);
    }
  }
  return plan;
}

fs::path run_directory(const fs::path& out, const Plan& plan, std::size_t index) {
  const std::size_t n = plan.schemes.size();
  return out / plan.suite.scenarios[index / n].name / plan.schemes[index % n];
}

void write_track(const fs::path& file, const std::vector<simulation::LogRow>& log) {
  std::ofstream out(file);
  out << "t,x,y,d,segment\n";
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (k % kTrackStride != 0 && k + 1 != log.size()) continue;
    const simulation::LogRow& row = log[k];
    out << row.t << ',' << row.x << ',' << row.y << ',' << row.d << ',' << row.line << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + file.string());
}

// The mission's path, every 0.25 m, for the figure.
void write_path(const fs::path& file, const scenarios::Scenario& scenario) {
  const path::Path path = scenarios::mission_path(scenario);
  std::ofstream out(file);
  out << "x,y\n";
  const auto steps = static_cast<long>(std::ceil(path.length() / 0.25));
  for (long k = 0; k <= steps; ++k) {
    const path::Point p = path.point_at(std::min(path.length(), 0.25 * static_cast<double>(k)));
    out << p.x << ',' << p.y << '\n';
  }
}

// What a worker does with one run: the run's files and its entry, which the
// pool's process reads back (RunOutcome carries only the tuner's fields).
tuning::RunOutcome run_one(const SurveyRequest& request, const Plan& plan, std::size_t index,
                           const scenarios::Scenario& scenario) {
  const fs::path dir = run_directory(request.out, plan, index);
  fs::create_directories(dir);
  const simulation::RunResult result = simulation::run_closed_loop(scenario);
  const std::string scheme = plan.schemes[index % plan.schemes.size()];
  json entry = scheme_json(scheme, scenario, result);
  entry["log"] = request.logs ? json(scheme + "/log.csv") : json(nullptr);
  entry["wall_s"] = result.wall_s;
  if (request.logs) simulation::write_log_csv(dir / "log.csv", result.log);
  write_track(dir / "track.csv", result.log);
  std::ofstream(dir / "summary.json") << simulation::summary_json(scenario, result).dump(2) << '\n';
  std::ofstream(dir / "entry.json") << entry.dump() << '\n';
  tuning::RunOutcome outcome;
  outcome.wall_s = result.wall_s;
  return outcome;
}

json read_entry(const fs::path& dir, const tuning::RunOutcome& outcome) {
  if (outcome.status != "ok") return {{"error", outcome.error}};
  std::ifstream in(dir / "entry.json");
  if (!in) return {{"error", "no entry.json from the worker"}};
  return json::parse(in);
}

// --- the headline: per scheme, over the scenarios ---

std::optional<double> metric(const json& entry, const char* key) {
  if (!entry.contains("survey")) return std::nullopt;  // the run failed
  const json& value = entry["survey"][key];
  return value.is_null() ? std::nullopt : std::optional<double>(value.get<double>());
}

// `candidate` beats `other` on `key`: defined, and `other` undefined or larger.
bool beats(const json& candidate, const json& other, const char* key) {
  const std::optional<double> a = metric(candidate, key);
  const std::optional<double> b = metric(other, key);
  return a && (!b || *a < *b);
}

int wins_over_baselines(const json& scenarios_json, const std::vector<std::string>& schemes,
                        const std::string& champion, const char* key) {
  int wins = 0;
  for (const json& scenario : scenarios_json) {
    const json& runs = scenario["runs"];
    bool all = true;
    for (const std::string& other : schemes) {
      if (other != champion) all = all && beats(runs[champion], runs[other], key);
    }
    wins += all ? 1 : 0;
  }
  return wins;
}

struct Spread {
  std::optional<double> worst, mean;
  int missing = 0;
};

Spread spread(const json& scenarios_json, const std::string& scheme, const char* key) {
  Spread out;
  double sum = 0.0;
  int count = 0;
  for (const json& scenario : scenarios_json) {
    const std::optional<double> value = metric(scenario["runs"][scheme], key);
    if (!value) {
      ++out.missing;
      continue;
    }
    out.worst = std::max(out.worst.value_or(*value), *value);
    sum += *value;
    ++count;
  }
  if (count > 0) out.mean = sum / count;
  return out;
}

json spread_json(const Spread& s) {
  const auto value = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  return {{"worst", value(s.worst)}, {"mean", value(s.mean)}, {"undefined", s.missing}};
}

json scheme_headline(const json& scenarios_json, const std::string& scheme) {
  double max_r = 0.0, worst_excess = -std::numeric_limits<double>::infinity();
  int completed = 0, over = 0, failed = 0;
  for (const json& scenario : scenarios_json) {
    const json& run = scenario["runs"][scheme];
    if (!run.contains("survey")) {
      ++failed;
      continue;
    }
    max_r = std::max(max_r, run["max_abs_r_deg"].get<double>());
    worst_excess = std::max(
        worst_excess, run["max_abs_r_deg"].get<double>() - scenario["bound_deg"].get<double>());
    completed += run["mission_complete"].get<bool>() ? 1 : 0;
    over += run["survey"]["samples_over_bound"].get<int>() > 0 ? 1 : 0;
  }
  return {{"mean_abs_d_after_settle_m",
           spread_json(spread(scenarios_json, scheme, "mean_abs_d_after_settle_m"))},
          {"worst_turn_overshoot_m",
           spread_json(spread(scenarios_json, scheme, "worst_turn_overshoot_m"))},
          {"max_abs_r_deg", max_r},
          {"max_abs_r_minus_bound_deg", std::isfinite(worst_excess) ? json(worst_excess) : json()},
          {"scenarios_over_bound", over},
          {"missions_completed", completed},
          {"failed_runs", failed},
          {"scenarios", static_cast<int>(scenarios_json.size())}};
}

json headline_json(const json& scenarios_json, const std::vector<std::string>& schemes) {
  json headline = json::object();
  for (const std::string& scheme : schemes) {
    headline[scheme] = scheme_headline(scenarios_json, scheme);
  }
  if (std::find(schemes.begin(), schemes.end(), "mpc") != schemes.end() && schemes.size() > 1) {
    headline["mpc"]["beats_every_baseline_on_mean_abs_d"] =
        wins_over_baselines(scenarios_json, schemes, "mpc", "mean_abs_d_after_settle_m");
    headline["mpc"]["beats_every_baseline_on_turn_overshoot"] =
        wins_over_baselines(scenarios_json, schemes, "mpc", "worst_turn_overshoot_m");
  }
  return headline;
}

json survey_json(const SurveyRequest& request, const Plan& plan,
                 const std::vector<tuning::RunOutcome>& outcomes, double wall_s) {
  json scenarios_json = json::array();
  for (std::size_t i = 0; i < plan.suite.scenarios.size(); ++i) {
    const SuiteScenario& entry = plan.suite.scenarios[i];
    json labels = json::object();
    for (const auto& [axis, label] : entry.labels) labels[axis] = label;
    json settings = simulation::scenario_json(entry.scenario);
    settings.erase("guidance");  // differs per scheme
    json runs = json::object();
    for (std::size_t j = 0; j < plan.schemes.size(); ++j) {
      const std::size_t index = i * plan.schemes.size() + j;
      runs[plan.schemes[j]] = read_entry(run_directory(request.out, plan, index), outcomes[index]);
    }
    scenarios_json.push_back({{"name", entry.name},
                              {"labels", labels},
                              {"bound_deg", rad_to_deg(entry.scenario.r_max)},
                              {"settings", settings},
                              {"runs", runs}});
  }
  return {{"suite", request.suite_file},
          {"description", plan.suite.description},
          {"axes", plan.suite.axes},
          {"schemes", plan.schemes},
          {"tracking_margin_deg", kTrackingMarginDeg},
          {"wall_s", wall_s},
          {"headline", headline_json(scenarios_json, plan.schemes)},
          {"scenarios", scenarios_json}};
}

// --- report.md ---

// "worst / mean", and how many scenarios had no value (never settled, no turn).
std::string worst_and_mean(const json& spread) {
  std::string text =
      format_optional(spread["worst"], "%.3f") + " / " + format_optional(spread["mean"], "%.3f");
  const int undefined = spread["undefined"].get<int>();
  return undefined ? text + " (" + std::to_string(undefined) + " n/a)" : text;
}

void write_headline(std::ostream& md, const json& survey) {
  md << "| scheme | mean abs(d) after settle, worst / mean [m] | worst turn overshoot, "
        "worst / mean [m] | max abs(r) (minus the bound) [deg/s] | scenarios over the bound | "
        "missions completed |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const json& name : survey["schemes"]) {
    const json& h = survey["headline"][name.get<std::string>()];
    const std::string of = " of " + std::to_string(h["scenarios"].get<int>());
    md << "| " << name.get<std::string>() << " | " << worst_and_mean(h["mean_abs_d_after_settle_m"])
       << " | " << worst_and_mean(h["worst_turn_overshoot_m"]) << " | "
       << format_optional(h["max_abs_r_deg"], "%.2f") << " ("
       << format_optional(h["max_abs_r_minus_bound_deg"], "%+.2f") << ") | "
       << h["scenarios_over_bound"].get<int>() << of << " | " << h["missions_completed"].get<int>()
       << of << " |\n";
  }
  const json& mpc = survey["headline"].value("mpc", json::object());
  if (mpc.contains("beats_every_baseline_on_mean_abs_d")) {
    md << "\nThe MPC beats every baseline on mean abs(d) after settle in "
       << mpc["beats_every_baseline_on_mean_abs_d"].get<int>() << " of "
       << mpc["scenarios"].get<int>() << " scenarios, on the worst turn overshoot in "
       << mpc["beats_every_baseline_on_turn_overshoot"].get<int>() << " of "
       << mpc["scenarios"].get<int>() << ".\n";
  }
}

std::string line_times(const json& run) {
  std::string text;
  double worst_h2 = 0.0;
  for (const json& line : run["survey_lines"]) {
    text += (text.empty() ? "" : " ") + format_optional(line["t_s"], "%.0f");
    if (!line["H2"].is_null()) worst_h2 = std::max(worst_h2, line["H2"].get<double>());
  }
  char h2[32];
  std::snprintf(h2, sizeof h2, "%.3f", worst_h2);
  return text + " | " + h2;
}

void write_scenario_table(std::ostream& md, const json& scenario, const json& schemes) {
  md << "\n### " << scenario["name"].get<std::string>() << "\n\n"
     << "| scheme | settle [s] | mean abs(d) after [m] | max abs(d) after [m] | worst turn "
        "overshoot [m] | complete at [s] | max abs(r) [deg/s] | samples over bound | "
        "t_s per line [s] | max H2 [m] |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const json& name : schemes) {
    const std::string scheme = name.get<std::string>();
    const json& run = scenario["runs"][scheme];
    if (!run.contains("survey")) {
      md << "| " << scheme << " | failed: " << run["error"].get<std::string>() << " |\n";
      continue;
    }
    const json& s = run["survey"];
    md << "| " << scheme << " | " << format_optional(s["settle_time_s"], "%.1f") << " | "
       << format_optional(s["mean_abs_d_after_settle_m"], "%.3f") << " | "
       << format_optional(s["max_abs_d_after_settle_m"], "%.3f") << " | "
       << format_optional(s["worst_turn_overshoot_m"], "%.3f") << " | "
       << format_optional(s["completion_time_s"], "%.1f") << " | "
       << format_optional(run["max_abs_r_deg"], "%.2f") << " | "
       << s["samples_over_bound"].get<int>() << " | " << line_times(run) << " |\n";
  }
}

void write_report(const fs::path& file, const json& survey, bool figures) {
  std::ofstream md(file);
  md << "# mpcg survey: " << survey["suite"].get<std::string>() << "\n\n"
     << survey["description"].get<std::string>() << "\n\n"
     << "Metrics from the true position, d to the path with its arcs (docs/survey.md). "
     << survey["scenarios"].size() << " scenarios, " << format_optional(survey["wall_s"], "%.0f")
     << " s wall time.\n\n## Headline\n\n";
  write_headline(md, survey);
  md << "\n## Figures\n\n"
     << (figures ? "![paths](paths.png)\n\n![mean abs(d) and turn overshoot](mean_abs_d.png)\n"
                 : "Not drawn: python3 with matplotlib was not available.\n")
     << "\n## Per scenario\n";
  for (const json& scenario : survey["scenarios"]) {
    write_scenario_table(md, scenario, survey["schemes"]);
  }
  if (!md) throw std::runtime_error("error writing " + file.string());
}

}  // namespace

int run_survey(const SurveyRequest& request, const scenarios::ScenarioOptions& overrides) {
  const Plan plan = make_plan(request, overrides);  // every check before any output
  simulation::prepare_run_directory(request.out, "out", {"survey.json", "report.md"});
  const auto start = std::chrono::steady_clock::now();
  for (const SuiteScenario& entry : plan.suite.scenarios) {
    fs::create_directories(fs::path(request.out) / entry.name);
    write_path(fs::path(request.out) / entry.name / "path.csv", entry.scenario);
  }
  tuning::RunnerOptions options;
  options.jobs = request.jobs;
  options.label = "survey";
  const std::vector<tuning::RunOutcome> outcomes = tuning::run_all_indexed(
      plan.runs,
      [&](std::size_t index, const scenarios::Scenario& scenario) {
        return run_one(request, plan, index, scenario);
      },
      options);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const json survey = survey_json(request, plan, outcomes, wall_s);
  std::ofstream(fs::path(request.out) / "survey.json") << survey.dump(2) << '\n';
  const bool figures = !request.no_plots && draw_figures(request.plot_script, request.out);
  write_report(fs::path(request.out) / "report.md", survey, figures);
  std::ostringstream headline;
  write_headline(headline, survey);
  std::printf("%s", headline.str().c_str());
  std::printf("wrote %s/survey.json and report.md (%zu runs in %.0f s)\n", request.out.c_str(),
              plan.runs.size(), wall_s);
  return 0;
}

}  // namespace mpcg::cli
