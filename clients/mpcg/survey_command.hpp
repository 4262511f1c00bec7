// mpcg compare --suite FILE.yaml: every scheme on every scenario of a suite
// (docs/survey.md), in worker processes; writes survey.json, report.md and
// the figure of the paths.
#pragma once

#include <string>
#include <vector>

#include "mpcg/scenario/scenario_config.hpp"

namespace mpcg::cli {

struct SurveyRequest {
  std::string suite_file;
  std::string out;
  std::vector<std::string> schemes;  ///< empty: the suite's, else mpc ilos los lcf
  int jobs = 0;                      ///< worker processes; 0 = every core
  bool logs = false;                 ///< also write every run's full log.csv
  bool no_plots = false;
  std::string plot_script;
};

/// Runs the suite; the scenario flags in `overrides` go on top of every
/// scenario. Nothing is written before the whole suite has been read and
/// checked (mpcg::InputError otherwise). Returns the exit status.
int run_survey(const SurveyRequest& request, const scenarios::ScenarioOptions& overrides);

}  // namespace mpcg::cli
