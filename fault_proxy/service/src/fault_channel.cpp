#include "mpcg/faults/fault_channel.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "mpcg/common/input_error.hpp"
#include "mpcg/common/parse.hpp"

namespace mpcg::faults {

namespace {

void require_probability(const std::string& field, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw InputError(field, "must be a probability in [0, 1]");
}

}  // namespace

void validate(const FaultSettings& s) {
  require_probability("drop", s.drop);
  require_probability("duplicate", s.duplicate);
  require_probability("delay_probability", s.delay_probability);
  require_probability("reorder_probability", s.reorder_probability);
  require_non_negative("delay_min", s.delay_min);
  require_non_negative("delay_max", s.delay_max);
  if (s.delay_max < s.delay_min) throw InputError("delay_max", "must be >= delay_min");
  if (s.reorder_window < 0) throw InputError("reorder_window", "must be >= 0");
  if (s.reorder_probability > 0.0 && s.reorder_window < 1) {
    throw InputError("reorder_window", "must be >= 1 when reorder_probability > 0");
  }
  require_positive("hold_timeout", s.hold_timeout);
  require_finite("start", s.start);
  if (!(s.stop >= s.start)) throw InputError("stop", "must be >= start");
  double previous = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.clock_jumps.size(); ++i) {
    const std::string field = "clock_jumps[" + std::to_string(i) + "]";
    require_finite(field + ".at", s.clock_jumps[i].at);
    require_finite(field + ".offset", s.clock_jumps[i].offset);
    if (s.clock_jumps[i].at < previous) throw InputError(field + ".at", "must not go back");
    previous = s.clock_jumps[i].at;
  }
}

std::vector<ClockJump> parse_clock_jumps(const std::string& text, const std::string& field) {
  std::vector<ClockJump> jumps;
  if (text.empty()) return jumps;
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      throw InputError(field, "'" + item + "' is not T:OFFSET (e.g. 20:+30)");
    }
    jumps.push_back(
        {parse_number(field, item.substr(0, colon)), parse_number(field, item.substr(colon + 1))});
  }
  return jumps;
}

std::string to_string(const FaultCounts& c) {
  char text[320];
  std::snprintf(
      text, sizeof text,
      "sent %llu, dropped %llu, delayed %llu, duplicated %llu, held back %llu, "
      "delivered %llu (%llu out of order), clock jumps %llu (offset %+.1f s), "
      "max delay %.3f s",
      static_cast<unsigned long long>(c.sent), static_cast<unsigned long long>(c.dropped),
      static_cast<unsigned long long>(c.delayed), static_cast<unsigned long long>(c.duplicated),
      static_cast<unsigned long long>(c.held), static_cast<unsigned long long>(c.delivered),
      static_cast<unsigned long long>(c.out_of_order),
      static_cast<unsigned long long>(c.clock_jumps), c.clock_offset, c.max_delay);
  return text;
}

FaultPlan::FaultPlan(FaultSettings settings) : settings_(std::move(settings)), random_(0) {
  validate(settings_);
  random_ = navigation::Random(settings_.seed);
}

double FaultPlan::offset_at(double now) {
  while (jumps_applied_ < settings_.clock_jumps.size() &&
         settings_.clock_jumps[jumps_applied_].at <= now) {
    counts_.clock_offset += settings_.clock_jumps[jumps_applied_].offset;
    ++counts_.clock_jumps;
    ++jumps_applied_;
  }
  return counts_.clock_offset;
}

double FaultPlan::draw_delay() {
  // Always both draws, so one message's fate never shifts the draws of the next.
  const bool delayed = random_.uniform() < settings_.delay_probability;
  const double delay = random_.uniform(settings_.delay_min, settings_.delay_max);
  return delayed ? delay : 0.0;
}

FaultPlan::Fate FaultPlan::decide(double now) {
  Fate fate;
  ++counts_.sent;
  fate.stamp_offset = offset_at(now);
  // The same number of draws for every message: the sequence of fates
  // depends on the seed and the settings only.
  const double drop = random_.uniform();
  const double duplicate = random_.uniform();
  const double reorder = random_.uniform();
  const double overtakers = random_.uniform();
  const double delays[2] = {draw_delay(), draw_delay()};
  if (!active(now)) return fate;
  if (drop < settings_.drop) {
    ++counts_.dropped;
    fate.drop = true;
    return fate;
  }
  if (duplicate < settings_.duplicate) {
    fate.copies = 2;
    ++counts_.duplicated;
  }
  for (int copy = 0; copy < fate.copies; ++copy) {
    fate.delay[copy] = delays[copy];
    if (delays[copy] > 0.0) ++counts_.delayed;
  }
  if (reorder < settings_.reorder_probability) {
    fate.overtaken_by = std::min(settings_.reorder_window,
                                 1 + static_cast<int>(overtakers * settings_.reorder_window));
    ++counts_.held;
  }
  return fate;
}

void shift_stamp(msg::NavState& message, double offset) {
  message.stamp = msg::Time::from_seconds(message.stamp.seconds() + offset);
}

void shift_stamp(msg::YawRateReference& message, double offset) {
  message.stamp = msg::Time::from_seconds(message.stamp.seconds() + offset);
}

}  // namespace mpcg::faults
