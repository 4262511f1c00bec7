#include "mpcg/navigation/position_gate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::navigation {

void validate(const PositionGateSettings& s, const char* field_prefix) {
  const std::string prefix = field_prefix;
  if (!(s.max_speed > 0.0 && s.max_speed <= 100.0)) {
    throw InputError(prefix + "max_speed",
                     "must be in (0, 100] m/s, got " + std::to_string(s.max_speed));
  }
  if (!(s.tolerance >= 0.0 && s.tolerance <= 10000.0)) {
    throw InputError(prefix + "tolerance",
                     "must be in [0, 10000] m, got " + std::to_string(s.tolerance));
  }
  if (s.confirm_samples < 1 || s.confirm_samples > 1000) {
    throw InputError(prefix + "confirm_samples",
                     "must be in [1, 1000], got " + std::to_string(s.confirm_samples));
  }
}

PositionGate::PositionGate(PositionGateSettings settings) : settings_(settings) {}

double PositionGate::reach(double elapsed) const {
  return settings_.tolerance + settings_.max_speed * elapsed;
}

PositionGate::Verdict PositionGate::judge(double x, double y, double dt) {
  dt = std::max(dt, 0.0);
  if (!accepted_) {
    accepted_ = Fix{x, y};
    since_accepted_ = 0.0;
    last_distance_ = last_reach_ = 0.0;
    return Verdict::kAccepted;
  }
  since_accepted_ += dt;
  last_distance_ = std::hypot(x - accepted_->x, y - accepted_->y);
  last_reach_ = reach(since_accepted_);
  if (last_distance_ <= last_reach_) {
    accepted_ = Fix{x, y};
    since_accepted_ = 0.0;
    candidate_.reset();
    candidate_samples_ = 0;
    return Verdict::kAccepted;
  }
  // Beyond reach: the start, or the next step, of a run of refused samples.
  const bool follows = candidate_ && std::hypot(x - candidate_->x, y - candidate_->y) <= reach(dt);
  candidate_samples_ = follows ? candidate_samples_ + 1 : 1;
  candidate_ = Fix{x, y};
  if (candidate_samples_ < settings_.confirm_samples) return Verdict::kRefused;
  accepted_ = candidate_;
  since_accepted_ = 0.0;
  candidate_.reset();
  candidate_samples_ = 0;
  return Verdict::kMoved;
}

void PositionGate::reset() {
  accepted_.reset();
  candidate_.reset();
  candidate_samples_ = 0;
}

}  // namespace mpcg::navigation
