// Semantic checks of the messages a process receives, and the conversions
// from mission and configuration messages to the components' inputs.
//
// Each check throws mpcg::InputError naming the first bad field in the
// message's own terms ("NavState.x", "Mission.waypoints",
// "GuidanceConfig.Tp"), so the processes can log and count the reason and
// carry on with their previous state.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mpcg/common/range.hpp"
#include "mpcg/dds/messages.hpp"
#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/navigation/current_estimator.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/path/path.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::checks {

/// Plausibility limits of a navigation solution. Far beyond any vehicle
/// mpcg steers; what they catch is a corrupted or unit-confused field.
struct NavLimits {
  double max_abs_position = ranges::kPosition.high;  ///< m, from the earth-frame origin
  double max_abs_heading = 1.0e6;                    ///< rad (simulators integrate psi freely)
  double max_abs_surge = 20.0;                       ///< m/s
  double max_abs_yaw_rate = 10.0;                    ///< rad/s
  double max_depth = 12000.0;                        ///< m
};

/// vehicle_id non-empty; every number finite and within `limits`; quality in
/// (0, 1] (0 means "unusable" in the IDL).
void check(const msg::NavState& nav, const NavLimits& limits = {});

/// vehicle_id non-empty; surge_speed, switch_distance, turn_radius and the
/// waypoints (or the lawnmower's origin, legs and spacing) within their
/// ranges (mpcg::ranges, as the command line's U, switch-distance and
/// turn-radius); the MPC law; a path with at least two distinct waypoints
/// whose arcs fit the legs (mission_path). Names the field:
/// "Mission.surge_speed: must be in (0, 10] m/s, got 1e+300".
void check(const msg::Mission& mission);

/// The mission's waypoints (kWaypoints) or its lawnmower expanded
/// (mpcg::path::lawnmower_waypoints). Checks all but the turn radius.
std::vector<path::Point> mission_waypoints(const msg::Mission& mission);

/// The mission's path: its waypoints joined by tangent arcs of turn_radius
/// (path::Path::from_waypoints, as scenarios::mission_path). Throws
/// mpcg::InputError naming the field ("Mission.turn_radius" for a negative
/// or non-finite radius, or one whose arcs do not fit a leg).
path::Path mission_path(const msg::Mission& mission);

/// `base` with every field the configuration carries, checked by
/// mpc::validate against the ranges the command line uses (mpcg::ranges),
/// field names prefixed "GuidanceConfig." ("GuidanceConfig.Tp: must be in
/// [0.1, 300] s, got 1e+300", "GuidanceConfig.tol"). `U` is the model
/// speed, which comes with the mission rather than the configuration.
mpc::MpcSettings to_mpc_settings(const msg::GuidanceConfig& config, mpc::MpcSettings base,
                                 double U);
/// The current estimator a configuration asks for: empty when
/// current_estimation is off, else its settings checked by
/// navigation::validate (fields named "GuidanceConfig.current_estimator.gate", ...).
std::optional<navigation::CurrentEstimatorSettings> to_estimator_settings(
    const msg::GuidanceConfig& config);
/// The configuration that reproduces `settings` and `estimator` (the reverse
/// of the two above).
msg::GuidanceConfig to_guidance_config(
    const mpc::MpcSettings& settings,
    const std::optional<navigation::CurrentEstimatorSettings>& estimator = std::nullopt);

/// Finite fields, |r_ref| <= r_max (the guidance's bound; r_max <= 0 skips
/// that test), u_ref >= 0.
void check(const msg::YawRateReference& reference, double r_max = 0.0);

/// Finite fields.
void check(const msg::ActuatorCommand& command);

/// The vehicle state a NavState measures (x, y, psi, u, r), as the
/// low-level controllers take it.
vehicle::VehicleState vehicle_state(const msg::NavState& nav);

}  // namespace mpcg::checks
