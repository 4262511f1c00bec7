// Scaling and score of a set of runs (paper eqs. 10-12, docs/indices.md).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "mpcg/indices/indices.hpp"

namespace mpcg::indices {

/// One run as the scorer sees it.
struct RunIndices {
  std::array<std::optional<double>, kIndexCount> values{};  ///< in kAllIndices order
  bool converged = true;            ///< entered and stayed in the zone, no solver failure
  bool constraint_violated = false;  ///< a hard constraint (e.g. |r_ref| bound) was violated
};

/// Builds a RunIndices from an episode's indices: converged = entered_zone &&
/// settled; constraint_violated is left false for the caller to set.
RunIndices to_run(const EpisodeIndices& episode);

struct ScoredRun {
  std::array<double, kIndexCount> scaled{};  ///< percent, eq. (10) or (11); 0 when undefined
  double sigma = 0.0;                         ///< eq. (12), before the final scaling
  double sigma_scaled = 0.0;                  ///< percent of the best sigma (eq. 11)
  int rank = 0;                               ///< 1 = best; non-converged runs rank last
};

/// Weights of 1 for every index (the paper's choice).
std::array<double, kIndexCount> all_ones();

/// Scales every index over the set:
///  smaller-is-better: 100 * min / p (100 when p = 0);
///  larger-is-better:  100 * p / max (100 when max = 0);
///  an undefined index scales to 0.
/// The min/max are taken over the runs where the index is defined.
/// sigma = sum_j w_j * scaled_j, then scaled by the largest sigma over all
/// runs (100 for every run when that largest sigma is 0). Ranks are distinct:
/// converged runs without constraint violation first, by sigma_scaled
/// descending; then the others, also by sigma_scaled descending; ties keep the
/// input order. `weights` defaults to all ones. Throws mpcg::InputError for a
/// negative or non-finite weight ("weights.H2") or index value ("runs[1].A2").
std::vector<ScoredRun> score(const std::vector<RunIndices>& runs,
                             const std::array<double, kIndexCount>& weights = all_ones());

}  // namespace mpcg::indices
