// The field's baseline guidance laws, both setting a heading reference that a
// PID heading controller tracks (equations and sources: docs/baselines.md):
//  - LcfGuidance: Lyapunov-based virtual-target path following of Lapierre,
//    Soetanto and Pascoal (2003), as used on Charlie by Bibuli et al. (2009);
//    the paper's LCF-PID baseline (section V).
//  - IlosGuidance: integral line-of-sight of Borhaug, Pavlov and Pettersen
//    (2008); with sigma = 0 the plain (proportional) line of sight.
// Neither bounds the yaw rate: the heading loop decides it.
#pragma once

#include "mpcg/guidance/guidance_law.hpp"
#include "mpcg/guidance/guidance_settings.hpp"
#include "mpcg/path/path_follower.hpp"

namespace mpcg::guidance {

/// A virtual target P moves along the active line at
///   s_P' = u cos(beta) + k_target (s - s_P),
/// the choice that makes V = (s1^2 + y1^2) / 2 (s1 = s - s_P, y1 the
/// cross-track error in P's frame) decrease once the heading follows
///   psi_ref = psi_L + delta(y1),  delta(y1) = -theta_a tanh(k_delta y1):
///   V' = -k_target s1^2 + u y1 sin(delta(y1)) <= 0.
/// On a straight line y1 = d wherever P is. P starts at the vehicle's
/// projection on each new line (clamped to the line), so s1(0) = 0.
class LcfGuidance final : public LineFollowingLaw {
 public:
  LcfGuidance(LcfParameters parameters, path::PathFollower path, double surge_speed);

  std::string name() const override { return "lcf"; }

  /// Along-track position of the virtual target on the active line, m.
  double target_s() const { return target_s_; }
  /// The Lyapunov function (s1^2 + y1^2) / 2 at the last sample, m^2.
  double lyapunov() const { return lyapunov_; }

 private:
  void step_on_line(const Navigation& navigation, std::optional<double> dt,
                    GuidanceOutput& out) override;

  LcfParameters parameters_;
  double target_s_ = 0.0;
  double lyapunov_ = 0.0;
};

/// psi_ref = psi_L - atan((d + sigma y_int) / Delta),
/// y_int' = Delta d / ((d + sigma y_int)^2 + Delta^2),
/// with y_int restarting at 0 on each new line. The integral state settles
/// where the lookahead angle cancels the current across the line, so d -> 0;
/// with sigma = 0 the vehicle crabs at the offset d = -Delta tan(asin(nu_n/U)).
/// y_int is reported in GuidanceOutput::d_int (unit s).
class IlosGuidance final : public LineFollowingLaw {
 public:
  IlosGuidance(IlosParameters parameters, path::PathFollower path, double surge_speed);

  std::string name() const override { return parameters_.sigma > 0.0 ? "ilos" : "los"; }

  double y_int() const { return y_int_; }

 private:
  void step_on_line(const Navigation& navigation, std::optional<double> dt,
                    GuidanceOutput& out) override;

  IlosParameters parameters_;
  double y_int_ = 0.0;
};

}  // namespace mpcg::guidance
