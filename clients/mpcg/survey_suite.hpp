// A suite of scenarios for `mpcg compare --suite FILE.yaml` (docs/survey.md):
// a base scenario in the keys of `mpcg simulate --config`, and axes of named
// variants whose cross product gives the scenarios.
//
//   description: text
//   schemes: [mpc, ilos, los, lcf]         # optional
//   base: {turn-radius: 5, U: 0.5, ...}    # any scenario key
//   axes:
//     vehicle: {kinematic: {vehicle: kinematic}, dynamic: {vehicle: dynamic}}
//     current: {c0: {current-x: 0}, c0.1-90: {current-y: 0.1}}
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mpcg/scenario/scenario.hpp"
#include "mpcg/scenario/scenario_config.hpp"

namespace mpcg::cli {

struct SuiteScenario {
  std::string name;  ///< the variants' labels joined by '_' ("base" without axes)
  std::vector<std::pair<std::string, std::string>> labels;  ///< axis, variant
  scenarios::Scenario scenario;
};

struct Suite {
  std::string description;
  std::vector<std::string> schemes;      ///< empty: the caller's default
  std::vector<std::string> axes;         ///< in file order
  std::vector<SuiteScenario> scenarios;  ///< the cross product, the last axis fastest
};

/// Reads and expands a suite; `overrides` (the command line's scenario flags)
/// go on top of every scenario, which is then validated. Throws
/// mpcg::InputError naming the key ("axes.current.c0.1-90", "current-x",
/// "turn-radius") for anything unknown or bad.
Suite load_suite(const std::filesystem::path& file, const scenarios::ScenarioOptions& overrides);

}  // namespace mpcg::cli
