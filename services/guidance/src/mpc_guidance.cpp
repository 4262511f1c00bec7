#include "mpcg/guidance/mpc_guidance.hpp"

#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

MpcGuidance::MpcGuidance(const mpc::MpcSettings& settings, path::PathFollower path,
                         double surge_speed)
    : LineFollowingLaw(std::move(path), surge_speed), solver_(settings) {}

bool MpcGuidance::inside_integration_zone(double d) const {
  const double zone = solver_.settings().d_int_zone;
  return zone <= 0.0 || std::abs(d) < zone;
}

void MpcGuidance::step_on_line(const Navigation& /*navigation*/, std::optional<double> dt,
                               GuidanceOutput& out) {
  if (out.line_switched && !dt) solver_.reset();  // a corner: the old plan is another line's
  if (dt) {
    if (inside_integration_zone(previous_d_) && inside_integration_zone(out.frame.d)) {
      d_int_ += 0.5 * *dt * (previous_d_ + out.frame.d);
    }
  } else {
    d_int_ = 0.0;
  }
  previous_d_ = out.frame.d;
  out.d_int = d_int_;

  const mpc::MpcSolution solution =
      solver_.solve({out.frame.d, out.frame.beta, d_int_}, preview(out.frame.s));
  out.kind = ReferenceKind::kYawRate;
  out.r_ref = solution.r_ref;
  out.solver = SolverReport{solution.status, solution.source};
  out.iterations = solution.iterations;
  out.solve_ms = solution.solve_ms;
}

mpc::PathPreview MpcGuidance::preview(double s) const {
  const mpc::MpcSettings& settings = solver_.settings();
  if (!settings.path_model) return {};
  mpc::PathPreview preview;
  preview.along_speed = settings.U;
  preview.curvature = path().curvature_ahead(s, settings.U * settings.Tp);
  return preview;
}

std::vector<mpc::PredictedPoint> MpcGuidance::prediction() const {
  const mpc::MpcSettings& settings = solver_.settings();
  return solver_.predicted_horizon(settings.Tp / settings.Nsteps);
}

}  // namespace mpcg::guidance
