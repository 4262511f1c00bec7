// The two-stage tuning of the paper (section IV.B-C): stage 1 over Tp x
// Nsteps, stage 2 over Kd x Kbeta x Kdint at the stage-1 pick, either stage
// alone, whole or one shard of it, and the merge of shards.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/tuning/config.hpp"
#include "mpcg/tuning/plan.hpp"
#include "mpcg/tuning/ranking.hpp"
#include "mpcg/tuning/runner.hpp"

namespace mpcg::tuning {

/// The runs of one stage done so far: all of them, or one shard's.
struct StageData {
  StagePlan plan;
  Shard shard;  ///< the slice these outcomes came from (1/1 when whole or merged)
  std::vector<std::optional<RunOutcome>> outcomes;  ///< one slot per plan run

  /// Every run has its outcome.
  bool complete() const;
  /// The outcomes in plan order; throws std::logic_error unless complete().
  std::vector<RunOutcome> all() const;
};

struct TuningResults {
  std::optional<StageData> stage1;
  std::optional<StageData> stage2;
};

enum class StageSelection { kStage1, kStage2, kBoth };

/// "1", "2" or "both" (InputError "stage").
StageSelection parse_stage_selection(const std::string& text);

struct TuneOptions {
  StageSelection stages = StageSelection::kBoth;
  Shard shard;
  RunnerOptions runner;
  /// A complete stage 1 (e.g. merged shards) whose pick sets stage 2's
  /// horizon when only stage 2 runs; it is carried into the results.
  std::optional<StageData> stage1_from;
  /// Runs already done (an interrupted tuning's, read back by
  /// read_journal): only the others run; stage 2's count only if planned at
  /// the same horizon.
  TuningResults done;
  /// Called as each run finishes (stage 1 or 2, plan index, outcome).
  std::function<void(const StageData& stage, std::size_t run, const RunOutcome&)> on_run;
};

/// Runs the selected stages. Throws mpcg::InputError for a selection the
/// config cannot serve ("stage1"/"stage2" missing) or a shard of both stages
/// ("shard": stage 2 needs the whole of stage 1 first).
TuningResults tune(const TuningConfig& config, const TuneOptions& options, const RunFunction& run);

/// The stage-1 pick (Tp, Nsteps) of a complete stage 1.
void stage1_pick(const TuningConfig& config, const StageData& stage1, double& Tp, int& Nsteps);

/// The chosen scenario: the base with the picks of the complete stages (the
/// horizon from stage 2's plan when stage 2 ran, else stage 1's pick), from
/// the base scenario's initial condition.
scenarios::Scenario chosen_scenario(const TuningConfig& config, const TuningResults& results);

/// Combines shard results of the same config. Each stage present in any part
/// must be complete after the merge; a run present twice must have equal
/// outcomes. Throws mpcg::InputError ("merge") otherwise.
TuningResults merge_results(const std::vector<TuningResults>& parts);

}  // namespace mpcg::tuning
