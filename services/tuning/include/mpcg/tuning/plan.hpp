// The run list of a tuning stage: every candidate (a parameter set) from every
// initial condition, in a fixed order, so that a run's index means the same
// run in every process that expands the same config (shards, merge).
#pragma once

#include <cstddef>
#include <vector>

#include "mpcg/scenario/scenario.hpp"
#include "mpcg/tuning/config.hpp"

namespace mpcg::tuning {

struct RunSpec {
  int stage = 1;
  std::size_t index = 0;      ///< position in the stage's run list
  std::size_t candidate = 0;  ///< which parameter set
  std::size_t ic = 0;         ///< which initial condition
  scenarios::Scenario scenario;
};

struct StagePlan {
  int stage = 1;
  std::size_t candidates = 0;
  std::size_t initial_conditions = 0;
  /// index = candidate * initial_conditions + ic. Stage 1: candidates by Tp,
  /// then Nsteps (Nsteps varies fastest); stage 2: by Kd, Kbeta, then Kdint.
  std::vector<RunSpec> runs;
  /// Stage 2's horizon (the stage-1 pick or the fixed one), kept so a merge
  /// re-expands the same runs. Stage 1: the base scenario's.
  double Tp = 0.0;
  int Nsteps = 0;

  /// The run of `candidate` from initial condition `ic`.
  const RunSpec& run(std::size_t candidate, std::size_t ic) const {
    return runs[candidate * initial_conditions + ic];
  }
};

/// Stage 1 over Tp x Nsteps with the base scenario's weights. Needs
/// config.stage1 (InputError "stage1" otherwise).
StagePlan plan_stage1(const TuningConfig& config);

/// Stage 2 over Kd x Kbeta x Kdint at the given horizon. Needs config.stage2.
StagePlan plan_stage2(const TuningConfig& config, double Tp, int Nsteps);

/// The horizon of stage 2 run without a stage-1 pick: stage2.Tp/Nsteps if
/// given, else the base scenario's.
void fixed_stage2_horizon(const TuningConfig& config, double& Tp, int& Nsteps);

/// The indices of `plan`'s runs that belong to `shard`, ascending.
std::vector<std::size_t> shard_indices(const StagePlan& plan, const Shard& shard);

}  // namespace mpcg::tuning
