#include "mpcg/indices/survey.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::indices {

namespace {

void validate(const std::vector<SurveySample>& samples, const SurveyOptions& options) {
  require_positive("options.epsilon", options.epsilon);
  require_non_negative("options.recovery_length", options.recovery_length);
  require_non_negative("options.yaw_rate_bound", options.yaw_rate_bound);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::string field = "samples[" + std::to_string(k) + "]";
    const SurveySample& x = samples[k];
    require_finite(field + ".t", x.t);
    require_finite(field + ".s", x.s);
    require_finite(field + ".d", x.d);
    require_finite(field + ".r", x.r);
    require_finite(field + ".r_ref", x.r_ref);
    if (k > 0 && x.t <= samples[k - 1].t) {
      throw InputError(field + ".t", "times must strictly increase");
    }
  }
}

// A turn begins where the vehicle leaves a line: onto an arc, or straight
// onto the next line (a corner). Leaving an arc, onto the line after it or
// onto a second arc (a lawnmower's semicircle is two quarter arcs), is the
// same turn going on.
bool starts_turn(const std::vector<SurveySample>& samples, std::size_t k) {
  return k > 0 && samples[k].segment != samples[k - 1].segment && !samples[k - 1].turn;
}

// The window of the turn starting at `start` (docs/indices.md).
TurnOvershoot measure_turn(const std::vector<SurveySample>& samples, std::size_t start,
                           const SurveyOptions& options) {
  TurnOvershoot turn;
  turn.segment = samples[start].segment;
  turn.t_start = samples[start].t;
  std::size_t k = start;
  for (; k < samples.size() && samples[k].turn; ++k) {
    turn.overshoot = std::max(turn.overshoot, std::abs(samples[k].d));
  }
  if (k == samples.size()) return turn;  // the run ended in the turn
  turn.t_line = samples[k].t;
  const int line = samples[k].segment;
  for (; k < samples.size() && samples[k].segment == line; ++k) {
    const SurveySample& x = samples[k];
    if (turn.t_back && x.s > options.recovery_length) break;
    turn.overshoot = std::max(turn.overshoot, std::abs(x.d));
    if (!turn.t_back && std::abs(x.d) <= options.epsilon) turn.t_back = x.t;
  }
  return turn;
}

std::optional<std::size_t> first_within(const std::vector<SurveySample>& samples, double epsilon) {
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (std::abs(samples[k].d) <= epsilon) return k;
  }
  return std::nullopt;
}

void fill_after_settle(const std::vector<SurveySample>& samples, std::size_t settle,
                       SurveyMetrics& out) {
  double worst = 0.0;
  double sum = 0.0;
  for (std::size_t k = settle; k < samples.size(); ++k) {
    worst = std::max(worst, std::abs(samples[k].d));
    sum += std::abs(samples[k].d);
  }
  out.settle_time = samples[settle].t;
  out.max_abs_d_after = worst;
  out.mean_abs_d_after = sum / static_cast<double>(samples.size() - settle);
}

}  // namespace

YawRateStatistics yaw_rate_statistics(const std::vector<SurveySample>& samples, double bound) {
  YawRateStatistics stats;
  for (const SurveySample& x : samples) {
    stats.max_abs_r = std::max(stats.max_abs_r, std::abs(x.r));
    stats.max_abs_r_ref = std::max(stats.max_abs_r_ref, std::abs(x.r_ref));
    // A bound of 0 means "not counted", as in compute_indices.
    if (bound > 0.0 && std::abs(x.r) > bound) ++stats.samples_over;
  }
  if (!samples.empty()) {
    stats.frac_over = static_cast<double>(stats.samples_over) / static_cast<double>(samples.size());
  }
  return stats;
}

SurveyMetrics compute_survey_metrics(const std::vector<SurveySample>& samples,
                                     const SurveyOptions& options) {
  validate(samples, options);
  SurveyMetrics out;
  out.yaw_rate = yaw_rate_statistics(samples, options.yaw_rate_bound);
  if (samples.empty()) return out;
  double sum = 0.0;
  for (const SurveySample& x : samples) sum += std::abs(x.d);
  out.mean_abs_d = sum / static_cast<double>(samples.size());
  if (const auto settle = first_within(samples, options.epsilon)) {
    fill_after_settle(samples, *settle, out);
  }
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!starts_turn(samples, k)) continue;
    out.turns.push_back(measure_turn(samples, k, options));
    out.worst_turn_overshoot =
        std::max(out.worst_turn_overshoot.value_or(0.0), out.turns.back().overshoot);
  }
  if (options.mission_complete) out.completion_time = samples.back().t;
  return out;
}

}  // namespace mpcg::indices
