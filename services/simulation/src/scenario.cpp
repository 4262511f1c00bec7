#include "mpcg/simulation/scenario.hpp"

#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/path/line.hpp"

namespace mpcg::simulation {

mpc::MpcSettings simulation_mpc_defaults() {
  mpc::MpcSettings settings;
  settings.ipopt.max_solve_time = 2.0;
  return settings;
}

mpc::MpcSettings effective_mpc(const Scenario& scenario) {
  mpc::MpcSettings settings = scenario.mpc;
  settings.U = scenario.U;
  settings.r_max = scenario.r_max;
  settings.Ts = scenario.Ts;
  return settings;
}

void validate(const Scenario& s) {
  path::lines_from_waypoints(s.waypoints);  // throws for fewer than two distinct waypoints
  require_non_negative("switch-distance", s.switch_distance);
  require_finite("d0", s.d0);
  require_finite("beta0", s.beta0);
  require_finite("s0", s.s0);
  require_positive("U", s.U);
  require_positive("rmax-deg", s.r_max);
  require_finite("current-x", s.current.x);
  require_finite("current-y", s.current.y);
  require_positive("Ts", s.Ts);
  require_positive("duration", s.duration);
  if (s.rk4_substeps < 1) throw InputError("rk4-substeps", "must be >= 1");
  require_positive("epsilon", s.epsilon);
  if (s.vehicle == VehicleKind::kDynamic) vehicle::validate(s.dynamics);
  mpc::validate(effective_mpc(s));
}

const char* to_string(VehicleKind kind) {
  return kind == VehicleKind::kKinematic ? "kinematic" : "dynamic";
}

VehicleKind parse_vehicle(const std::string& text, const std::string& field) {
  if (text == "kinematic") return VehicleKind::kKinematic;
  if (text == "dynamic") return VehicleKind::kDynamic;
  throw InputError(field, "must be 'kinematic' or 'dynamic', got '" + text + "'");
}

}  // namespace mpcg::simulation
