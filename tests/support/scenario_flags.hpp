// Test helper: a scenario from command-line flags, parsed through
// ScenarioOptions as the commands parse them.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

#include "mpcg/scenario/scenario_config.hpp"

namespace mpcg::test {

/// `mpcg simulate ARGS...` as a Scenario (throws what the command would).
inline scenarios::Scenario scenario_from_flags(std::vector<std::string> args) {
  CLI::App app;
  scenarios::ScenarioOptions options;
  options.add_to(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app.parse(args);
  return options.build();
}

}  // namespace mpcg::test
