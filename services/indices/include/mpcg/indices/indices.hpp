// Line-following performance indices of one episode (docs/indices.md).
//
// An episode starts at a run's start or at a switch to a new line and holds
// one sample per Ts. Phases: turn [t0, t1], approach [t1, t2], settling
// [t2, end]. Every definition is the one in docs/indices.md.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace mpcg::indices {

/// One logged sample of an episode, SI units.
struct Sample {
  double t = 0.0;      ///< s
  double s = 0.0;      ///< m, along-track position on the episode's line
  double d = 0.0;      ///< m, cross-track error (positive to the left of the line)
  double r_ref = 0.0;  ///< rad/s, commanded yaw rate
  double r = 0.0;      ///< rad/s, actual yaw rate
};

struct IndexOptions {
  double epsilon = 0.1;         ///< m, the steady-state zone
  double yaw_rate_bound = 0.0;  ///< rad/s, for frac_over_bound; 0 = not counted
};

/// The ten scored indices, in the order of the paper's tables.
enum class Index { kHPar, kHPerp, kA1, kA2, kChiMean, kChiMax, kH2, kA3Star, kTs, kDrMean };
inline constexpr int kIndexCount = 10;
inline constexpr std::array<Index, kIndexCount> kAllIndices = {
    Index::kHPar,   Index::kHPerp, Index::kA1,     Index::kA2, Index::kChiMean,
    Index::kChiMax, Index::kH2,    Index::kA3Star, Index::kTs, Index::kDrMean};

/// The key used in JSON and CSV output: "H_par", "H_perp", "A1", "A2",
/// "chi_mean", "chi_max", "H2", "A3_star", "t_s", "dr_mean".
const char* key(Index index);
/// True when a larger value is better (chi_mean, chi_max).
bool larger_is_better(Index index);

struct EpisodeIndices {
  // Scored indices; std::nullopt where the index is not defined for the episode.
  std::optional<double> H_par;     ///< m
  std::optional<double> H_perp;    ///< m
  std::optional<double> A1;        ///< m s
  std::optional<double> A2;        ///< m s
  std::optional<double> chi_mean;  ///< m/s^2
  std::optional<double> chi_max;   ///< m/s^2
  std::optional<double> H2;        ///< m
  std::optional<double> A3_star;   ///< m
  std::optional<double> t_s;       ///< s
  std::optional<double> dr_mean;   ///< deg/s

  // Reported, not scored.
  std::optional<double> t1;             ///< s, end of the turn phase; none if it never ends
  std::optional<double> t2;             ///< s, first entry into the zone at or after t1
  std::optional<double> approach_rate;  ///< m/s, (|d(t1)| - |d(t2)|) / (t2 - t1)
  std::optional<double> dr_step_mean;   ///< deg/s, mean |r_ref[k] - r_ref[k-1]| on [t1, end]
  double max_abs_r_ref_deg = 0.0;       ///< deg/s, whole episode
  double max_abs_r_deg = 0.0;           ///< deg/s, actual yaw rate, whole episode
  double frac_over_bound = 0.0;         ///< fraction of samples with |r| > bound
  bool entered_zone = false;            ///< reached |d| <= epsilon at or after t1 (t2 defined)
  bool settled = false;                 ///< entered the zone and ends inside it (t_s defined)

  /// The value of one scored index.
  std::optional<double> get(Index index) const;
};

/// Computes every index of one episode (degenerate cases: docs/indices.md).
/// Throws mpcg::InputError, naming the field ("episode", "episode[3].d",
/// "options.epsilon"), for fewer than two samples, non-increasing times,
/// non-finite values, epsilon <= 0 or a negative yaw_rate_bound.
EpisodeIndices compute_indices(const std::vector<Sample>& episode,
                               const IndexOptions& options = {});

}  // namespace mpcg::indices
