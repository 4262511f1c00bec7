// Scoring of one tuning stage. Each initial condition is its own set in the
// sense of the paper's eqs. (10)-(12): the runs from d0 = 0 are scaled
// against each other, the runs from d0 = 5 m against each other. A
// candidate (one parameter set) then scores the mean of its per-IC
// sigma_scaled, and is eligible only if it converged, within the bounds,
// from every initial condition (the paper's condition that the pick
// stabilises both d0 = 0 and d0 = 5 m).
#pragma once

#include <cstddef>
#include <vector>

#include "mpcg/indices/score.hpp"
#include "mpcg/tuning/plan.hpp"
#include "mpcg/tuning/runner.hpp"

namespace mpcg::tuning {

struct CandidateScore {
  std::size_t candidate = 0;
  bool eligible = false;  ///< every run converged without a constraint violation
  double sigma = 0.0;     ///< mean over the ICs of the runs' sigma_scaled, percent
  int rank = 0;           ///< 1 = best; eligible candidates first, ties keep grid order
};

struct StageScores {
  std::vector<indices::ScoredRun> runs;    ///< per run (plan order), scored within its IC
  std::vector<CandidateScore> candidates;  ///< per candidate (plan order)
  std::size_t best = 0;                    ///< the candidate ranked 1
  /// Candidates in rank order.
  std::vector<std::size_t> ranking() const;
  /// Stage 1: the best-ranked candidate of each Tp, in the grid's Tp order.
  std::vector<std::size_t> best_per_tp(const StagePlan& plan) const;
};

/// Scores a complete stage: outcomes[i] belongs to plan.runs[i]. Throws
/// std::invalid_argument if the sizes differ or the plan is empty.
StageScores score_stage(const StagePlan& plan, const std::vector<RunOutcome>& outcomes,
                        const std::array<double, indices::kIndexCount>& weights);

}  // namespace mpcg::tuning
