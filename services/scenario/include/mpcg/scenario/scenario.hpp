// One closed-loop scenario: the mission, the vehicle, the environment and
// the guidance parameters. A default-constructed Scenario is the paper's
// simulation (section IV, docs/scenarios.md) with the paper's OCP; what a
// user gets without flags is that scenario with the mission preset's
// guidance settings (apply_preset, docs/survey.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mpcg/control/low_level_controller.hpp"
#include "mpcg/guidance/guidance_settings.hpp"
#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/navigation/current_estimator.hpp"
#include "mpcg/navigation/navigation_source.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/path/path.hpp"
#include "mpcg/vehicle/dynamic_model.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::scenarios {

enum class VehicleKind { kKinematic, kDynamic };

/// Where a scenario's guidance settings start from, before its config file
/// and flags (docs/scenarios.md, "Presets").
enum class Preset {
  /// The defaults for survey missions: the path model, current estimation,
  /// anti-windup of d_int and the weights the mission tuning picked.
  kMission,
  /// The paper's OCP exactly: the straight-line model with the stage-1
  /// weights, no estimation, no anti-windup, corner switching.
  kPaper,
};

struct Scenario {
  /// The preset the guidance settings below started from (apply_preset).
  Preset preset = Preset::kPaper;

  /// The MPC's parameters (Tp, Nsteps, weights, model, ...). Its U and r_max
  /// are overwritten from `U` and `r_max` below, which the whole loop shares.
  mpc::MpcSettings mpc = mpc::simulated_time_settings();

  /// The mission: a line through the origin along the earth y axis.
  std::vector<path::Point> waypoints{{0.0, 0.0}, {0.0, 100.0}};
  double switch_distance = 0.0;  ///< m, switch legs this far before a line's end
  /// m, the radius of the arcs that join the lines (path::Path); 0: corners.
  double turn_radius = 0.0;

  // Initial state relative to the first line (the controller model's d0,
  // beta0 of the paper; d_int0 = 0).
  double d0 = 0.0;     ///< m
  double beta0 = kPi;  ///< rad: pointing backwards along the line
  double s0 = 0.0;     ///< m

  double U = 0.5;                   ///< m/s, surge speed through the water
  double r_max = deg_to_rad(20.0);  ///< rad/s, yaw-rate bound of the guidance
  vehicle::Current current{0.2, 0.0};

  double Ts = 0.125;               ///< s, guidance sample time
  double duration = 120.0;         ///< s of simulated time
  int rk4_substeps = 4;            ///< RK4 steps per Ts for the vehicle
  double epsilon = 0.1;            ///< m, the steady-state zone of the indices
  bool stop_when_complete = true;  ///< end the run when the last line's end is passed

  guidance::LawKind guidance = guidance::LawKind::kMpc;
  guidance::LcfParameters lcf;
  guidance::IlosParameters ilos;  ///< LOS uses its lookahead with sigma = 0

  navigation::NavigationSettings navigation;
  /// The MPC estimates the current from its navigation and predicts with it
  /// (docs/navigation.md, "Current estimation"); off: it uses mpc.nu_hat.
  bool current_estimation = false;
  navigation::CurrentEstimatorSettings current_estimator;

  VehicleKind vehicle = VehicleKind::kKinematic;
  vehicle::DynamicParameters dynamics;
  control::LowLevelGains low_level;
};

/// Sets the guidance settings of `preset` (the MPC's horizon, weights and
/// model, d_int's anti-windup, current estimation; the paper's also corner
/// switching, turn radius 0); the mission (otherwise), the vehicle and the
/// environment stay as they are.
void apply_preset(Scenario& scenario, Preset preset);

/// Scenario{} with apply_preset(preset): what a command starts from.
Scenario preset_scenario(Preset preset = Preset::kMission);

const char* to_string(Preset preset);
/// "mission" | "paper"; throws mpcg::InputError naming `field`.
Preset parse_preset(const std::string& text, const std::string& field = "preset");

/// The MPC settings as the loop uses them (U, r_max, Ts from the scenario).
mpc::MpcSettings effective_mpc(const Scenario& scenario);

/// Most samples (duration / Ts) one run may have: its log keeps a row per
/// sample in memory (24 h at the default 0.125 s is 691200).
inline constexpr double kMaxRunSamples = 1e6;

/// Throws mpcg::InputError naming the first bad field: a value outside its
/// range (check_ranges), duration / Ts > kMaxRunSamples ("duration"), a
/// mission the path cannot be built from, turns the yaw-rate bound cannot fly.
void validate(const Scenario& scenario);

const char* to_string(VehicleKind kind);
/// What a vehicle of `kind` is commanded with: speed and yaw rate
/// (kinematic) or force and torque (dynamic).
vehicle::ActuationKind actuation_of(VehicleKind kind);
VehicleKind parse_vehicle(const std::string& text, const std::string& field = "vehicle");

/// The mission's path: the waypoints' lines joined by arcs of turn_radius.
path::Path mission_path(const Scenario& scenario);

/// The vehicle model a scenario asks for, with its current.
std::unique_ptr<vehicle::VehicleModel> make_vehicle(const Scenario& scenario);

/// The vehicle's state at t = 0: d0, beta0, s0 relative to the first line,
/// surge U, no yaw rate (what both the in-process loop and vehicle_sim start from).
vehicle::VehicleState initial_state(const Scenario& scenario);

/// The paper's experiments (section V) in simulation, by name: "surface"
/// (GPS) or "underwater" (USBL); the same as config/experiment-*.yaml.
/// Throws mpcg::InputError ("scenario") for another name.
Scenario experiment_scenario(const std::string& name);

}  // namespace mpcg::scenarios
