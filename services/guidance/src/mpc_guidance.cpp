#include "mpcg/guidance/mpc_guidance.hpp"

#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

MpcGuidance::MpcGuidance(const mpc::MpcSettings& settings, path::PathFollower path,
                         double surge_speed)
    : solver_(settings), path_(std::move(path)), surge_speed_(surge_speed) {
  require_positive("surge_speed", surge_speed);
}

bool MpcGuidance::inside_integration_zone(double d) const {
  const double zone = solver_.settings().d_int_zone;
  return zone <= 0.0 || std::abs(d) < zone;
}

GuidanceOutput MpcGuidance::step(const Navigation& navigation) {
  validate(navigation);
  GuidanceOutput out;
  out.line_switched = path_.update({navigation.x, navigation.y});
  out.mission_complete = path_.complete();
  out.line = path_.active_index();
  out.frame = path_.active_line().frame({navigation.x, navigation.y}, navigation.psi);

  if (out.line_switched) {
    solver_.reset();
    has_previous_ = false;
  }
  if (has_previous_) {
    if (inside_integration_zone(previous_d_) && inside_integration_zone(out.frame.d)) {
      d_int_ += 0.5 * (navigation.t - previous_t_) * (previous_d_ + out.frame.d);
    }
  } else {
    d_int_ = 0.0;
  }
  previous_d_ = out.frame.d;
  previous_t_ = navigation.t;
  has_previous_ = true;
  out.d_int = d_int_;

  const mpc::MpcSolution solution = solver_.solve({out.frame.d, out.frame.beta, d_int_});
  out.kind = ReferenceKind::kYawRate;
  out.r_ref = solution.r_ref;
  out.surge_ref = surge_speed_;
  out.solver = SolverReport{solution.status, solution.source};
  out.iterations = solution.iterations;
  out.solve_ms = solution.solve_ms;
  return out;
}

std::vector<mpc::PredictedPoint> MpcGuidance::prediction() const {
  const mpc::MpcSettings& settings = solver_.settings();
  return solver_.predicted_horizon(settings.Tp / settings.Nsteps);
}

}  // namespace mpcg::guidance
