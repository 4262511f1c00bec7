// Line-following performance indices of one episode. Every definition and
// every degenerate case is documented in docs/indices.md; keep the two in step.
#include "mpcg/indices/indices.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::indices {

const char* key(Index index) {
  switch (index) {
    case Index::kHPar:
      return "H_par";
    case Index::kHPerp:
      return "H_perp";
    case Index::kA1:
      return "A1";
    case Index::kA2:
      return "A2";
    case Index::kChiMean:
      return "chi_mean";
    case Index::kChiMax:
      return "chi_max";
    case Index::kH2:
      return "H2";
    case Index::kA3Star:
      return "A3_star";
    case Index::kTs:
      return "t_s";
    case Index::kDrMean:
      return "dr_mean";
  }
  return "unknown";
}

bool larger_is_better(Index index) {
  return index == Index::kChiMean || index == Index::kChiMax;
}

std::optional<double> EpisodeIndices::get(Index index) const {
  switch (index) {
    case Index::kHPar:
      return H_par;
    case Index::kHPerp:
      return H_perp;
    case Index::kA1:
      return A1;
    case Index::kA2:
      return A2;
    case Index::kChiMean:
      return chi_mean;
    case Index::kChiMax:
      return chi_max;
    case Index::kH2:
      return H2;
    case Index::kA3Star:
      return A3_star;
    case Index::kTs:
      return t_s;
    case Index::kDrMean:
      return dr_mean;
  }
  return std::nullopt;
}

namespace {

using Episode = std::vector<Sample>;
using Field = double Sample::*;

std::string field_name(std::size_t k, const char* member) {
  return "episode[" + std::to_string(k) + "]." + member;
}

void validate(const Episode& episode, const IndexOptions& options) {
  require_positive("options.epsilon", options.epsilon);
  require_non_negative("options.yaw_rate_bound", options.yaw_rate_bound);
  if (episode.size() < 2) {
    throw InputError("episode", "needs at least 2 samples, got " + std::to_string(episode.size()));
  }
  for (std::size_t k = 0; k < episode.size(); ++k) {
    const Sample& x = episode[k];
    require_finite(field_name(k, "t"), x.t);
    require_finite(field_name(k, "s"), x.s);
    require_finite(field_name(k, "d"), x.d);
    require_finite(field_name(k, "r_ref"), x.r_ref);
    require_finite(field_name(k, "r"), x.r);
    // Strictly increasing times keep every difference quotient finite.
    if (k > 0 && !(x.t > episode[k - 1].t)) {
      throw InputError(field_name(k, "t"), "times must be strictly increasing, got " +
                                               std::to_string(x.t) + " after " +
                                               std::to_string(episode[k - 1].t));
    }
  }
}

// Time derivative of one field: central differences inside, one-sided at the
// two ends, so every sample (t0 and the last one included) has a rate.
std::vector<double> rate(const Episode& episode, Field field) {
  const std::size_t n = episode.size();
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = (k == 0) ? 0 : k - 1;
    const std::size_t hi = (k + 1 == n) ? k : k + 1;
    out[k] = (episode[hi].*field - episode[lo].*field) / (episode[hi].t - episode[lo].t);
  }
  return out;
}

// Trapezoidal time integral of |d| over samples [first, last]; 0 if first == last.
double integral_abs_d(const Episode& episode, std::size_t first, std::size_t last) {
  double area = 0.0;
  for (std::size_t k = first + 1; k <= last; ++k) {
    const double dt = episode[k].t - episode[k - 1].t;
    area += 0.5 * (std::abs(episode[k].d) + std::abs(episode[k - 1].d)) * dt;
  }
  return area;
}

// Sample mean of |values[k]| over [first, last] (inclusive, first <= last).
double mean_abs(const std::vector<double>& values, std::size_t first, std::size_t last) {
  double sum = 0.0;
  for (std::size_t k = first; k <= last; ++k) sum += std::abs(values[k]);
  return sum / static_cast<double>(last - first + 1);
}

double max_abs(const std::vector<double>& values, std::size_t first, std::size_t last) {
  double best = 0.0;
  for (std::size_t k = first; k <= last; ++k) best = std::max(best, std::abs(values[k]));
  return best;
}

std::vector<double> column(const Episode& episode, Field field) {
  std::vector<double> out;
  out.reserve(episode.size());
  for (const Sample& x : episode) out.push_back(x.*field);
  return out;
}

// End of the turn: the first sample moving forward along the line whose
// cross-track error no longer grows (d * d' <= 0; d = 0 counts as on the way).
std::optional<std::size_t> find_turn_end(const std::vector<double>& s_rate,
                                         const std::vector<double>& d,
                                         const std::vector<double>& d_rate) {
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (s_rate[k] > 0.0 && d[k] * d_rate[k] <= 0.0) return k;
  }
  return std::nullopt;
}

// First entry into the zone at or after the end of the turn.
std::optional<std::size_t> find_zone_entry(const std::vector<double>& d, std::size_t from,
                                           double epsilon) {
  for (std::size_t k = from; k < d.size(); ++k) {
    if (std::abs(d[k]) <= epsilon) return k;
  }
  return std::nullopt;
}

// First sample of the final uninterrupted stay in the zone; the caller has
// checked that the last sample is inside it.
std::size_t final_stay_start(const std::vector<double>& d, double epsilon) {
  std::size_t k = d.size() - 1;
  while (k > 0 && std::abs(d[k - 1]) <= epsilon) --k;
  return k;
}

// Turn phase over samples [0, last]. A single sample (empty phase) gives 0.
void fill_turn(const Episode& episode, std::size_t last, EpisodeIndices& out) {
  const double s0 = episode.front().s;
  const double abs_d0 = std::abs(episode.front().d);
  double back = 0.0;  // floors both at 0: the start itself is a candidate
  double away = 0.0;
  for (std::size_t k = 0; k <= last; ++k) {
    back = std::max(back, s0 - episode[k].s);
    away = std::max(away, std::abs(episode[k].d) - abs_d0);
  }
  out.H_par = back;
  out.H_perp = away;
  out.A1 = integral_abs_d(episode, 0, last);
}

// Approach phase over samples [first, last]; its rates are undefined when it
// lasts no time at all (t2 == t1), while its area is then simply 0.
void fill_approach(const Episode& episode, const std::vector<double>& d_rate, std::size_t first,
                   std::size_t last, EpisodeIndices& out) {
  out.A2 = integral_abs_d(episode, first, last);
  if (last == first) return;
  const double duration = episode[last].t - episode[first].t;
  out.chi_mean = mean_abs(d_rate, first, last) / duration;
  out.chi_max = max_abs(d_rate, first, last) / duration;
  out.approach_rate = (std::abs(episode[first].d) - std::abs(episode[last].d)) / duration;
}

// Settling phase from the first zone entry to the end. t_s and A3_star need
// the run to end inside the zone.
void fill_settling(const Episode& episode, const std::vector<double>& d, std::size_t entry,
                   double epsilon, EpisodeIndices& out) {
  out.H2 = max_abs(d, entry, d.size() - 1);
  if (std::abs(d.back()) > epsilon) return;
  out.settled = true;
  const std::size_t stay = final_stay_start(d, epsilon);
  out.t_s = episode[stay].t - episode.front().t;
  out.A3_star = mean_abs(d, stay, d.size() - 1);
}

// Yaw-rate effort over [first, end]: the approach and settling phases.
void fill_effort(const std::vector<double>& r_ref, std::size_t first, EpisodeIndices& out) {
  const std::size_t last = r_ref.size() - 1;
  out.dr_mean = rad_to_deg(mean_abs(r_ref, first, last));
  if (last == first) return;  // no step inside a single sample
  double steps = 0.0;
  for (std::size_t k = first + 1; k <= last; ++k) steps += std::abs(r_ref[k] - r_ref[k - 1]);
  out.dr_step_mean = rad_to_deg(steps / static_cast<double>(last - first));
}

// Whole-episode yaw-rate statistics, defined whatever the phases.
void fill_yaw_rate_stats(const std::vector<double>& r_ref, const std::vector<double>& r,
                         double bound, EpisodeIndices& out) {
  const std::size_t last = r.size() - 1;
  out.max_abs_r_ref_deg = rad_to_deg(max_abs(r_ref, 0, last));
  out.max_abs_r_deg = rad_to_deg(max_abs(r, 0, last));
  if (bound <= 0.0) return;
  const auto over =
      std::count_if(r.begin(), r.end(), [bound](double x) { return std::abs(x) > bound; });
  out.frac_over_bound = static_cast<double>(over) / static_cast<double>(r.size());
}

}  // namespace

EpisodeIndices compute_indices(const std::vector<Sample>& episode, const IndexOptions& options) {
  validate(episode, options);
  const std::vector<double> d = column(episode, &Sample::d);
  const std::vector<double> r_ref = column(episode, &Sample::r_ref);
  const std::vector<double> d_rate = rate(episode, &Sample::d);
  const std::vector<double> s_rate = rate(episode, &Sample::s);
  const std::size_t last = episode.size() - 1;

  EpisodeIndices out;
  fill_yaw_rate_stats(r_ref, column(episode, &Sample::r), options.yaw_rate_bound, out);

  const std::optional<std::size_t> turn_end = find_turn_end(s_rate, d, d_rate);
  if (!turn_end) {
    // The turn never ends: the whole episode is turn, nothing after it exists.
    fill_turn(episode, last, out);
    return out;
  }
  const std::size_t k1 = *turn_end;
  out.t1 = episode[k1].t;
  fill_turn(episode, k1, out);
  fill_effort(r_ref, k1, out);

  const std::optional<std::size_t> entry = find_zone_entry(d, k1, options.epsilon);
  // Never in the zone: the approach runs to the end (t2 = end, spec), the
  // settling indices stay undefined.
  const std::size_t k2 = entry.value_or(last);
  fill_approach(episode, d_rate, k1, k2, out);
  if (!entry) return out;
  out.entered_zone = true;
  out.t2 = episode[k2].t;
  fill_settling(episode, d, k2, options.epsilon, out);
  return out;
}

}  // namespace mpcg::indices
