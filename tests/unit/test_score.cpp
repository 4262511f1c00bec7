// Scaling, score and ranking of hand-made run sets (paper eqs. 10-12,
// docs/indices.md "Scaling and score"); expected values worked out in comments.
#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/common/input_error.hpp"
#include "mpcg/indices/score.hpp"

namespace mpcg::indices {
namespace {

constexpr double kTol = 1e-9;
constexpr std::optional<double> kNone = std::nullopt;

RunIndices make_run(const std::array<std::optional<double>, kIndexCount>& values,
                    bool converged = true, bool violated = false) {
  RunIndices run;
  run.values = values;
  run.converged = converged;
  run.constraint_violated = violated;
  return run;
}

std::size_t pos(Index index) {
  return static_cast<std::size_t>(index);
}

// Three runs, weights 1. Columns: H_par H_perp A1 A2 chi_mean chi_max H2 A3_star t_s dr_mean
//   A (converged)     1    2    4  3   0.1  0.2  0    0.02 30 2
//   B (converged)     2    1    8  6   0.2  0.1  0.5  0.01 40 4
//   C (not converged) 0.5  0.5  2  1.5 0.4  0.4  -    -    -  1
// Scaled (min/p * 100 or p/max * 100; undefined -> 0):
//   A  50  25  50  50  25  50  100 (p = 0)  50   100  50 -> sigma 550
//   B  25  50  25  25  50  25    0 (min 0)  100   75  25 -> sigma 400
//   C 100 100 100 100 100 100    0          0     0  100 -> sigma 700
// sigma_scaled = 100 * sigma / 700: A 78.571.., B 57.142.., C 100.
// Ranks: C has the best score but did not converge, so A 1, B 2, C 3.
TEST(Score, ThreeRunsWithAZeroIndexAndANonConvergedRun) {
  const std::vector<RunIndices> runs = {
      make_run({1.0, 2.0, 4.0, 3.0, 0.1, 0.2, 0.0, 0.02, 30.0, 2.0}),
      make_run({2.0, 1.0, 8.0, 6.0, 0.2, 0.1, 0.5, 0.01, 40.0, 4.0}),
      make_run({0.5, 0.5, 2.0, 1.5, 0.4, 0.4, kNone, kNone, kNone, 1.0}, false),
  };
  const std::vector<ScoredRun> scored = score(runs);
  ASSERT_EQ(scored.size(), 3u);
  const std::array<double, kIndexCount> a = {50, 25, 50, 50, 25, 50, 100, 50, 100, 50};
  const std::array<double, kIndexCount> b = {25, 50, 25, 25, 50, 25, 0, 100, 75, 25};
  const std::array<double, kIndexCount> c = {100, 100, 100, 100, 100, 100, 0, 0, 0, 100};
  for (std::size_t j = 0; j < kAllIndices.size(); ++j) {
    EXPECT_NEAR(scored[0].scaled[j], a[j], kTol) << key(kAllIndices[j]);
    EXPECT_NEAR(scored[1].scaled[j], b[j], kTol) << key(kAllIndices[j]);
    EXPECT_NEAR(scored[2].scaled[j], c[j], kTol) << key(kAllIndices[j]);
  }
  EXPECT_NEAR(scored[0].sigma, 550.0, kTol);
  EXPECT_NEAR(scored[1].sigma, 400.0, kTol);
  EXPECT_NEAR(scored[2].sigma, 700.0, kTol);
  EXPECT_NEAR(scored[0].sigma_scaled, 100.0 * 550.0 / 700.0, kTol);
  EXPECT_NEAR(scored[1].sigma_scaled, 100.0 * 400.0 / 700.0, kTol);
  EXPECT_NEAR(scored[2].sigma_scaled, 100.0, kTol);
  EXPECT_EQ(scored[0].rank, 1);
  EXPECT_EQ(scored[1].rank, 2);
  EXPECT_EQ(scored[2].rank, 3);
}

// Weights: only t_s (weight 2) and chi_mean (weight 0.5) count.
//   t_s 30, 40: scaled 100, 75 -> 200, 150.
//   chi_mean 0.1, 0.2: scaled 50, 100 -> 25, 50.
//   sigma 225, 200; scaled 100, 88.888..
TEST(Score, UsesTheWeights) {
  std::array<double, kIndexCount> weights{};
  weights[pos(Index::kTs)] = 2.0;
  weights[pos(Index::kChiMean)] = 0.5;
  const std::vector<RunIndices> runs = {
      make_run({1.0, 1.0, 1.0, 1.0, 0.1, 1.0, 1.0, 1.0, 30.0, 1.0}),
      make_run({1.0, 1.0, 1.0, 1.0, 0.2, 1.0, 1.0, 1.0, 40.0, 1.0}),
  };
  const std::vector<ScoredRun> scored = score(runs, weights);
  EXPECT_NEAR(scored[0].sigma, 225.0, kTol);
  EXPECT_NEAR(scored[1].sigma, 200.0, kTol);
  EXPECT_NEAR(scored[1].sigma_scaled, 100.0 * 200.0 / 225.0, kTol);
  EXPECT_EQ(scored[0].rank, 1);
  EXPECT_EQ(scored[1].rank, 2);
}

// Larger-is-better with every value 0: max = 0, everyone gets 100.
// Smaller-is-better with every value 0: p = 0, everyone gets 100.
TEST(Score, AllZeroIndicesScaleTo100) {
  std::array<std::optional<double>, kIndexCount> zeros{};
  zeros.fill(0.0);
  const std::vector<ScoredRun> scored = score({make_run(zeros), make_run(zeros)});
  for (const ScoredRun& run : scored) {
    for (double value : run.scaled) EXPECT_DOUBLE_EQ(value, 100.0);
    EXPECT_DOUBLE_EQ(run.sigma, 1000.0);
    EXPECT_DOUBLE_EQ(run.sigma_scaled, 100.0);
  }
}

// Nothing defined anywhere: every scaled value 0, sigma 0, and sigma_scaled
// follows the "max = 0 gives 100" rule of eq. (11).
TEST(Score, NothingDefined) {
  const std::vector<ScoredRun> scored = score({RunIndices{}, RunIndices{}});
  for (const ScoredRun& run : scored) {
    EXPECT_DOUBLE_EQ(run.sigma, 0.0);
    EXPECT_DOUBLE_EQ(run.sigma_scaled, 100.0);
  }
  EXPECT_EQ(scored[0].rank, 1);
  EXPECT_EQ(scored[1].rank, 2);
}

// The min is taken over the runs where the index is defined only: t_s of the
// second run (20) is the reference even though the first has none.
TEST(Score, ReferenceIgnoresUndefinedValues) {
  std::array<std::optional<double>, kIndexCount> first{};
  std::array<std::optional<double>, kIndexCount> second{};
  second[pos(Index::kTs)] = 20.0;
  std::array<std::optional<double>, kIndexCount> third{};
  third[pos(Index::kTs)] = 40.0;
  const std::vector<ScoredRun> scored = score({make_run(first), make_run(second), make_run(third)});
  EXPECT_DOUBLE_EQ(scored[0].scaled[pos(Index::kTs)], 0.0);
  EXPECT_DOUBLE_EQ(scored[1].scaled[pos(Index::kTs)], 100.0);
  EXPECT_DOUBLE_EQ(scored[2].scaled[pos(Index::kTs)], 50.0);
}

// Ranking, with only t_s defined (sigma = scaled t_s):
//   0: t_s 10, constraint violated       -> sigma 100, ineligible
//   1: t_s 20, ok                        -> sigma 50
//   2: t_s 40, ok                        -> sigma 25
//   3: t_s 20, ok (tie with run 1)       -> sigma 50
//   4: t_s 40, not converged             -> sigma 25, ineligible
// Eligible by score, ties in input order: 1, 3, 2; then ineligible by score:
// 0, 4.
TEST(Score, RanksEligibleRunsFirstAndKeepsTiesInOrder) {
  auto with_ts = [](double t_s, bool converged, bool violated) {
    std::array<std::optional<double>, kIndexCount> values{};
    values[pos(Index::kTs)] = t_s;
    return make_run(values, converged, violated);
  };
  const std::vector<ScoredRun> scored =
      score({with_ts(10, true, true), with_ts(20, true, false), with_ts(40, true, false),
             with_ts(20, true, false), with_ts(40, false, false)});
  EXPECT_DOUBLE_EQ(scored[0].sigma_scaled, 100.0);
  EXPECT_DOUBLE_EQ(scored[1].sigma_scaled, 50.0);
  EXPECT_EQ(scored[1].rank, 1);
  EXPECT_EQ(scored[3].rank, 2);
  EXPECT_EQ(scored[2].rank, 3);
  EXPECT_EQ(scored[0].rank, 4);
  EXPECT_EQ(scored[4].rank, 5);
}

TEST(Score, EmptySetGivesNothing) {
  EXPECT_TRUE(score({}).empty());
}

TEST(Score, RejectsNegativeOrNonFiniteInput) {
  std::array<std::optional<double>, kIndexCount> values{};
  values[pos(Index::kA2)] = -1.0;
  try {
    score({RunIndices{}, make_run(values)});
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "runs[1].A2");
  }
  values[pos(Index::kA2)] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(score({make_run(values)}), InputError);

  std::array<double, kIndexCount> weights = all_ones();
  weights[pos(Index::kH2)] = -0.5;
  try {
    score({RunIndices{}}, weights);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "weights.H2");
  }
}

TEST(ToRun, CopiesTheIndicesAndConvergence) {
  EpisodeIndices e;
  e.H_par = 1.5;
  e.t_s = 34.0;
  e.entered_zone = true;
  e.settled = true;
  RunIndices run = to_run(e);
  EXPECT_EQ(run.values[pos(Index::kHPar)], 1.5);
  EXPECT_EQ(run.values[pos(Index::kTs)], 34.0);
  EXPECT_FALSE(run.values[pos(Index::kA2)]);
  EXPECT_TRUE(run.converged);
  EXPECT_FALSE(run.constraint_violated);

  e.settled = false;
  EXPECT_FALSE(to_run(e).converged);
  e.settled = true;
  e.entered_zone = false;
  EXPECT_FALSE(to_run(e).converged);
}

TEST(AllOnes, IsTheDefaultWeighting) {
  for (double w : all_ones()) EXPECT_DOUBLE_EQ(w, 1.0);
}

}  // namespace
}  // namespace mpcg::indices
