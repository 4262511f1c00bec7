// report.md: the analogs of the paper's Tables I and II, each row beside the
// paper's own values, and the chosen parameters.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "format.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/tuning/output.hpp"

namespace mpcg::tuning {

namespace {

// The approach and steady-state columns of the paper's tables.
struct PaperRow {
  double A2, chi_mean, chi_max, H2, A3_star, t_s, dr_mean, sigma;
};

// Table I (d0 = 0, beta0 = pi); its rows are taken to be in Tp order, which
// fits the text: row 5, the only one at 100, is the pick Tp = 30 s, and H2
// grows with Tp as the text says.
constexpr double kTable1Tp[6] = {1, 5, 10, 20, 30, 60};
constexpr PaperRow kTable1[6] = {{2.984, 0.039, 0.069, 0.88, 0.105, 56.5, 4.54, 77.8},
                                 {2.986, 0.038, 0.065, 0.72, 0.048, 50.8, 1.31, 86.9},
                                 {2.988, 0.038, 0.064, 0.86, 0.026, 39.8, 1.19, 92.9},
                                 {3.016, 0.037, 0.059, 0.96, 0.018, 37.0, 1.12, 97.3},
                                 {3.105, 0.036, 0.053, 1.09, 0.016, 34.0, 0.86, 100},
                                 {3.283, 0.033, 0.048, 1.21, 0.019, 38.6, 0.72, 94.5}};
// Table II: numbered as the legend of its Fig. 3 (not given in the text), not
// by rank; row 5 (100) is the pick Kd = 1, Kbeta = 5, Kdint = 0.001.
constexpr PaperRow kTable2[6] = {{3.21, 0.0334, 0.048, 1.42, 0.01, 46.0, 0.7, 94.5},
                                 {3.47, 0.0302, 0.041, 1.36, 0.0094, 47.3, 0.6, 94.9},
                                 {3.07, 0.0362, 0.056, 1.33, 0.009, 34.8, 0.9, 99.8},
                                 {3.08, 0.0358, 0.054, 1.19, 0.0133, 30.1, 0.9, 95.5},
                                 {3.09, 0.0355, 0.054, 1.22, 0.0097, 31.5, 0.8, 100},
                                 {3.04, 0.0365, 0.058, 1.45, 0.0089, 38.6, 1.1, 98.1}};

// Positions in kAllIndices of the table columns and their print formats.
constexpr std::size_t kColumns[7] = {3, 4, 5, 6, 7, 8, 9};
constexpr const char* kFormats[7] = {"%.3f", "%.4f", "%.4f", "%.3f", "%.4f", "%.2f", "%.2f"};
constexpr const char* kIndexHeader =
    "A2 [m s] | chi_mean [m/s^2] | chi_max [m/s^2] | H2 [m] | A3* [m] | t_s [s] | dr_mean [deg/s]";

std::string index_cells(const RunOutcome& outcome) {
  std::string cells;
  for (std::size_t c = 0; c < 7; ++c) {
    const std::optional<double>& value = outcome.values[kColumns[c]];
    cells += " " + (value ? format(kFormats[c], *value) : std::string("n/a")) + " |";
  }
  return cells;
}

std::string paper_cells(const PaperRow& row) {
  const double values[7] = {row.A2,      row.chi_mean, row.chi_max, row.H2,
                            row.A3_star, row.t_s,      row.dr_mean};
  std::string cells;
  for (std::size_t c = 0; c < 7; ++c) cells += " " + format(kFormats[c], values[c]) + " |";
  return cells;
}

std::string solve_cells(const RunOutcome& o) {
  return " " + format("%.2f", o.solve_median_ms) + " / " + format("%.2f", o.solve_p95_ms) + " / " +
         format("%.2f", o.solve_max_ms) + " |";
}

// The paper's initial condition of Tables I and II: d0 = 0, beta0 = +-pi.
bool paper_ic(const RunSpec& run) {
  return run.scenario.d0 == 0.0 && std::abs(std::abs(run.scenario.beta0) - kPi) < 1e-6;
}

std::string ic_text(const RunSpec& run) {
  return "d0 = " + g(run.scenario.d0) + " m, beta0 = " + format("%.5f", run.scenario.beta0) +
         " rad";
}

void write_settings(std::ostringstream& md, const TuningConfig& config) {
  const scenarios::Scenario& s = config.base;
  md << "Base scenario: " << mpc::to_string(s.mpc.model) << " prediction model, horizon mode "
     << mpc::to_string(s.mpc.horizon_mode)
     << (s.mpc.horizon_mode == mpc::HorizonMode::kAcado
             ? " (Nsteps control intervals of Tp/Nsteps, ACADO's OCP(0, Tp, Nsteps))"
             : " (Nsteps control intervals of Ts, Tc = Nsteps*Ts)")
     << ", U = " << g(s.U) << " m/s, current = (" << g(s.current.x) << ", " << g(s.current.y)
     << ") m/s, |r| <= " << g(rad_to_deg(s.r_max)) << " deg/s, " << g(s.duration)
     << " s per run, Ts = " << g(s.Ts) << " s, epsilon = " << g(s.epsilon) << " m, "
     << (s.mpc.use_dint ? "with" : "without") << " d_int, nu_hat = " << g(s.mpc.nu_hat) << " m/s, "
     << scenarios::to_string(s.vehicle) << " vehicle.\n\n";
  md << "Weights of the score: ";
  for (std::size_t j = 0; j < indices::kAllIndices.size(); ++j) {
    md << (j ? ", " : "") << indices::key(indices::kAllIndices[j]) << " " << g(config.weights[j]);
  }
  md << ". A run counts as converged when it settles in the epsilon-zone (docs/indices.md), "
     << "never gets further than " << g(config.limits.max_abs_d) << " m from the line, has at most "
     << config.limits.max_solver_failures << " failed solves and did not throw; "
     << "a run that does not is ranked below every one that does. Each initial condition is "
     << "scored as its own set (eqs. 10-12); a candidate's Sigma is the mean of its per-IC "
     << "Sigma_i,s and it is eligible only if every one of its runs converged within the "
        "bounds.\n\n";
}

void write_table1(std::ostringstream& md, const StageData& stage, const StageScores& scores,
                  std::size_t ic) {
  const StagePlan& plan = stage.plan;
  const std::vector<RunOutcome> outcomes = stage.all();
  const bool paper = paper_ic(plan.run(0, ic));
  md << "### " << ic_text(plan.run(0, ic)) << "\n\n";
  md << "| Tp [s] | Nsteps | row | " << kIndexHeader
     << " | Sigma_i,s | Sigma (all ICs) | rank | status | solve median / p95 / max [ms] |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t candidate : scores.best_per_tp(plan)) {
    const CandidateScore& c = scores.candidates[candidate];
    const RunSpec& run = plan.run(candidate, ic);
    const double tp = run.scenario.mpc.Tp;
    md << "| " << g(tp) << " | " << run.scenario.mpc.Nsteps << " | ours |"
       << index_cells(outcomes[run.index]) << " "
       << format("%.1f", scores.runs[run.index].sigma_scaled) << " | " << format("%.1f", c.sigma)
       << " | " << c.rank << " | " << outcomes[run.index].status << " |"
       << solve_cells(outcomes[run.index]) << "\n";
    for (std::size_t p = 0; paper && p < 6; ++p) {
      if (kTable1Tp[p] != tp) continue;
      md << "| " << g(tp) << " | ? | paper #" << p + 1 << " |" << paper_cells(kTable1[p]) << " "
         << format("%.1f", kTable1[p].sigma) << " | | | | |\n";
    }
  }
  md << "\n";
}

void write_ranking(std::ostringstream& md, const StageData& stage, const StageScores& scores,
                   std::size_t rows) {
  const StagePlan& plan = stage.plan;
  const bool one = plan.stage == 1;
  md << (one ? "| rank | Tp [s] | Nsteps |" : "| rank | Kd | Kbeta | Kdint |")
     << " Sigma (mean) | eligible | Sigma_i,s per IC |\n"
     << (one ? "|---|---|---|---|---|---|\n" : "|---|---|---|---|---|---|---|\n");
  const std::vector<std::size_t> order = scores.ranking();
  for (std::size_t pos = 0; pos < std::min(rows, order.size()); ++pos) {
    const CandidateScore& c = scores.candidates[order[pos]];
    const mpc::MpcSettings& m = plan.run(c.candidate, 0).scenario.mpc;
    md << "| " << c.rank << " | "
       << (one ? g(m.Tp) + " | " + std::to_string(m.Nsteps)
               : g(m.Kd) + " | " + g(m.Kbeta) + " | " + g(m.Kdint))
       << " | " << format("%.1f", c.sigma) << " | " << (c.eligible ? "yes" : "no") << " |";
    for (std::size_t ic = 0; ic < plan.initial_conditions; ++ic) {
      md << " " << format("%.1f", scores.runs[plan.run(c.candidate, ic).index].sigma_scaled);
    }
    md << " |\n";
  }
  md << "\n";
}

void write_stage1(std::ostringstream& md, const StageData& stage, const StageScores& scores) {
  md << "## Stage 1: prediction and control horizon (analog of Table I)\n\n"
     << "The kept Nsteps of each Tp is that Tp's best-ranked candidate over all initial "
     << "conditions. The paper's rows are its Table I (d0 = 0, beta0 = pi only), taken in Tp "
     << "order; it does not print their Nsteps (\"?\"). Its Sigma_i,s is scaled over its own "
     << "runs, ours over ours, so they compare only in trend.\n\n";
  for (std::size_t ic = 0; ic < stage.plan.initial_conditions; ++ic) {
    write_table1(md, stage, scores, ic);
  }
  md << "Best 10 candidates of stage 1:\n\n";
  write_ranking(md, stage, scores, 10);
}

void write_stage2(std::ostringstream& md, const StageData& stage, const StageScores& scores) {
  const StagePlan& plan = stage.plan;
  const std::vector<RunOutcome> outcomes = stage.all();
  md << "## Stage 2: cost function weights at Tp = " << g(plan.Tp) << " s, Nsteps = " << plan.Nsteps
     << " (analog of Table II)\n\n"
     << "Best 6 candidates; index values from " << ic_text(plan.run(0, 0)) << ".\n\n"
     << "| rank | Kd | Kbeta | Kdint | " << kIndexHeader
     << " | Sigma_i,s | Sigma (all ICs) | status | solve median / p95 / max [ms] |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::vector<std::size_t> order = scores.ranking();
  std::optional<std::size_t> paper_pick;
  for (std::size_t c = 0; c < order.size(); ++c) {
    const mpc::MpcSettings& m = plan.run(c, 0).scenario.mpc;
    if (m.Kd == 1.0 && m.Kbeta == 5.0 && m.Kdint == 0.001) paper_pick = c;
  }
  for (std::size_t pos = 0; pos < std::min<std::size_t>(6, order.size()); ++pos) {
    const CandidateScore& c = scores.candidates[order[pos]];
    const RunSpec& run = plan.run(c.candidate, 0);
    md << "| " << c.rank << " | " << g(run.scenario.mpc.Kd) << " | " << g(run.scenario.mpc.Kbeta)
       << " | " << g(run.scenario.mpc.Kdint) << " |" << index_cells(outcomes[run.index]) << " "
       << format("%.1f", scores.runs[run.index].sigma_scaled) << " | " << format("%.1f", c.sigma)
       << " | " << outcomes[run.index].status << " |" << solve_cells(outcomes[run.index]) << "\n";
  }
  md << "\nThe paper's Table II (rows numbered as its Fig. 3 legend, which the text does not "
     << "give; row 5 is its pick Kd = 1, Kbeta = 5, Kdint = 0.001):\n\n"
     << "| paper # | " << kIndexHeader << " | Sigma_i,s |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t p = 0; p < 6; ++p) {
    md << "| " << p + 1 << " |" << paper_cells(kTable2[p]) << " "
       << format("%.1f", kTable2[p].sigma) << " |\n";
  }
  if (paper_pick) {
    const CandidateScore& c = scores.candidates[*paper_pick];
    const RunSpec& run = plan.run(*paper_pick, 0);
    md << "\nThe paper's pick in our grid: rank " << c.rank << " of " << order.size() << ", Sigma "
       << format("%.1f", c.sigma) << ", status " << outcomes[run.index].status << ", t_s "
       << (outcomes[run.index].values[8] ? format("%.2f", *outcomes[run.index].values[8]) : "n/a")
       << " s.\n";
  }
  md << "\nBest 10 candidates of stage 2:\n\n";
  write_ranking(md, stage, scores, 10);
}

void write_chosen(std::ostringstream& md, const TuningConfig& config,
                  const TuningResults& results) {
  const scenarios::Scenario chosen = chosen_scenario(config, results);
  md << "## Chosen parameters\n\n"
     << "Tp = " << g(chosen.mpc.Tp) << " s, Nsteps = " << chosen.mpc.Nsteps
     << ", Kd = " << g(chosen.mpc.Kd) << ", Kbeta = " << g(chosen.mpc.Kbeta)
     << ", Kdint = " << g(chosen.mpc.Kdint)
     << " (best.yaml; `mpcg simulate --config best.yaml` runs it).";
  if (!results.stage1) md << " Tp and Nsteps were fixed, not tuned here.";
  if (!results.stage2) md << " Kd, Kbeta and Kdint are the base scenario's (stage 2 not run).";
  md << "\n\nThe paper chose Tp = 30 s, Nsteps = 10 (stage 1) and Kd = 1, Kbeta = 5, "
     << "Kdint = 0.001 (stage 2).\n\n";
  for (const auto* stage : {&results.stage1, &results.stage2}) {
    if (!*stage) continue;
    const StageScores scores = score_stage((*stage)->plan, (*stage)->all(), config.weights);
    if (!scores.candidates[scores.best].eligible) {
      md << "**Warning: no candidate of stage " << (*stage)->plan.stage
         << " converged from every initial condition; its pick is only the best-scoring one.**\n\n";
    }
  }
}

// The paper reports the turn-phase indices as invariant: H_par 1.46 m,
// A1 8.49 m^2, H_perp 1.17 m.
void write_turn(std::ostringstream& md, const TuningResults& results, const TuningConfig& config) {
  const StageData& stage = results.stage2 ? *results.stage2 : *results.stage1;
  const StageScores scores = score_stage(stage.plan, stage.all(), config.weights);
  const RunOutcome outcome = *stage.outcomes[stage.plan.run(scores.best, 0).index];
  auto value = [&](std::size_t j) {
    return outcome.values[j] ? format("%.2f", *outcome.values[j]) : std::string("n/a");
  };
  md << "Turn phase of the pick (" << ic_text(stage.plan.run(scores.best, 0)) << "): H_par "
     << value(0) << " m, H_perp " << value(1) << " m, A1 " << value(2)
     << " m s; the paper: 1.46, 1.17, 8.49 for every stabilising set.\n\n";
}

void write_failures(std::ostringstream& md, const StageData& stage) {
  std::map<std::string, int> counts;
  const std::vector<RunOutcome> outcomes = stage.all();
  for (const RunOutcome& o : outcomes) ++counts[o.status];
  md << "Stage " << stage.plan.stage << ": " << outcomes.size() << " runs;";
  for (const auto& [status, count] : counts) md << " " << status << " " << count << ";";
  md << "\n\n";
  int listed = 0;
  for (const RunSpec& run : stage.plan.runs) {
    const RunOutcome& o = outcomes[run.index];
    if (o.converged && !o.constraint_violated) continue;
    if (listed++ == 20) {
      md << "- ... (the rest in stage" << stage.plan.stage << ".csv)\n";
      break;
    }
    const mpc::MpcSettings& m = run.scenario.mpc;
    md << "- run " << run.index << ": Tp " << g(m.Tp) << ", Nsteps " << m.Nsteps << ", Kd "
       << g(m.Kd) << ", Kbeta " << g(m.Kbeta) << ", Kdint " << g(m.Kdint) << ", " << ic_text(run)
       << ": " << o.status << (o.error.empty() ? "" : " (" + o.error + ")") << ", "
       << o.solver_failures << " failed solves, max |d| " << format("%.2f", o.max_abs_d) << " m\n";
  }
  if (listed > 0) md << "\n";
}

// Per Nsteps: the spread of the per-run medians and the worst tails, the
// analog of the paper's Fig. 2d claim (under 5 ms for Nsteps = 10).
void write_solve_times(std::ostringstream& md, const StageData& stage) {
  std::map<int, std::vector<const RunOutcome*>> by_nsteps;
  const std::vector<RunOutcome> outcomes = stage.all();
  for (const RunSpec& run : stage.plan.runs) {
    if (outcomes[run.index].status != "error") {
      by_nsteps[run.scenario.mpc.Nsteps].push_back(&outcomes[run.index]);
    }
  }
  md << "| Nsteps | runs | median of the run medians [ms] | worst run p95 [ms] | worst solve [ms] "
        "|\n"
     << "|---|---|---|---|---|\n";
  for (auto& [nsteps, runs] : by_nsteps) {
    std::vector<double> medians;
    double p95 = 0.0;
    double worst = 0.0;
    for (const RunOutcome* o : runs) {
      medians.push_back(o->solve_median_ms);
      p95 = std::max(p95, o->solve_p95_ms);
      worst = std::max(worst, o->solve_max_ms);
    }
    std::sort(medians.begin(), medians.end());
    md << "| " << nsteps << " | " << runs.size() << " | "
       << format("%.2f", simulation::percentile(medians, 0.5)) << " | " << format("%.2f", p95)
       << " | " << format("%.2f", worst) << " |\n";
  }
  md << "\n";
}

}  // namespace

std::string report_markdown(const TuningConfig& config, const TuningResults& results) {
  std::ostringstream md;
  md << "# mpcg tune report\n\n";
  write_settings(md, config);
  write_chosen(md, config, results);
  if (results.stage1 || results.stage2) write_turn(md, results, config);
  if (results.stage1) {
    write_stage1(md, *results.stage1,
                 score_stage(results.stage1->plan, results.stage1->all(), config.weights));
  }
  if (results.stage2) {
    write_stage2(md, *results.stage2,
                 score_stage(results.stage2->plan, results.stage2->all(), config.weights));
  }
  md << "## Runs that do not count\n\n";
  if (results.stage1) write_failures(md, *results.stage1);
  if (results.stage2) write_failures(md, *results.stage2);
  md << "## Solve time per sample\n\n"
     << "Wall time of each MPC solve in the closed loop (Ipopt + MUMPS, runs in parallel on a "
     << "shared machine, so the tails include scheduling). The paper: under 5 ms for "
     << "Nsteps = 10 with ACADO on an i5-3210M.\n\n";
  if (results.stage1) write_solve_times(md, *results.stage1);
  if (results.stage2) write_solve_times(md, *results.stage2);
  return md.str();
}

}  // namespace mpcg::tuning
