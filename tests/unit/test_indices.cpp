// Indices of hand-made episodes, every expected number worked out by hand in
// the comments (definitions: docs/indices.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/indices/indices.hpp"

namespace mpcg::indices {
namespace {

constexpr double kTol = 1e-12;

// Samples at t = t0 + k * dt from columns of s, d and yaw rates in deg/s.
std::vector<Sample> make_episode(const std::vector<double>& s, const std::vector<double>& d,
                                 double t0 = 0.0, double dt = 1.0,
                                 const std::vector<double>& r_ref_deg = {},
                                 const std::vector<double>& r_deg = {}) {
  std::vector<Sample> episode(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    episode[k].t = t0 + static_cast<double>(k) * dt;
    episode[k].s = s[k];
    episode[k].d = d[k];
    if (!r_ref_deg.empty()) episode[k].r_ref = deg_to_rad(r_ref_deg[k]);
    if (!r_deg.empty()) episode[k].r = deg_to_rad(r_deg[k]);
  }
  return episode;
}

std::string rejected_field(const std::vector<Sample>& episode, const IndexOptions& options = {}) {
  try {
    compute_indices(episode, options);
  } catch (const InputError& error) {
    return error.field();
  }
  return "";
}

/// Never settled in the zone: H2, A3_star and t_s undefined, entered_zone and
/// settled false.
void expect_never_in_the_zone(const EpisodeIndices& e) {
  EXPECT_FALSE(e.H2);
  EXPECT_FALSE(e.A3_star);
  EXPECT_FALSE(e.t_s);
  EXPECT_FALSE(e.entered_zone);
  EXPECT_FALSE(e.settled);
}

TEST(IndexKeys, MatchTheOutputColumns) {
  const char* expected[kIndexCount] = {"H_par",   "H_perp", "A1",      "A2",  "chi_mean",
                                       "chi_max", "H2",     "A3_star", "t_s", "dr_mean"};
  for (std::size_t j = 0; j < kAllIndices.size(); ++j)
    EXPECT_STREQ(key(kAllIndices[j]), expected[j]);
  for (Index index : kAllIndices) {
    const bool chi = index == Index::kChiMean || index == Index::kChiMax;
    EXPECT_EQ(larger_is_better(index), chi) << key(index);
  }
}

TEST(IndexKeys, GetReturnsTheMatchingField) {
  EpisodeIndices e;
  e.H_par = 1.0;
  e.H_perp = 2.0;
  e.A1 = 3.0;
  e.A2 = 4.0;
  e.chi_mean = 5.0;
  e.chi_max = 6.0;
  e.H2 = 7.0;
  e.A3_star = 8.0;
  e.t_s = 9.0;
  e.dr_mean = 10.0;
  for (std::size_t j = 0; j < kAllIndices.size(); ++j)
    EXPECT_EQ(e.get(kAllIndices[j]), static_cast<double>(j) + 1.0);
}

// Straight approach from d = 5 m at d' = -0.5 m/s, s' = 0.5 m/s, starting at
// t0 = 100 s, reaching the line at t = 110 s, then 4 s on the line.
//   t1 = t0: the one-sided d'(t0) = -0.5 gives d*d' < 0 with s' > 0, so the
//     turn phase is empty and its indices are 0.
//   t2 = 110 (the first |d| <= 0.1 is d = 0; d(109) = 0.5).
//   A2 = area of the triangle 5 m x 10 s / 2 = 25 (trapezoid exact on a line).
//   |d'| over the 11 approach samples: 10 x 0.5 and, at t = 110, the central
//     (0 - 0.5) / 2 = 0.25; mean 5.25 / 11, chi_mean = that / 10 s.
//   chi_max = 0.5 / 10 = 0.05; approach_rate = (5 - 0) / 10 = 0.5.
//   H2 = 0, t_s = 110 - 100 = 10, A3_star = 0.
TEST(ComputeIndices, StraightApproachAtConstantRate) {
  std::vector<double> s, d;
  for (int k = 0; k <= 14; ++k) {
    s.push_back(0.5 * k);
    d.push_back(k <= 10 ? 5.0 - 0.5 * k : 0.0);
  }
  const EpisodeIndices e = compute_indices(make_episode(s, d, 100.0));
  EXPECT_DOUBLE_EQ(*e.t1, 100.0);
  EXPECT_DOUBLE_EQ(*e.H_par, 0.0);
  EXPECT_DOUBLE_EQ(*e.H_perp, 0.0);
  EXPECT_DOUBLE_EQ(*e.A1, 0.0);
  EXPECT_DOUBLE_EQ(*e.t2, 110.0);
  EXPECT_NEAR(*e.A2, 25.0, kTol);
  EXPECT_NEAR(*e.chi_mean, 5.25 / 11.0 / 10.0, kTol);
  EXPECT_NEAR(*e.chi_max, 0.05, kTol);
  EXPECT_NEAR(*e.approach_rate, 0.5, kTol);
  EXPECT_DOUBLE_EQ(*e.H2, 0.0);
  EXPECT_DOUBLE_EQ(*e.t_s, 10.0);
  EXPECT_DOUBLE_EQ(*e.A3_star, 0.0);
  EXPECT_TRUE(e.entered_zone);
  EXPECT_TRUE(e.settled);
}

// A U-turn like episode, dt = 1 s: the vehicle starts on the line heading
// backwards, turns left away from it, comes back, overshoots and settles.
//   k      0    1     2   3  4    5  6    7     8     9    10  11  12
//   s      0   -1  -1.5  -1  0    1  2    3     4     5     6   7   8
//   d      0  0.5   1.5   2  2  1.5  1  0.5  0.05  -0.2  0.05   0   0
//   s'    -1 -.75    0  .75  1    1  1    1     1     1     1   1   1
//   d'    .5  .75   .75 .25 -.25 -.5 -.5 -.475 -.35    0    .1 -.025 0
// t1 = 4: first s' > 0 with d*d' <= 0 (k = 0 has d*d' = 0 but s' < 0,
//   k = 3 has d*d' = 0.5 > 0).
// Turn [0, 4]: H_par = max(0, 1, 1.5, 1, 0) = 1.5, H_perp = 2 - 0 = 2,
//   A1 = (0+.5)/2 + (.5+1.5)/2 + (1.5+2)/2 + (2+2)/2 = .25+1+1.75+2 = 5.
// Approach [4, 8] (d(8) = 0.05 <= 0.1):
//   A2 = (2+1.5)/2 + (1.5+1)/2 + (1+.5)/2 + (.5+.05)/2 = 4.025,
//   mean |d'| = (.25+.5+.5+.475+.35)/5 = .415, chi_mean = .415/4 = .10375,
//   chi_max = .5/4 = .125, approach_rate = (2 - .05)/4 = .4875.
// Settling [8, 12]: H2 = 0.2; d(9) leaves the zone, the final stay starts at
//   k = 10: t_s = 10, A3_star = (.05 + 0 + 0)/3.
TEST(ComputeIndices, UTurnWithOvershoot) {
  const std::vector<double> s = {0, -1, -1.5, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> d = {0, 0.5, 1.5, 2, 2, 1.5, 1, 0.5, 0.05, -0.2, 0.05, 0, 0};
  const EpisodeIndices e = compute_indices(make_episode(s, d));
  EXPECT_DOUBLE_EQ(*e.t1, 4.0);
  EXPECT_NEAR(*e.H_par, 1.5, kTol);
  EXPECT_NEAR(*e.H_perp, 2.0, kTol);
  EXPECT_NEAR(*e.A1, 5.0, kTol);
  EXPECT_DOUBLE_EQ(*e.t2, 8.0);
  EXPECT_NEAR(*e.A2, 4.025, kTol);
  EXPECT_NEAR(*e.chi_mean, 0.10375, kTol);
  EXPECT_NEAR(*e.chi_max, 0.125, kTol);
  EXPECT_NEAR(*e.approach_rate, 0.4875, kTol);
  EXPECT_NEAR(*e.H2, 0.2, kTol);
  EXPECT_DOUBLE_EQ(*e.t_s, 10.0);
  EXPECT_NEAR(*e.A3_star, 0.05 / 3.0, kTol);
  EXPECT_TRUE(e.entered_zone);
  EXPECT_TRUE(e.settled);
}

// Yaw-rate statistics on the U-turn, rates in deg/s.
//   r_ref = 20 20 20 20 | 10 0 0 0 -5 5 0 0 0   (| = t1, k = 4)
//   dr_mean over k = 4..12: (10 + 5 + 5) / 9 = 20/9.
//   dr_step_mean over the 8 steps after t1: |0-10| + |-5-0| + |5+5| + |0-5|
//     = 30, / 8 = 3.75.
//   max |r_ref| = 20; r peaks at 21; bound 18: samples 21 and 19 -> 2/13.
TEST(ComputeIndices, YawRateEffort) {
  const std::vector<double> s = {0, -1, -1.5, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> d = {0, 0.5, 1.5, 2, 2, 1.5, 1, 0.5, 0.05, -0.2, 0.05, 0, 0};
  const std::vector<double> r_ref = {20, 20, 20, 20, 10, 0, 0, 0, -5, 5, 0, 0, 0};
  const std::vector<double> r = {0, 15, 21, 19, 12, 2, 0, 0, -3, 3, 1, 0, 0};
  IndexOptions options;
  options.yaw_rate_bound = deg_to_rad(18.0);
  const EpisodeIndices e = compute_indices(make_episode(s, d, 0.0, 1.0, r_ref, r), options);
  EXPECT_NEAR(*e.dr_mean, 20.0 / 9.0, 1e-9);
  EXPECT_NEAR(*e.dr_step_mean, 3.75, 1e-9);
  EXPECT_NEAR(e.max_abs_r_ref_deg, 20.0, 1e-9);
  EXPECT_NEAR(e.max_abs_r_deg, 21.0, 1e-9);
  EXPECT_NEAR(e.frac_over_bound, 2.0 / 13.0, kTol);
}

TEST(ComputeIndices, NoBoundCountsNothing) {
  const std::vector<Sample> episode =
      make_episode({0, 1, 2}, {1, 0.5, 0}, 0.0, 1.0, {30, 30, 30}, {40, 40, 40});
  EXPECT_DOUBLE_EQ(compute_indices(episode).frac_over_bound, 0.0);
}

// The vehicle keeps moving backwards (s' = -1 < 0 everywhere), so the turn
// never ends: the turn indices cover the whole episode, nothing else exists.
//   d = 1, 1.5, 2, 2.5, 3: H_par = 0 - (-4) = 4, H_perp = 3 - 1 = 2,
//   A1 = (1+1.5)/2 + (1.5+2)/2 + (2+2.5)/2 + (2.5+3)/2 = 8.
TEST(ComputeIndices, TurnThatNeverEndsLeavesEverythingElseUndefined) {
  const std::vector<double> r_ref = {10, -15, 0, 0, 0};
  const EpisodeIndices e =
      compute_indices(make_episode({0, -1, -2, -3, -4}, {1, 1.5, 2, 2.5, 3}, 0.0, 1.0, r_ref));
  EXPECT_NEAR(*e.H_par, 4.0, kTol);
  EXPECT_NEAR(*e.H_perp, 2.0, kTol);
  EXPECT_NEAR(*e.A1, 8.0, kTol);
  EXPECT_FALSE(e.t1);
  EXPECT_FALSE(e.t2);
  EXPECT_FALSE(e.A2);
  EXPECT_FALSE(e.chi_mean);
  EXPECT_FALSE(e.chi_max);
  EXPECT_FALSE(e.approach_rate);
  EXPECT_FALSE(e.dr_mean);
  EXPECT_FALSE(e.dr_step_mean);
  expect_never_in_the_zone(e);
  EXPECT_NEAR(e.max_abs_r_ref_deg, 15.0, 1e-9);  // whole-episode statistics stay
}

// Even ending inside the zone does not count while the turn has not ended.
TEST(ComputeIndices, ZoneWithoutTurnEndIsNotConverged) {
  const EpisodeIndices e = compute_indices(make_episode({0, -1, -2}, {0.3, 0.2, 0.05}));
  EXPECT_FALSE(e.t1);
  EXPECT_FALSE(e.entered_zone);
  EXPECT_FALSE(e.settled);
  EXPECT_FALSE(e.t_s);
}

// Heads for the line but never reaches the zone: the approach runs to the end
// (t2 = end for the approach indices, t2 itself not reported).
//   d = 3, 2.5, 2, 1.5, 1 (d' = -0.5 everywhere), t1 = 0.
//   A2 = (3+2.5)/2 + (2.5+2)/2 + (2+1.5)/2 + (1.5+1)/2 = 8,
//   chi_mean = chi_max = 0.5 / 4 = 0.125, approach_rate = (3 - 1)/4 = 0.5,
//   dr_mean = mean(4, 4, 4, 4, 4) = 4.
TEST(ComputeIndices, NeverEntersTheZone) {
  const std::vector<double> r_ref = {4, -4, 4, -4, 4};
  const EpisodeIndices e =
      compute_indices(make_episode({0, 1, 2, 3, 4}, {3, 2.5, 2, 1.5, 1}, 0.0, 1.0, r_ref));
  EXPECT_DOUBLE_EQ(*e.t1, 0.0);
  EXPECT_FALSE(e.t2);
  EXPECT_NEAR(*e.A2, 8.0, kTol);
  EXPECT_NEAR(*e.chi_mean, 0.125, kTol);
  EXPECT_NEAR(*e.chi_max, 0.125, kTol);
  EXPECT_NEAR(*e.approach_rate, 0.5, kTol);
  EXPECT_NEAR(*e.dr_mean, 4.0, 1e-9);
  EXPECT_NEAR(*e.dr_step_mean, 8.0, 1e-9);  // every step is |+-4 -+4| = 8
  expect_never_in_the_zone(e);
}

// Enters the zone at k = 2 but ends outside it: H2 exists, t_s does not.
//   d = 1, 0.5, 0.05, 0.3, 0.5: H2 = max(0.05, 0.3, 0.5) = 0.5.
TEST(ComputeIndices, LeavesTheZoneAgain) {
  const EpisodeIndices e = compute_indices(make_episode({0, 1, 2, 3, 4}, {1, 0.5, 0.05, 0.3, 0.5}));
  EXPECT_DOUBLE_EQ(*e.t2, 2.0);
  EXPECT_NEAR(*e.H2, 0.5, kTol);
  EXPECT_FALSE(e.t_s);
  EXPECT_FALSE(e.A3_star);
  EXPECT_TRUE(e.entered_zone);
  EXPECT_FALSE(e.settled);
}

// Starts inside the zone moving forward: t1 = t2 = t0. The approach lasts no
// time: A2 = 0 and the rates are undefined. Never outside: t_s = 0.
//   A3_star = (0.05 + 0.02 + 0 + 0)/4 = 0.0175, H2 = 0.05.
TEST(ComputeIndices, ApproachOfZeroDuration) {
  const EpisodeIndices e = compute_indices(make_episode({0, 1, 2, 3}, {0.05, 0.02, 0, 0}, 7.0));
  EXPECT_DOUBLE_EQ(*e.t1, 7.0);
  EXPECT_DOUBLE_EQ(*e.t2, 7.0);
  EXPECT_DOUBLE_EQ(*e.A2, 0.0);
  EXPECT_FALSE(e.chi_mean);
  EXPECT_FALSE(e.chi_max);
  EXPECT_FALSE(e.approach_rate);
  EXPECT_NEAR(*e.H2, 0.05, kTol);
  EXPECT_DOUBLE_EQ(*e.t_s, 0.0);
  EXPECT_NEAR(*e.A3_star, 0.0175, kTol);
  EXPECT_TRUE(e.settled);
}

// The turn ends on the last sample, found by the one-sided differences there:
//   s = 0, -1, -1.5, -1: s'(3) = 0.5 > 0 (s'(2) = 0 central).
//   d = 1, 1.2, 1.3, 1.25: d'(3) = -0.05, d*d' < 0 -> t1 = 3.
//   H_par = 1.5, H_perp = 1.3 - 1 = 0.3, A1 = 1.1 + 1.25 + 1.275 = 3.625.
//   Approach [3, 3] outside the zone: A2 = 0, rates undefined, no zone entry,
//   dr_mean from the last sample alone, no yaw-rate step.
TEST(ComputeIndices, TurnEndsOnTheLastSample) {
  const EpisodeIndices e = compute_indices(
      make_episode({0, -1, -1.5, -1}, {1, 1.2, 1.3, 1.25}, 0.0, 1.0, {20, 20, 20, -6}));
  EXPECT_DOUBLE_EQ(*e.t1, 3.0);
  EXPECT_NEAR(*e.H_par, 1.5, kTol);
  EXPECT_NEAR(*e.H_perp, 0.3, kTol);
  EXPECT_NEAR(*e.A1, 3.625, kTol);
  EXPECT_DOUBLE_EQ(*e.A2, 0.0);
  EXPECT_FALSE(e.chi_mean);
  EXPECT_FALSE(e.t2);
  EXPECT_NEAR(*e.dr_mean, 6.0, 1e-9);
  EXPECT_FALSE(e.dr_step_mean);
  EXPECT_FALSE(e.entered_zone);
}

// Uneven sampling: trapezoids and central differences use the real times.
//   t = 0, 1, 3; d = 2, 1, 0; s = t.
//   d'(0) = -1 (one-sided) -> t1 = 0; t2 = 3.
//   A2 = (2+1)/2 * 1 + (1+0)/2 * 2 = 2.5.
//   d' = -1, (0-2)/3 = -2/3, (0-1)/2 = -0.5; chi_mean = (1 + 2/3 + 0.5)/3/3.
TEST(ComputeIndices, UnevenSampling) {
  std::vector<Sample> episode = make_episode({0, 1, 3}, {2, 1, 0});
  episode[2].t = 3.0;
  const EpisodeIndices e = compute_indices(episode);
  EXPECT_NEAR(*e.A2, 2.5, kTol);
  EXPECT_NEAR(*e.chi_mean, (1.0 + 2.0 / 3.0 + 0.5) / 9.0, kTol);
  EXPECT_NEAR(*e.chi_max, 1.0 / 3.0, kTol);
  EXPECT_DOUBLE_EQ(*e.t_s, 3.0);
}

TEST(ComputeIndices, RejectsBadEpisodes) {
  EXPECT_EQ(rejected_field({}), "episode");
  EXPECT_EQ(rejected_field(make_episode({0}, {1})), "episode");

  std::vector<Sample> episode = make_episode({0, 1, 2, 3}, {1, 1, 1, 1});
  episode[3].t = episode[2].t;
  EXPECT_EQ(rejected_field(episode), "episode[3].t");
  episode[3].t = 1.5;
  EXPECT_EQ(rejected_field(episode), "episode[3].t");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // One bad number in an otherwise good episode.
  const auto with_bad = [](std::size_t k, double Sample::*field, double value) {
    std::vector<Sample> bad = make_episode({0, 1, 2, 3}, {1, 1, 1, 1});
    bad[k].*field = value;
    return rejected_field(bad);
  };
  EXPECT_EQ(with_bad(1, &Sample::d, nan), "episode[1].d");
  EXPECT_EQ(with_bad(2, &Sample::r_ref, inf), "episode[2].r_ref");
  EXPECT_EQ(with_bad(0, &Sample::t, -inf), "episode[0].t");
  EXPECT_EQ(with_bad(3, &Sample::s, nan), "episode[3].s");
  EXPECT_EQ(with_bad(3, &Sample::r, nan), "episode[3].r");
  EXPECT_EQ(with_bad(3, &Sample::r, 0.0), "");
}

TEST(ComputeIndices, RejectsBadOptions) {
  const std::vector<Sample> episode = make_episode({0, 1}, {1, 0});
  IndexOptions options;
  options.epsilon = 0.0;
  EXPECT_EQ(rejected_field(episode, options), "options.epsilon");
  options.epsilon = 0.1;
  options.yaw_rate_bound = -1.0;
  EXPECT_EQ(rejected_field(episode, options), "options.yaw_rate_bound");
}

}  // namespace
}  // namespace mpcg::indices
