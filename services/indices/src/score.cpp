// Scaling and score of a set of runs (paper eqs. 10-12). Definitions and edge
// cases: docs/indices.md, "Scaling and score".
#include "mpcg/indices/score.hpp"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::indices {

RunIndices to_run(const EpisodeIndices& episode) {
  RunIndices run;
  for (std::size_t j = 0; j < kAllIndices.size(); ++j) run.values[j] = episode.get(kAllIndices[j]);
  run.converged = episode.entered_zone && episode.settled;
  // The episode knows of no hard constraint; the caller sets the flag.
  run.constraint_violated = false;
  return run;
}

std::array<double, kIndexCount> all_ones() {
  std::array<double, kIndexCount> weights{};
  weights.fill(1.0);
  return weights;
}

namespace {

// Every index is a magnitude (>= 0) by construction; anything else would make
// min/p and p/max meaningless, so it is rejected rather than scored.
void validate(const std::vector<RunIndices>& runs, const std::array<double, kIndexCount>& weights) {
  for (std::size_t j = 0; j < kAllIndices.size(); ++j) {
    require_non_negative(std::string("weights.") + key(kAllIndices[j]), weights[j]);
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (std::size_t j = 0; j < kAllIndices.size(); ++j) {
      if (!runs[i].values[j]) continue;
      require_non_negative("runs[" + std::to_string(i) + "]." + key(kAllIndices[j]),
                           *runs[i].values[j]);
    }
  }
}

// The reference of index j over the runs where it is defined: the minimum for
// smaller-is-better, the maximum for larger-is-better. Empty if no run has it.
std::optional<double> reference(const std::vector<RunIndices>& runs, std::size_t j) {
  const bool larger = larger_is_better(kAllIndices[j]);
  std::optional<double> best;
  for (const RunIndices& run : runs) {
    const std::optional<double>& p = run.values[j];
    if (!p) continue;
    if (!best || (larger ? *p > *best : *p < *best)) best = *p;
  }
  return best;
}

// Eq. (10) for smaller-is-better, eq. (11) for larger-is-better, in percent.
double scale(double p, double ref, bool larger) {
  if (larger) return ref == 0.0 ? 100.0 : 100.0 * p / ref;
  return p == 0.0 ? 100.0 : 100.0 * ref / p;
}

bool eligible(const RunIndices& run) {
  return run.converged && !run.constraint_violated;
}

// Eligible runs first, then by sigma_scaled descending; stable, so ties keep
// the input order.
void assign_ranks(const std::vector<RunIndices>& runs, std::vector<ScoredRun>& scored) {
  std::vector<std::size_t> order(runs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (eligible(runs[a]) != eligible(runs[b])) return eligible(runs[a]);
    return scored[a].sigma_scaled > scored[b].sigma_scaled;
  });
  for (std::size_t pos = 0; pos < order.size(); ++pos) {
    scored[order[pos]].rank = static_cast<int>(pos) + 1;
  }
}

}  // namespace

std::vector<ScoredRun> score(const std::vector<RunIndices>& runs,
                             const std::array<double, kIndexCount>& weights) {
  validate(runs, weights);
  std::vector<ScoredRun> scored(runs.size());
  for (std::size_t j = 0; j < kAllIndices.size(); ++j) {
    const std::optional<double> ref = reference(runs, j);
    const bool larger = larger_is_better(kAllIndices[j]);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::optional<double>& p = runs[i].values[j];
      scored[i].scaled[j] = p ? scale(*p, *ref, larger) : 0.0;  // p defined => ref defined
      scored[i].sigma += weights[j] * scored[i].scaled[j];
    }
  }
  double best = 0.0;
  for (const ScoredRun& run : scored) best = std::max(best, run.sigma);
  // Eq. (11) applied to sigma, with the same "max = 0 gives 100" rule.
  for (ScoredRun& run : scored) run.sigma_scaled = best == 0.0 ? 100.0 : 100.0 * run.sigma / best;
  assign_ranks(runs, scored);
  return scored;
}

}  // namespace mpcg::indices
