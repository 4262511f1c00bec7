#include "mpcg/tuning/plan.hpp"

#include "mpcg/common/input_error.hpp"

namespace mpcg::tuning {

namespace {

// The settings the stages tune, from the candidate: a mission's own keys
// set its environment, never these.
void with_tuned_settings(scenarios::Scenario& mission, const scenarios::Scenario& candidate) {
  mission.mpc.Tp = candidate.mpc.Tp;
  mission.mpc.Nsteps = candidate.mpc.Nsteps;
  mission.mpc.Kd = candidate.mpc.Kd;
  mission.mpc.Kbeta = candidate.mpc.Kbeta;
  mission.mpc.Kdint = candidate.mpc.Kdint;
}

// Appends one candidate's runs, one per initial condition.
void add_candidate(StagePlan& plan, const scenarios::Scenario& candidate,
                   const std::vector<InitialCondition>& ics) {
  for (std::size_t ic = 0; ic < ics.size(); ++ic) {
    RunSpec run;
    run.stage = plan.stage;
    run.index = plan.runs.size();
    run.candidate = plan.candidates;
    run.ic = ic;
    if (ics[ic].mission) {
      run.scenario = *ics[ic].mission;
      with_tuned_settings(run.scenario, candidate);
    } else {
      run.scenario = candidate;
      run.scenario.d0 = ics[ic].d0;
      run.scenario.beta0 = ics[ic].beta0;
    }
    plan.runs.push_back(run);
  }
  ++plan.candidates;
}

}  // namespace

StagePlan plan_stage1(const TuningConfig& config) {
  if (!config.stage1) throw InputError("stage1", "missing from the config");
  const Stage1Grid& grid = *config.stage1;
  StagePlan plan;
  plan.stage = 1;
  plan.initial_conditions = grid.initial_conditions.size();
  plan.Tp = config.base.mpc.Tp;
  plan.Nsteps = config.base.mpc.Nsteps;
  for (double tp : grid.Tp) {
    for (int nsteps : grid.Nsteps) {
      scenarios::Scenario candidate = config.base;
      candidate.mpc.Tp = tp;
      candidate.mpc.Nsteps = nsteps;
      add_candidate(plan, candidate, grid.initial_conditions);
    }
  }
  return plan;
}

StagePlan plan_stage2(const TuningConfig& config, double Tp, int Nsteps) {
  if (!config.stage2) throw InputError("stage2", "missing from the config");
  const Stage2Grid& grid = *config.stage2;
  StagePlan plan;
  plan.stage = 2;
  plan.initial_conditions = grid.initial_conditions.size();
  plan.Tp = Tp;
  plan.Nsteps = Nsteps;
  for (double kd : grid.Kd) {
    for (double kbeta : grid.Kbeta) {
      for (double kdint : grid.Kdint) {
        scenarios::Scenario candidate = config.base;
        candidate.mpc.Tp = Tp;
        candidate.mpc.Nsteps = Nsteps;
        candidate.mpc.Kd = kd;
        candidate.mpc.Kbeta = kbeta;
        candidate.mpc.Kdint = kdint;
        add_candidate(plan, candidate, grid.initial_conditions);
      }
    }
  }
  return plan;
}

void fixed_stage2_horizon(const TuningConfig& config, double& Tp, int& Nsteps) {
  Tp = config.base.mpc.Tp;
  Nsteps = config.base.mpc.Nsteps;
  if (config.stage2 && config.stage2->Tp) Tp = *config.stage2->Tp;
  if (config.stage2 && config.stage2->Nsteps) Nsteps = *config.stage2->Nsteps;
}

std::vector<std::size_t> shard_indices(const StagePlan& plan, const Shard& shard) {
  std::vector<std::size_t> indices;
  for (const RunSpec& run : plan.runs) {
    if (shard.contains(run.index)) indices.push_back(run.index);
  }
  return indices;
}

}  // namespace mpcg::tuning
