#include "mpcg/guidance/baseline_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

namespace {

/// A heading law commands no yaw rate. It reports the measured one as r_ref,
/// so that the log's r_ref column and the effort indices computed from it
/// (dr_mean) say what the yaw rate did, comparable with the MPC's reference,
/// which its yaw-rate loop tracks.
void set_heading_reference(GuidanceOutput& out, const Navigation& navigation, double heading) {
  out.kind = ReferenceKind::kHeading;
  out.heading_ref = heading;
  out.r_ref = navigation.r;
}

}  // namespace

LcfGuidance::LcfGuidance(LcfParameters parameters, path::PathFollower path, double surge_speed)
    : LineFollowingLaw(std::move(path), surge_speed), parameters_(parameters) {
  validate(parameters_);
}

void LcfGuidance::step_on_line(const Navigation& navigation, std::optional<double> dt,
                               GuidanceOutput& out) {
  const path::Segment& segment = path().active_segment();
  // The target restarts on every new segment: its s is the segment's own.
  if (!dt || out.line_switched) {
    target_s_ = std::clamp(out.frame.s, 0.0, segment.length());
  } else {
    // Explicit Euler over the last interval with the current measurement.
    const double s1 = out.frame.s - target_s_;
    const double speed = navigation.u * std::cos(out.frame.beta) + parameters_.k_target * s1;
    target_s_ += *dt * speed;
  }

  // On a line the target's normal is the line's; on an arc y1 is taken as the
  // vehicle's own d, the target's frame approximated by the vehicle's.
  const double y1 = out.frame.d;
  const double s1 = out.frame.s - target_s_;
  lyapunov_ = 0.5 * (s1 * s1 + y1 * y1);
  const double delta = -parameters_.approach_angle * std::tanh(parameters_.k_delta * y1);
  set_heading_reference(out, navigation, segment.heading_at(out.frame.s) + delta);
}

IlosGuidance::IlosGuidance(IlosParameters parameters, path::PathFollower path, double surge_speed)
    : LineFollowingLaw(std::move(path), surge_speed), parameters_(parameters) {
  validate(parameters_);
}

void IlosGuidance::step_on_line(const Navigation& navigation, std::optional<double> dt,
                                GuidanceOutput& out) {
  const double d = out.frame.d;
  const double delta = parameters_.lookahead;
  const double sigma = parameters_.sigma;
  if (!dt) {
    y_int_ = 0.0;
  } else {
    // Explicit Euler. The denominator slows the integration while the vehicle
    // is far from the line: the law's own anti-windup.
    const double e = d + sigma * y_int_;
    y_int_ += *dt * delta * d / (e * e + delta * delta);
  }
  out.d_int = y_int_;
  const double heading =
      path().active_segment().heading_at(out.frame.s) - std::atan((d + sigma * y_int_) / delta);
  set_heading_reference(out, navigation, heading);
}

}  // namespace mpcg::guidance
