// Model predictive guidance (the paper's MPC) over a mission's lines.
#pragma once

#include "mpcg/guidance/guidance_law.hpp"
#include "mpcg/mpc/mpc_solver.hpp"
#include "mpcg/navigation/current_estimator.hpp"
#include "mpcg/path/path_follower.hpp"

namespace mpcg::guidance {

/// Each sample: update the active line (switching legs), form (d, beta,
/// d_int) in the line's frame, solve the MPC and return its first control.
///
/// d_int integrates the measured d with the trapezoidal rule and restarts at
/// 0 on every new line, as the paper's d_int0 = 0; with settings.d_int_zone
/// > 0 it holds its value while |d| is outside the zone (conditional
/// integration, the classic anti-windup). The MPC's warm start is
/// dropped on a switch, since the old plan belongs to another line.
class MpcGuidance final : public LineFollowingLaw {
 public:
  /// `surge_speed` is the reference passed on to the low-level controller
  /// (and should equal settings.U, the MPC's model speed).
  /// With `current_estimator`, the law estimates the current from its
  /// navigation and gives the model its components across and along the
  /// path; the estimate reaches the model through the path preview, so this
  /// switches settings.path_model on.
  MpcGuidance(const mpc::MpcSettings& settings, path::PathFollower path, double surge_speed,
              const std::optional<navigation::CurrentEstimatorSettings>& current_estimator = {});

  std::string name() const override { return "mpc"; }
  /// The last successful plan, one point per control interval.
  std::vector<mpc::PredictedPoint> prediction() const override;

  const mpc::MpcSolver& solver() const { return solver_; }
  /// The current estimate, if the law estimates one.
  std::optional<navigation::CurrentEstimate> current_estimate() const override;
  void resume(const LawResume& state) override;

 private:
  void step_on_line(const Navigation& navigation, std::optional<double> dt,
                    GuidanceOutput& out) override;
  bool inside_integration_zone(double d) const;
  /// The path ahead of local arc length s, for the path model (else empty).
  mpc::PathPreview preview(double s, double path_heading) const;

  mpc::MpcSolver solver_;
  std::optional<navigation::CurrentEstimator> estimator_;
  double d_int_ = 0.0;
  double previous_d_ = 0.0;
  std::optional<LawResume> resume_;  // until the first sample
};

}  // namespace mpcg::guidance
