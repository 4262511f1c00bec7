// Survey metrics of hand-made missions, every expected number worked out by
// hand in the comments (definitions: docs/indices.md, "Survey metrics").
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/indices/survey.hpp"

namespace mpcg::indices {
namespace {

constexpr double kTol = 1e-12;

struct Piece {
  int segment;
  bool turn;
  std::vector<double> s, d;
};

// Samples one second apart, piece after piece.
std::vector<SurveySample> make_run(const std::vector<Piece>& pieces) {
  std::vector<SurveySample> samples;
  for (const Piece& piece : pieces) {
    for (std::size_t k = 0; k < piece.d.size(); ++k) {
      SurveySample x;
      x.t = static_cast<double>(samples.size());
      x.s = piece.s[k];
      x.d = piece.d[k];
      x.segment = piece.segment;
      x.turn = piece.turn;
      samples.push_back(x);
    }
  }
  return samples;
}

// t 0-4 line 0, t 5-7 arc 1, t 8-13 line 2, t 14-18 line 3 after a corner.
// Turns start on leaving a line: at t 5 (onto the arc) and t 14 (the corner).
std::vector<SurveySample> mission() {
  return make_run({{0, false, {0, 1, 2, 3, 4}, {0.5, 0.3, 0.1, 0.05, -0.02}},
                   {1, true, {0, 1, 2}, {0.2, -0.4, 0.3}},
                   {2, false, {0, 2, 4, 6, 8, 12}, {-0.6, -0.2, 0.08, 0.25, 0.05, 0.01}},
                   {3, false, {0, 1, 2, 3, 20}, {0.35, 0.12, 0.09, 0.45, 0.7}}});
}

SurveyOptions options() {
  SurveyOptions o;
  o.epsilon = 0.1;
  o.recovery_length = 5.0;
  return o;
}

TEST(SurveyMetrics, SettlesAtTheFirstSampleWithinEpsilonInclusive) {
  const SurveyMetrics m = compute_survey_metrics(mission(), options());
  ASSERT_TRUE(m.settle_time.has_value());
  EXPECT_EQ(*m.settle_time, 2.0);  // |d| = 0.1 <= 0.1 at t = 2
}

TEST(SurveyMetrics, MaxAndMeanAfterSettleIncludeTheTurns) {
  const SurveyMetrics m = compute_survey_metrics(mission(), options());
  // t 2..18: 0.1+0.05+0.02 + 0.2+0.4+0.3 + 0.6+0.2+0.08+0.25+0.05+0.01
  //          + 0.35+0.12+0.09+0.45+0.7 = 3.97 over 17 samples.
  EXPECT_NEAR(*m.max_abs_d_after, 0.7, kTol);
  EXPECT_NEAR(*m.mean_abs_d_after, 3.97 / 17.0, kTol);
  // The whole run adds 0.5 and 0.3: 4.77 over 19.
  EXPECT_NEAR(m.mean_abs_d, 4.77 / 19.0, kTol);
}

TEST(SurveyMetrics, TurnWindowRunsToBackWithinEpsilonOrRecoveryLength) {
  const SurveyMetrics m = compute_survey_metrics(mission(), options());
  ASSERT_EQ(m.turns.size(), 2u);
  // The arc (t 5-7) and line 2 while s <= 5 or not yet back: t 8, 9, 10
  // (back at t 10, |d| 0.08); t 11 (s 6, |d| 0.25) is outside.
  EXPECT_EQ(m.turns[0].segment, 1);
  EXPECT_EQ(m.turns[0].t_start, 5.0);
  EXPECT_EQ(*m.turns[0].t_line, 8.0);
  EXPECT_EQ(*m.turns[0].t_back, 10.0);
  EXPECT_NEAR(m.turns[0].overshoot, 0.6, kTol);
  // The corner onto line 3 (t 14): back at t 16, then out the other side at
  // t 17 (s 3 <= 5, |d| 0.45) counts; t 18 (s 20, |d| 0.7) does not.
  EXPECT_EQ(m.turns[1].segment, 3);
  EXPECT_EQ(*m.turns[1].t_line, 14.0);
  EXPECT_EQ(*m.turns[1].t_back, 16.0);
  EXPECT_NEAR(m.turns[1].overshoot, 0.45, kTol);
  EXPECT_NEAR(*m.worst_turn_overshoot, 0.6, kTol);
}

TEST(SurveyMetrics, ATurnNeverBackCoversItsWholeLineAndOneEndingInTheArcHasNoLine) {
  const std::vector<SurveySample> samples =
      make_run({{0, false, {0, 1}, {0.0, 0.0}},
                {1, true, {0, 1}, {0.3, 0.2}},
                {2, false, {0, 10, 20}, {0.5, 0.4, 0.9}},  // never within 0.1
                {3, true, {0, 1}, {1.2, 1.5}}});           // the run ends in this arc
  const SurveyMetrics m = compute_survey_metrics(samples, options());
  ASSERT_EQ(m.turns.size(), 2u);
  EXPECT_FALSE(m.turns[0].t_back.has_value());
  EXPECT_NEAR(m.turns[0].overshoot, 0.9, kTol);  // s 20 > 5 still counts: never back
  EXPECT_FALSE(m.turns[1].t_line.has_value());
  EXPECT_NEAR(m.turns[1].overshoot, 1.5, kTol);
  EXPECT_NEAR(*m.worst_turn_overshoot, 1.5, kTol);
}

TEST(SurveyMetrics, TwoArcsInARowAreOneTurn) {
  // A semicircle between survey legs is two quarter arcs (segments 1 and 2).
  const std::vector<SurveySample> samples = make_run({{0, false, {0, 1}, {0.0, 0.05}},
                                                      {1, true, {0, 1}, {0.3, 0.2}},
                                                      {2, true, {0, 1}, {0.4, 0.1}},
                                                      {3, false, {0, 1, 2}, {0.25, 0.05, 0.0}}});
  const SurveyMetrics m = compute_survey_metrics(samples, options());
  ASSERT_EQ(m.turns.size(), 1u);
  EXPECT_EQ(m.turns[0].segment, 1);
  EXPECT_EQ(*m.turns[0].t_line, 6.0);
  EXPECT_EQ(*m.turns[0].t_back, 7.0);
  EXPECT_NEAR(m.turns[0].overshoot, 0.4, kTol);
}

TEST(SurveyMetrics, NeverWithinEpsilonHasNoSettleAndNoMeansAfterIt) {
  const SurveyMetrics m =
      compute_survey_metrics(make_run({{0, false, {0, 1, 2}, {1.0, -0.5, 0.2}}}), options());
  EXPECT_FALSE(m.settle_time.has_value());
  EXPECT_FALSE(m.max_abs_d_after.has_value());
  EXPECT_FALSE(m.mean_abs_d_after.has_value());
  EXPECT_FALSE(m.worst_turn_overshoot.has_value());  // no turn at all
  EXPECT_NEAR(m.mean_abs_d, 1.7 / 3.0, kTol);
}

TEST(SurveyMetrics, CompletionTimeIsTheLastSampleOfACompleteMission) {
  SurveyOptions o = options();
  EXPECT_FALSE(compute_survey_metrics(mission(), o).completion_time.has_value());
  o.mission_complete = true;
  EXPECT_EQ(*compute_survey_metrics(mission(), o).completion_time, 18.0);
}

TEST(SurveyMetrics, CountsSamplesStrictlyOverTheYawRateBound) {
  std::vector<SurveySample> samples = mission();
  // 19 samples; 21, 25 and -20.5 deg/s are over 20, exactly -20 is not.
  const double r_deg[] = {21.0, -20.0, 25.0, -20.5};
  for (std::size_t k = 0; k < 4; ++k) samples[3 * k].r = deg_to_rad(r_deg[k]);
  samples[4].r_ref = deg_to_rad(-19.0);
  SurveyOptions o = options();
  o.yaw_rate_bound = deg_to_rad(20.0);
  const YawRateStatistics stats = compute_survey_metrics(samples, o).yaw_rate;
  EXPECT_EQ(stats.samples_over, 3);
  EXPECT_NEAR(stats.frac_over, 3.0 / 19.0, kTol);
  EXPECT_NEAR(rad_to_deg(stats.max_abs_r), 25.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(stats.max_abs_r_ref), 19.0, 1e-9);
  EXPECT_EQ(yaw_rate_statistics(samples, 0.0).samples_over, 0);  // 0: not counted
}

TEST(SurveyMetrics, RefusesBadInputNamingTheField) {
  std::vector<SurveySample> samples = mission();
  samples[3].t = samples[2].t;
  try {
    compute_survey_metrics(samples, options());
    FAIL() << "accepted equal times";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "samples[3].t");
  }
  SurveyOptions o = options();
  o.epsilon = 0.0;
  try {
    compute_survey_metrics(mission(), o);
    FAIL() << "accepted epsilon 0";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "options.epsilon");
  }
}

}  // namespace
}  // namespace mpcg::indices
