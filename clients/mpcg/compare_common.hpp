// What `mpcg compare` shares between one scenario and a suite of them: the
// survey metrics of a run, a scheme's entry in compare.json / survey.json,
// and drawing the figures with a python script.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mpcg/indices/survey.hpp"
#include "mpcg/scenario/scenario.hpp"
#include "mpcg/simulation/closed_loop.hpp"

namespace mpcg::cli {

/// How far above the bound the actual yaw rate of MPC-PID may go: the
/// reference is clamped to the bound and the P loop with damping
/// feed-forward tracks a first-order plant without overshoot, so only
/// integration and sampling effects remain (docs/baselines.md).
inline constexpr double kTrackingMarginDeg = 0.5;

/// The survey metrics of a run on its scenario's path (the log's line is
/// the path segment, its d measured to that segment, arcs included).
indices::SurveyMetrics survey_metrics(const scenarios::Scenario& scenario,
                                      const simulation::RunResult& result);

/// One scheme's entry: bound statistics, lines, completion, mean |d|, the
/// per-line indices, navigation and solver, and the survey metrics.
nlohmann::json scheme_json(const std::string& name, const scenarios::Scenario& scenario,
                           const simulation::RunResult& result);

/// A JSON number printed with `format` ("%.3f"), "n/a" for null.
std::string format_optional(const nlohmann::json& value, const char* format);

/// Runs `python3 SCRIPT DIR`; false (and a message) if python3 with
/// matplotlib or the script is missing, or the script fails.
bool draw_figures(const std::string& script, const std::filesystem::path& directory);
/// The same with any arguments: `python3 SCRIPT ARGUMENTS...`.
bool draw_figures(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace mpcg::cli
