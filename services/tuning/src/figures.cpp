#include "mpcg/tuning/figures.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "format.hpp"
#include "mpcg/simulation/run_output.hpp"

namespace mpcg::tuning {

namespace {

void add_stage1(const TuningConfig& config, const StageData& stage, std::vector<FigureRun>& runs) {
  const StageScores scores = score_stage(stage.plan, stage.all(), config.weights);
  for (std::size_t ic = 0; ic < stage.plan.initial_conditions; ++ic) {
    for (std::size_t candidate : scores.best_per_tp(stage.plan)) {
      const RunSpec& spec = stage.plan.run(candidate, ic);
      const mpc::MpcSettings& m = spec.scenario.mpc;
      runs.push_back({"s1-ic" + std::to_string(ic) + "-run" + std::to_string(spec.index),
                      "stage1-ic" + std::to_string(ic),
                      "Tp = " + g(m.Tp) + " s, Nsteps = " + std::to_string(m.Nsteps), spec});
    }
  }
}

void add_stage2(const TuningConfig& config, const StageData& stage, std::vector<FigureRun>& runs) {
  const StageScores scores = score_stage(stage.plan, stage.all(), config.weights);
  const std::vector<std::size_t> order = scores.ranking();
  for (std::size_t pos = 0; pos < std::min<std::size_t>(6, order.size()); ++pos) {
    const RunSpec& spec = stage.plan.run(order[pos], 0);
    const mpc::MpcSettings& m = spec.scenario.mpc;
    runs.push_back({"s2-run" + std::to_string(spec.index), "stage2",
                    "#" + std::to_string(pos + 1) + ": Kd = " + g(m.Kd) +
                        ", Kbeta = " + g(m.Kbeta) + ", Kdint = " + g(m.Kdint),
                    spec});
  }
}

nlohmann::json index_json(const FigureRun& run) {
  const scenarios::Scenario& s = run.spec.scenario;
  return {{"name", run.name},     {"group", run.group},
          {"label", run.label},   {"stage", run.spec.stage},
          {"Tp", s.mpc.Tp},       {"Nsteps", s.mpc.Nsteps},
          {"Kd", s.mpc.Kd},       {"Kbeta", s.mpc.Kbeta},
          {"Kdint", s.mpc.Kdint}, {"d0", s.d0},
          {"beta0", s.beta0},     {"r_max", s.r_max}};
}

}  // namespace

std::vector<FigureRun> figure_runs(const TuningConfig& config, const TuningResults& results) {
  std::vector<FigureRun> runs;
  if (results.stage1 && results.stage1->complete()) add_stage1(config, *results.stage1, runs);
  if (results.stage2 && results.stage2->complete()) add_stage2(config, *results.stage2, runs);
  return runs;
}

void write_figure_runs(const std::filesystem::path& directory, const TuningConfig& config,
                       const TuningResults& results, const RunnerOptions& runner) {
  const std::vector<FigureRun> runs = figure_runs(config, results);
  const std::filesystem::path root = directory / "figures";
  std::filesystem::create_directories(root / "runs");
  std::vector<scenarios::Scenario> scenarios;
  nlohmann::json index = nlohmann::json::array();
  for (const FigureRun& run : runs) {
    scenarios.push_back(run.spec.scenario);
    index.push_back(index_json(run));
  }
  // Each worker writes its own run's directory; the outcome is not needed.
  const Limits limits = config.limits;
  const Objective objective = config.objective;
  const IndexedRunFunction run_and_log = [&](std::size_t i, const scenarios::Scenario& s) {
    const simulation::RunResult result = simulation::run_closed_loop(s);
    simulation::write_run(root / "runs" / runs[i].name, s, result);
    return classify(s, result, limits, objective);
  };
  RunnerOptions options = runner;
  options.label = "figure runs";
  for (const RunOutcome& outcome : run_all_indexed(scenarios, run_and_log, options)) {
    if (outcome.status == "error") throw std::runtime_error("figure run failed: " + outcome.error);
  }
  std::ofstream out(root / "figure_runs.json");
  out << index.dump(1) << '\n';
  if (!out) throw std::runtime_error("cannot write " + (root / "figure_runs.json").string());
}

}  // namespace mpcg::tuning
