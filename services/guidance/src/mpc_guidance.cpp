#include "mpcg/guidance/mpc_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

namespace {

mpc::MpcSettings with_path_model(mpc::MpcSettings settings, bool on) {
  settings.path_model = settings.path_model || on;
  return settings;
}

}  // namespace

MpcGuidance::MpcGuidance(
    const mpc::MpcSettings& settings, path::PathFollower path, double surge_speed,
    const std::optional<navigation::CurrentEstimatorSettings>& current_estimator)
    : LineFollowingLaw(std::move(path), surge_speed),
      solver_(with_path_model(settings, current_estimator.has_value())) {
  if (current_estimator) estimator_.emplace(*current_estimator);
}

bool MpcGuidance::inside_integration_zone(double d) const {
  const double zone = solver_.settings().d_int_zone;
  return zone <= 0.0 || std::abs(d) < zone;
}

void MpcGuidance::step_on_line(const Navigation& navigation, std::optional<double> dt,
                               GuidanceOutput& out) {
  if (estimator_) {
    estimator_->update({navigation.t, navigation.x, navigation.y, navigation.psi, navigation.u});
  }
  if (out.line_switched && !dt) solver_.reset();  // a corner: the old plan is another line's
  if (dt) {
    if (inside_integration_zone(previous_d_) && inside_integration_zone(out.frame.d)) {
      d_int_ += 0.5 * *dt * (previous_d_ + out.frame.d);
    }
  } else {
    // A new line starts from 0; a resumed one from the predecessor's d_int.
    d_int_ = resume_ && resume_->line == out.line ? resume_->d_int : 0.0;
  }
  resume_.reset();
  previous_d_ = out.frame.d;
  out.d_int = d_int_;

  const mpc::MpcSolution solution =
      solver_.solve({out.frame.d, out.frame.beta, d_int_},
                    preview(out.frame.s, path().active_segment().heading_at(out.frame.s)));
  out.kind = ReferenceKind::kYawRate;
  out.r_ref = solution.r_ref;
  out.solver = SolverReport{solution.status, solution.source};
  out.iterations = solution.iterations;
  out.solve_ms = solution.solve_ms;
}

mpc::PathPreview MpcGuidance::preview(double s, double path_heading) const {
  const mpc::MpcSettings& settings = solver_.settings();
  if (!settings.path_model) return {};
  mpc::PathPreview preview;
  preview.along_speed = settings.U;
  // The filter's mean is the minimum-variance estimate from its prior (no
  // current) and the fixes so far, so the model takes it from the second
  // fix on instead of waiting for `valid`: waiting let the current set the
  // vehicle off the path for the first half minute.
  if (estimator_ && estimator_->estimate().samples >= 2) {
    const navigation::CurrentEstimate& nu = estimator_->estimate();
    const double c = std::cos(path_heading), sn = std::sin(path_heading);
    preview.nu_along = nu.nu_x * c + nu.nu_y * sn;
    preview.nu_across = -nu.nu_x * sn + nu.nu_y * c;
    preview.along_speed = std::max(0.0, settings.U + preview.nu_along);
  }
  preview.curvature = path().curvature_ahead(s, preview.along_speed * settings.Tp);
  return preview;
}

void MpcGuidance::resume(const LawResume& state) {
  resume_ = state;
  if (estimator_ && state.current) estimator_->resume(*state.current, state.t);
}

std::optional<navigation::CurrentEstimate> MpcGuidance::current_estimate() const {
  if (!estimator_) return std::nullopt;
  return estimator_->estimate();
}

std::vector<mpc::PredictedPoint> MpcGuidance::prediction() const {
  const mpc::MpcSettings& settings = solver_.settings();
  return solver_.predicted_horizon(settings.Tp / settings.Nsteps);
}

}  // namespace mpcg::guidance
