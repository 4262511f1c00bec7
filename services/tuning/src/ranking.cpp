#include "mpcg/tuning/ranking.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>

namespace mpcg::tuning {

namespace {

// Scores the runs of one initial condition against each other and stores
// each result at its run's position.
void score_ic(const StagePlan& plan, const std::vector<RunOutcome>& outcomes, std::size_t ic,
              const std::array<double, indices::kIndexCount>& weights,
              std::vector<indices::ScoredRun>& scored) {
  std::vector<indices::RunIndices> set;
  std::vector<std::size_t> positions;
  for (const RunSpec& run : plan.runs) {
    if (run.ic != ic) continue;
    set.push_back(outcomes[run.index].run_indices());
    positions.push_back(run.index);
  }
  const std::vector<indices::ScoredRun> result = indices::score(set, weights);
  for (std::size_t i = 0; i < positions.size(); ++i) scored[positions[i]] = result[i];
}

std::vector<CandidateScore> combine(const StagePlan& plan, const std::vector<RunOutcome>& outcomes,
                                    const std::vector<indices::ScoredRun>& scored) {
  std::vector<CandidateScore> candidates(plan.candidates);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    candidates[c].candidate = c;
    candidates[c].eligible = true;
  }
  for (const RunSpec& run : plan.runs) {
    CandidateScore& candidate = candidates[run.candidate];
    const RunOutcome& outcome = outcomes[run.index];
    candidate.eligible = candidate.eligible && outcome.converged && !outcome.constraint_violated;
    candidate.sigma +=
        scored[run.index].sigma_scaled / static_cast<double>(plan.initial_conditions);
  }
  return candidates;
}

}  // namespace

std::vector<std::size_t> StageScores::best_per_tp(const StagePlan& plan) const {
  std::vector<double> order;
  std::map<double, std::size_t> best_of_tp;
  for (const CandidateScore& c : candidates) {
    const double tp = plan.run(c.candidate, 0).scenario.mpc.Tp;
    const auto found = best_of_tp.find(tp);
    if (found == best_of_tp.end()) {
      order.push_back(tp);
      best_of_tp[tp] = c.candidate;
    } else if (c.rank < candidates[found->second].rank) {
      found->second = c.candidate;
    }
  }
  std::vector<std::size_t> per_tp;
  for (double tp : order) per_tp.push_back(best_of_tp[tp]);
  return per_tp;
}

std::vector<std::size_t> StageScores::ranking() const {
  std::vector<std::size_t> order(candidates.size());
  for (const CandidateScore& c : candidates)
    order[static_cast<std::size_t>(c.rank - 1)] = c.candidate;
  return order;
}

StageScores score_stage(const StagePlan& plan, const std::vector<RunOutcome>& outcomes,
                        const std::array<double, indices::kIndexCount>& weights) {
  if (outcomes.size() != plan.runs.size()) {
    throw std::invalid_argument("score_stage: one outcome per run needed");
  }
  if (plan.candidates == 0) throw std::invalid_argument("score_stage: empty stage");
  StageScores scores;
  scores.runs.resize(plan.runs.size());
  for (std::size_t ic = 0; ic < plan.initial_conditions; ++ic) {
    score_ic(plan, outcomes, ic, weights, scores.runs);
  }
  scores.candidates = combine(plan, outcomes, scores.runs);
  // Same rule as indices::score: eligible first, then by score; stable.
  std::vector<std::size_t> order(plan.candidates);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto& c = scores.candidates;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (c[a].eligible != c[b].eligible) return c[a].eligible;
    return c[a].sigma > c[b].sigma;
  });
  for (std::size_t pos = 0; pos < order.size(); ++pos) {
    scores.candidates[order[pos]].rank = static_cast<int>(pos) + 1;
  }
  scores.best = order.front();
  return scores;
}

}  // namespace mpcg::tuning
