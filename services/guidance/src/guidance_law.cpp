#include "mpcg/guidance/guidance_law.hpp"

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

LineFollowingLaw::LineFollowingLaw(path::PathFollower path, double surge_speed)
    : path_(std::move(path)), surge_speed_(surge_speed) {
  require_positive("surge_speed", surge_speed);
}

GuidanceOutput LineFollowingLaw::step(const Navigation& navigation) {
  validate(navigation);
  GuidanceOutput out;
  out.line_switched = path_.update({navigation.x, navigation.y});
  out.mission_complete = path_.complete();
  out.line = path_.active_index();
  out.frame = path_.active_segment().frame({navigation.x, navigation.y}, navigation.psi);
  out.surge_ref = surge_speed_;
  std::optional<double> dt;
  if (has_previous_ && (!out.line_switched || path_.last_switch_smooth())) {
    dt = navigation.t - previous_t_;
  }
  previous_t_ = navigation.t;
  has_previous_ = true;
  step_on_line(navigation, dt, out);
  return out;
}

void validate(const Navigation& navigation) {
  require_finite("navigation.t", navigation.t);
  require_finite("navigation.x", navigation.x);
  require_finite("navigation.y", navigation.y);
  require_finite("navigation.psi", navigation.psi);
  require_finite("navigation.u", navigation.u);
  require_finite("navigation.r", navigation.r);
}

}  // namespace mpcg::guidance
