#include "compare_common.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/simulation/run_output.hpp"

namespace mpcg::cli {

namespace {

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json turns_json(const std::vector<indices::TurnOvershoot>& turns) {
  nlohmann::json out = nlohmann::json::array();
  for (const indices::TurnOvershoot& turn : turns) {
    out.push_back({{"segment", turn.segment},
                   {"t_start_s", turn.t_start},
                   {"t_line_s", optional_json(turn.t_line)},
                   {"t_back_s", optional_json(turn.t_back)},
                   {"overshoot_m", turn.overshoot}});
  }
  return out;
}

nlohmann::json survey_json(const indices::SurveyMetrics& m) {
  return {{"settle_time_s", optional_json(m.settle_time)},
          {"max_abs_d_after_settle_m", optional_json(m.max_abs_d_after)},
          {"mean_abs_d_after_settle_m", optional_json(m.mean_abs_d_after)},
          {"worst_turn_overshoot_m", optional_json(m.worst_turn_overshoot)},
          {"completion_time_s", optional_json(m.completion_time)},
          {"samples_over_bound", m.yaw_rate.samples_over},
          {"turns", turns_json(m.turns)}};
}

// t_s and H2 of the survey lines (the arcs' episodes left out), from the
// run's own per-line indices.
nlohmann::json survey_lines_json(const path::Path& path, const simulation::RunResult& result) {
  nlohmann::json out = nlohmann::json::array();
  for (const simulation::LegResult& leg : result.legs) {
    if (path.segments().at(static_cast<std::size_t>(leg.line)).turn) continue;
    out.push_back({{"segment", leg.line},
                   {"t_s", optional_json(leg.indices.t_s)},
                   {"H2", optional_json(leg.indices.H2)},
                   {"settled", leg.indices.settled}});
  }
  return out;
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

indices::SurveyMetrics survey_metrics(const scenarios::Scenario& scenario,
                                      const simulation::RunResult& result) {
  const path::Path path = scenarios::mission_path(scenario);
  std::vector<indices::SurveySample> samples;
  samples.reserve(result.log.size());
  for (const simulation::LogRow& row : result.log) {
    const bool turn = path.segments().at(static_cast<std::size_t>(row.line)).turn;
    samples.push_back({row.t, row.s, row.d, row.r, row.r_ref, row.line, turn});
  }
  indices::SurveyOptions options;
  options.epsilon = scenario.epsilon;
  options.yaw_rate_bound = scenario.r_max;
  options.mission_complete = result.mission_complete;
  return indices::compute_survey_metrics(samples, options);
}

nlohmann::json scheme_json(const std::string& name, const scenarios::Scenario& scenario,
                           const simulation::RunResult& result) {
  const double bound_deg = rad_to_deg(scenario.r_max);
  const indices::SurveyMetrics metrics = survey_metrics(scenario, result);
  const double max_abs_r_deg = rad_to_deg(metrics.yaw_rate.max_abs_r);
  const nlohmann::json summary = simulation::summary_json(scenario, result);
  const path::Path path = scenarios::mission_path(scenario);
  return {{"guidance", name},
          {"log", name + "/log.csv"},
          {"max_abs_r_deg", max_abs_r_deg},
          {"max_abs_r_ref_deg", rad_to_deg(metrics.yaw_rate.max_abs_r_ref)},
          {"frac_over_bound", metrics.yaw_rate.frac_over},
          {"over_bound_max_pct", std::max(0.0, 100.0 * (max_abs_r_deg / bound_deg - 1.0))},
          {"within_bound_plus_margin", max_abs_r_deg <= bound_deg + kTrackingMarginDeg},
          {"legs_completed", simulation::lines_completed(result)},
          // Segments, as legs_completed counts them (arcs included).
          {"lines_total", static_cast<int>(path.segments().size())},
          {"mission_complete", result.mission_complete},
          {"end_time_s", result.log.empty() ? 0.0 : result.log.back().t},
          {"mean_abs_d_m", metrics.mean_abs_d},
          {"survey", survey_json(metrics)},
          {"survey_lines", survey_lines_json(path, result)},
          {"legs", summary["legs"]},
          {"navigation", summary["navigation"]},
          {"solver", summary["solver"]}};
}

std::string format_optional(const nlohmann::json& value, const char* format) {
  if (value.is_null()) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value.get<double>());
  return buffer;
}

bool draw_figures(const std::string& script, const std::filesystem::path& directory) {
  return draw_figures(script, std::vector<std::string>{directory.string()});
}

bool draw_figures(const std::string& script, const std::vector<std::string>& arguments) {
  if (!std::filesystem::is_regular_file(script)) {
    std::printf("figures skipped: no plot script at %s\n", script.c_str());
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
  std::string command = python + " " + quoted(script);
  for (const std::string& argument : arguments) command += " " + quoted(argument);
  if (std::system(command.c_str()) != 0) {
    std::printf("figures: the plot script failed (%s)\n", command.c_str());
    return false;
  }
  return true;
}

}  // namespace mpcg::cli
