// The runs behind the figures (paper Fig. 2a-c and 3) and their logs. The
// tuner keeps no logs (they would be most of its memory), so the few runs a
// figure shows are run again: the closed loop is deterministic, so the
// logs belong to exactly the rows of the tables.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mpcg/tuning/tuner.hpp"

namespace mpcg::tuning {

struct FigureRun {
  std::string name;   ///< directory under figures/runs/
  std::string group;  ///< "stage1-ic<k>" (Fig. 2a/2b/2c) or "stage2" (Fig. 3)
  std::string label;  ///< legend text
  RunSpec spec;
};

/// Stage 1: the best-ranked candidate of each Tp, from every initial
/// condition. Stage 2: the best 6 candidates from its first initial
/// condition. Only complete stages take part.
std::vector<FigureRun> figure_runs(const TuningConfig& config, const TuningResults& results);

/// Runs them and writes directory/figures/runs/<name>/{log.csv,summary.json}
/// and directory/figures/figure_runs.json (name, group, label, stage, Tp,
/// Nsteps, Kd, Kbeta, Kdint, d0, beta0, r_max, in figure order).
void write_figure_runs(const std::filesystem::path& directory, const TuningConfig& config,
                       const TuningResults& results, const RunnerOptions& runner);

}  // namespace mpcg::tuning
