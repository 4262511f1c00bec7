#include "mpcg/tuning/tuner.hpp"

#include <stdexcept>

#include "mpcg/common/input_error.hpp"

namespace mpcg::tuning {

bool StageData::complete() const {
  for (const auto& outcome : outcomes) {
    if (!outcome) return false;
  }
  return true;
}

std::vector<RunOutcome> StageData::all() const {
  if (!complete()) throw std::logic_error("stage " + std::to_string(plan.stage) + " is incomplete");
  std::vector<RunOutcome> list;
  list.reserve(outcomes.size());
  for (const auto& outcome : outcomes) list.push_back(*outcome);
  return list;
}

StageSelection parse_stage_selection(const std::string& text) {
  if (text == "1") return StageSelection::kStage1;
  if (text == "2") return StageSelection::kStage2;
  if (text == "both") return StageSelection::kBoth;
  throw InputError("stage", "must be 1, 2 or both, got '" + text + "'");
}

namespace {

// Runs this shard's part of a stage, but for the runs `done` already holds.
StageData run_stage(StagePlan plan, const Shard& shard, const TuneOptions& tune,
                    const std::optional<StageData>& done, const RunFunction& run) {
  StageData data;
  data.shard = shard;
  data.outcomes.resize(plan.runs.size());
  data.plan = std::move(plan);
  const bool same_plan = done && done->outcomes.size() == data.plan.runs.size() &&
                         done->plan.Tp == data.plan.Tp && done->plan.Nsteps == data.plan.Nsteps;
  std::vector<std::size_t> todo;
  std::vector<scenarios::Scenario> scenarios;
  for (std::size_t index : shard_indices(data.plan, shard)) {
    if (same_plan && done->outcomes[index]) {
      data.outcomes[index] = done->outcomes[index];
      continue;
    }
    todo.push_back(index);
    scenarios.push_back(data.plan.runs[index].scenario);
  }
  RunnerOptions options = tune.runner;
  options.label = "stage " + std::to_string(data.plan.stage);
  if (!shard.whole())
    options.label += " shard " + std::to_string(shard.k) + "/" + std::to_string(shard.n);
  if (todo.size() < shard_indices(data.plan, shard).size()) {
    options.label += " (" + std::to_string(shard_indices(data.plan, shard).size() - todo.size()) +
                     " runs resumed)";
  }
  options.on_finished = [&](std::size_t i, const RunOutcome& outcome) {
    data.outcomes[todo[i]] = outcome;
    if (tune.on_run) tune.on_run(data, todo[i], outcome);
  };
  const std::vector<RunOutcome> outcomes = run_all(scenarios, run, options);
  for (std::size_t i = 0; i < todo.size(); ++i) data.outcomes[todo[i]] = outcomes[i];
  return data;
}

void require_stage(bool present, const char* stage) {
  if (!present) throw InputError(stage, "missing from the config");
}

}  // namespace

void stage1_pick(const TuningConfig& config, const StageData& stage1, double& Tp, int& Nsteps) {
  const StageScores scores = score_stage(stage1.plan, stage1.all(), config.weights);
  // Every run of a candidate has its Tp and Nsteps; the first stands for all.
  const RunSpec& run = stage1.plan.runs[scores.best * stage1.plan.initial_conditions];
  Tp = run.scenario.mpc.Tp;
  Nsteps = run.scenario.mpc.Nsteps;
}

TuningResults tune(const TuningConfig& config, const TuneOptions& options, const RunFunction& run) {
  const bool one = options.stages != StageSelection::kStage2;
  const bool two = options.stages != StageSelection::kStage1;
  if (one) require_stage(config.stage1.has_value(), "stage1");
  if (two) require_stage(config.stage2.has_value(), "stage2");
  if (one && two && !options.shard.whole()) {
    throw InputError("shard", "needs --stage 1 or 2: stage 2 starts from the whole of stage 1");
  }
  TuningResults results;
  if (one) {
    results.stage1 =
        run_stage(plan_stage1(config), options.shard, options, options.done.stage1, run);
  } else if (options.stage1_from) {
    if (!options.stage1_from->complete()) throw InputError("stage1-from", "stage 1 is incomplete");
    results.stage1 = options.stage1_from;
  }
  if (two) {
    double tp = 0.0;
    int nsteps = 0;
    if (results.stage1) {
      stage1_pick(config, *results.stage1, tp, nsteps);
    } else {
      fixed_stage2_horizon(config, tp, nsteps);
    }
    results.stage2 = run_stage(plan_stage2(config, tp, nsteps), options.shard, options,
                               options.done.stage2, run);
  }
  return results;
}

scenarios::Scenario chosen_scenario(const TuningConfig& config, const TuningResults& results) {
  scenarios::Scenario chosen = config.base;
  if (results.stage2) {
    const StageData& stage2 = *results.stage2;
    const StageScores scores = score_stage(stage2.plan, stage2.all(), config.weights);
    const mpc::MpcSettings& pick =
        stage2.plan.runs[scores.best * stage2.plan.initial_conditions].scenario.mpc;
    chosen.mpc.Tp = pick.Tp;
    chosen.mpc.Nsteps = pick.Nsteps;
    chosen.mpc.Kd = pick.Kd;
    chosen.mpc.Kbeta = pick.Kbeta;
    chosen.mpc.Kdint = pick.Kdint;
  } else if (results.stage1) {
    stage1_pick(config, *results.stage1, chosen.mpc.Tp, chosen.mpc.Nsteps);
  }
  return chosen;
}

namespace {

std::string stage_name(const StageData& data) {
  return "stage " + std::to_string(data.plan.stage);
}

// Adds `part` to `into` (or starts it), run by run.
void merge_stage(std::optional<StageData>& into, const StageData& part) {
  if (!into) {
    into = part;
    return;
  }
  const StagePlan& a = into->plan;
  const StagePlan& b = part.plan;
  if (a.runs.size() != b.runs.size() || a.Tp != b.Tp || a.Nsteps != b.Nsteps) {
    throw InputError("merge", stage_name(part) + ": the parts were planned differently (" +
                                  "another config or another stage-1 pick)");
  }
  for (std::size_t i = 0; i < part.outcomes.size(); ++i) {
    if (!part.outcomes[i]) continue;
    std::optional<RunOutcome>& slot = into->outcomes[i];
    if (slot && *slot != *part.outcomes[i]) {
      throw InputError("merge", stage_name(part) + ": run " + std::to_string(i) +
                                    " is in two parts with different results");
    }
    slot = part.outcomes[i];
  }
}

void require_complete(const std::optional<StageData>& data) {
  if (!data) return;
  std::size_t missing = 0;
  for (const auto& outcome : data->outcomes) missing += outcome ? 0 : 1;
  if (missing > 0) {
    throw InputError("merge", stage_name(*data) + ": " + std::to_string(missing) + " of " +
                                  std::to_string(data->outcomes.size()) +
                                  " runs missing (a shard not given?)");
  }
}

}  // namespace

TuningResults merge_results(const std::vector<TuningResults>& parts) {
  TuningResults merged;
  for (const TuningResults& part : parts) {
    if (part.stage1) merge_stage(merged.stage1, *part.stage1);
    if (part.stage2) merge_stage(merged.stage2, *part.stage2);
  }
  if (!merged.stage1 && !merged.stage2) throw InputError("merge", "no stage results in the parts");
  require_complete(merged.stage1);
  require_complete(merged.stage2);
  if (merged.stage1) merged.stage1->shard = Shard{};
  if (merged.stage2) merged.stage2->shard = Shard{};
  return merged;
}

}  // namespace mpcg::tuning
