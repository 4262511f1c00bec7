// Survey metrics of one whole mission (docs/indices.md, "Survey metrics"):
// how tightly a run holds a path of lines and turns once it is on it, how far
// it swings out in and after each turn, and how it keeps the yaw-rate bound.
// The per-leg indices (t_s, H2, ...) stay in indices.hpp; this grades the
// mission as one, turns included.
#pragma once

#include <optional>
#include <vector>

namespace mpcg::indices {

/// One logged sample of a mission, SI units.
struct SurveySample {
  double t = 0.0;      ///< s
  double s = 0.0;      ///< m, along-track on the active segment, from its start
  double d = 0.0;      ///< m, cross-track error to the active segment (line or arc)
  double r = 0.0;      ///< rad/s, actual yaw rate
  double r_ref = 0.0;  ///< rad/s, commanded yaw rate
  int segment = 0;     ///< the active path segment
  bool turn = false;   ///< the segment is a turn (an arc), not a survey line
};

struct SurveyOptions {
  double epsilon = 0.1;  ///< m, "on the line"
  /// m: a turn's window covers at least this much of the line after it, so
  /// that a swing through the line and out the other side counts.
  double recovery_length = 10.0;
  double yaw_rate_bound = 0.0;  ///< rad/s; 0 = nothing counts as over
  bool mission_complete = false;
};

/// |r| and |r_ref| against the bound over a whole run. A sample is over the
/// bound when |r| > bound (strictly).
struct YawRateStatistics {
  double max_abs_r = 0.0;      ///< rad/s
  double max_abs_r_ref = 0.0;  ///< rad/s
  int samples_over = 0;
  double frac_over = 0.0;  ///< samples_over / samples (0 for no samples)
};

/// One turn: its window runs from the turn's first sample over the survey
/// line after it, up to the later of the first sample back within epsilon and
/// the last sample with s <= recovery_length (the whole line if never back).
struct TurnOvershoot {
  int segment = 0;               ///< where the turn starts (the arc, or the line after a corner)
  double t_start = 0.0;          ///< s, the turn's first sample
  std::optional<double> t_line;  ///< s, first sample on the line after it; none if not reached
  std::optional<double> t_back;  ///< s, first sample back within epsilon on that line
  double overshoot = 0.0;        ///< m, max |d| over the window
};

struct SurveyMetrics {
  std::optional<double> settle_time;           ///< s, first t with |d| <= epsilon
  std::optional<double> max_abs_d_after;       ///< m, over t >= settle_time
  std::optional<double> mean_abs_d_after;      ///< m, sample mean over t >= settle_time
  double mean_abs_d = 0.0;                     ///< m, sample mean over the whole run
  std::vector<TurnOvershoot> turns;            ///< in mission order
  std::optional<double> worst_turn_overshoot;  ///< m, the largest overshoot of `turns`
  std::optional<double> completion_time;       ///< s, last sample's t when the mission completed
  YawRateStatistics yaw_rate;
};

/// Whole-run yaw-rate statistics (also used alone by mpcg compare).
YawRateStatistics yaw_rate_statistics(const std::vector<SurveySample>& samples, double bound);

/// Every survey metric of one run. Throws mpcg::InputError, naming the field
/// ("samples[3].t", "options.epsilon"), for non-increasing times, non-finite
/// values, epsilon <= 0 or a negative bound. An empty run has no settle time.
SurveyMetrics compute_survey_metrics(const std::vector<SurveySample>& samples,
                                     const SurveyOptions& options);

}  // namespace mpcg::indices
