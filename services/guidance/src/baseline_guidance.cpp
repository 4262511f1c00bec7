#include "mpcg/guidance/baseline_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

namespace {

/// The line-following part every law shares: switch legs, then the frame.
GuidanceOutput begin_sample(path::PathFollower& path, const Navigation& navigation) {
  validate(navigation);
  GuidanceOutput out;
  out.line_switched = path.update({navigation.x, navigation.y});
  out.mission_complete = path.complete();
  out.line = path.active_index();
  out.frame = path.active_line().frame({navigation.x, navigation.y}, navigation.psi);
  return out;
}

/// A heading law commands no yaw rate. It reports the measured one as r_ref,
/// so that the log's r_ref column and the effort indices computed from it
/// (dr_mean) say what the yaw rate did, comparable with the MPC's reference,
/// which its yaw-rate loop tracks.
void set_heading_reference(GuidanceOutput& out, const Navigation& navigation, double heading,
                           double surge_speed) {
  out.kind = ReferenceKind::kHeading;
  out.heading_ref = heading;
  out.r_ref = navigation.r;
  out.surge_ref = surge_speed;
}

}  // namespace

LcfGuidance::LcfGuidance(LcfParameters parameters, path::PathFollower path, double surge_speed)
    : parameters_(parameters), path_(std::move(path)), surge_speed_(surge_speed) {
  validate(parameters_);
  require_positive("surge_speed", surge_speed);
}

GuidanceOutput LcfGuidance::step(const Navigation& navigation) {
  GuidanceOutput out = begin_sample(path_, navigation);
  const path::Line& line = path_.active_line();
  if (out.line_switched || !has_previous_) {
    target_s_ = std::clamp(out.frame.s, 0.0, line.length());
  } else {
    // Explicit Euler over the last interval with the current measurement.
    const double s1 = out.frame.s - target_s_;
    const double speed = navigation.u * std::cos(out.frame.beta) + parameters_.k_target * s1;
    target_s_ += (navigation.t - previous_t_) * speed;
  }
  previous_t_ = navigation.t;
  has_previous_ = true;

  const double y1 = out.frame.d;  // the target's normal is the line's normal
  const double s1 = out.frame.s - target_s_;
  lyapunov_ = 0.5 * (s1 * s1 + y1 * y1);
  const double delta = -parameters_.approach_angle * std::tanh(parameters_.k_delta * y1);
  set_heading_reference(out, navigation, line.heading() + delta, surge_speed_);
  return out;
}

IlosGuidance::IlosGuidance(IlosParameters parameters, path::PathFollower path, double surge_speed)
    : parameters_(parameters), path_(std::move(path)), surge_speed_(surge_speed) {
  validate(parameters_);
  require_positive("surge_speed", surge_speed);
}

GuidanceOutput IlosGuidance::step(const Navigation& navigation) {
  GuidanceOutput out = begin_sample(path_, navigation);
  const double d = out.frame.d;
  const double delta = parameters_.lookahead;
  const double sigma = parameters_.sigma;
  if (out.line_switched || !has_previous_) {
    y_int_ = 0.0;
  } else {
    // Explicit Euler. The denominator slows the integration while the vehicle
    // is far from the line: the law's own anti-windup.
    const double e = d + sigma * y_int_;
    y_int_ += (navigation.t - previous_t_) * delta * d / (e * e + delta * delta);
  }
  previous_t_ = navigation.t;
  has_previous_ = true;
  out.d_int = y_int_;
  const double heading = path_.active_line().heading() - std::atan((d + sigma * y_int_) / delta);
  set_heading_reference(out, navigation, heading, surge_speed_);
  return out;
}

}  // namespace mpcg::guidance
