// The tuning configuration: a base scenario and the grids of the paper's two
// tuning stages (section IV.B-C, docs/scenarios.md), read from YAML.
//
//   scenario:            # any setting `mpcg simulate --config` accepts
//     Tp: 30
//     duration: 120
//   stage1:              # Tp x Nsteps, every candidate run from every IC
//     Tp: [1, 5, 10, 20, 30, 60]
//     Nsteps: [1, 5, 10, 15, 20]
//     initial_conditions: [{d0: 0, beta0: 3.141592653589793}, {d0: 5, beta0: ...}]
//   stage2:              # Kd x Kbeta x Kdint at the stage-1 pick
//     Kd: [...]
//     Kbeta: [...]
//     Kdint: [...]
//     initial_conditions: [...]  # optional: the scenario's d0, beta0
//     scenarios: [{current-x: 0.1, navigation: gps}, ...]  # or: missions,
//                                # each the base scenario with these keys
//     Tp: 30                     # optional: the horizon of stage 2 run alone
//     Nsteps: 10                 #   (default: the scenario's Tp, Nsteps)
//   objective: mission   # optional: first-leg (the paper's, default) | mission
//   weights: {H2: 2}     # optional, per index key; the others stay 1
//   limits: {max_abs_d: 100, max_solver_failures: 0}  # optional
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/indices/score.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace mpcg::tuning {

/// The controller model's initial state of one run (d_int0 = 0), or a whole
/// mission scenario to run every candidate on.
struct InitialCondition {
  double d0 = 0.0;     ///< m
  double beta0 = kPi;  ///< rad
  /// A `scenarios:` entry: the base scenario with the entry's keys (the
  /// candidate's tuned settings still override it); d0 and beta0 are its own.
  std::optional<scenarios::Scenario> mission;
};

/// What a run is graded on.
enum class Objective {
  /// The paper's: the indices of the run's first line (section IV).
  kFirstLeg,
  /// A survey's: every index averaged over all of the mission's legs and
  /// arcs, and converged only if the mission completes with every leg settled.
  kMission,
};

struct Stage1Grid {
  std::vector<double> Tp;
  std::vector<int> Nsteps;
  std::vector<InitialCondition> initial_conditions;
};

struct Stage2Grid {
  std::vector<double> Kd;
  std::vector<double> Kbeta;
  std::vector<double> Kdint;
  std::vector<InitialCondition> initial_conditions;
  /// The horizon stage 2 uses when run without a stage-1 pick.
  std::optional<double> Tp;
  std::optional<int> Nsteps;
};

/// When a finished run still counts as not converged.
struct Limits {
  /// m: a run that ever gets this far from the line has diverged. The
  /// paper's scenario cannot get further than (U + |current|) * duration.
  double max_abs_d = 100.0;
  /// Samples whose solve did not succeed; more than this and the run is
  /// not trusted (its response came partly from the fallback law).
  int max_solver_failures = 0;
};

struct TuningConfig {
  scenarios::Scenario base;  ///< defaults overlaid with the `scenario:` mapping
  std::optional<Stage1Grid> stage1;
  std::optional<Stage2Grid> stage2;
  std::array<double, indices::kIndexCount> weights = indices::all_ones();
  Limits limits;
  Objective objective = Objective::kFirstLeg;
};

/// Applies a YAML mapping of scenario settings. The key table lives with the
/// command line (clients/mpcg/scenario_config), which this library cannot
/// depend on, so the caller passes it in.
using ScenarioLoader = std::function<void(scenarios::Scenario&, const YAML::Node&)>;

/// Parses a whole tuning config. Throws mpcg::InputError naming the key in
/// dotted form: "stage1.Tp[2]", "stage2.initial_conditions[0].d0",
/// "scenario.Tp", "weights.H2", "limits.max_abs_d".
TuningConfig parse_tuning_config(const YAML::Node& root, const ScenarioLoader& load_scenario);

/// Parses the text of a config file; `source` (its name) goes into YAML
/// syntax errors, reported under "config".
TuningConfig parse_tuning_yaml(const std::string& text, const std::string& source,
                               const ScenarioLoader& load_scenario);

/// One slice of a stage's run list: run i belongs to shard K of N when
/// i % N == K - 1 (round robin, so every shard gets a mix of long and short
/// horizons).
struct Shard {
  int k = 1;
  int n = 1;
  bool whole() const { return n == 1; }
  bool contains(std::size_t index) const {
    return static_cast<int>(index % static_cast<std::size_t>(n)) == k - 1;
  }
};

/// Parses "K/N" with 1 <= K <= N (InputError "shard").
Shard parse_shard(const std::string& text);

}  // namespace mpcg::tuning
