// One closed-loop scenario: the mission, the vehicle, the environment and
// the guidance parameters. The defaults are the paper's simulation
// (section IV, shared/spec/scenarios.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mpcg/control/low_level_controller.hpp"
#include "mpcg/guidance/baseline_guidance.hpp"
#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/navigation/navigation_filter.hpp"
#include "mpcg/navigation/position_sensor.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/vehicle/dynamic_model.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::simulation {

enum class VehicleKind { kKinematic, kDynamic };

/// The guidance law: the paper's MPC (yaw-rate reference), or a heading
/// baseline (docs/baselines.md), for which the low-level controller runs in
/// heading mode.
enum class GuidanceKind { kMpc, kLcf, kIlos, kLos };

/// What the vehicle's sensors report (simulation::NavigationSource): the
/// position from the truth (ideal) or a sensor's fixes through the
/// navigation filter; on top, optional white Gaussian noise per sample
/// (sigmas, default 0: off) on position, heading, yaw rate and surge.
struct NavigationSettings {
  navigation::SensorKind sensor = navigation::SensorKind::kIdeal;
  std::uint64_t seed = 1;  ///< of the sensor noise: same seed, same run
  navigation::FilterSettings filter;
  double position_sigma = 0.0;  ///< m per axis
  double heading_sigma = 0.0;   ///< rad
  double yaw_rate_sigma = 0.0;  ///< rad/s
  double surge_sigma = 0.0;     ///< m/s
};

/// The MPC defaults for simulated time. The per-solve wall-time budget is
/// 2 s instead of the real-time 0.1 s: a simulated run must give the same
/// trajectory however loaded the machine is (parallel tuning, CI), and its
/// solve-time statistics still show what real time would have cost.
mpc::MpcSettings simulation_mpc_defaults();

struct Scenario {
  /// The MPC's parameters (Tp, Nsteps, weights, model, ...). Its U and r_max
  /// are overwritten from `U` and `r_max` below, which the whole loop shares.
  mpc::MpcSettings mpc = simulation_mpc_defaults();

  /// The mission: a line through the origin along the earth y axis.
  std::vector<path::Point> waypoints{{0.0, 0.0}, {0.0, 100.0}};
  double switch_distance = 0.0;  ///< m, switch legs this far before a line's end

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

  GuidanceKind guidance = GuidanceKind::kMpc;
  guidance::LcfParameters lcf;
  guidance::IlosParameters ilos;  ///< LOS uses its lookahead with sigma = 0

  NavigationSettings navigation;

  VehicleKind vehicle = VehicleKind::kKinematic;
  vehicle::DynamicParameters dynamics;
  control::LowLevelGains low_level;
};

/// The MPC settings as the loop uses them (U, r_max, Ts from the scenario).
mpc::MpcSettings effective_mpc(const Scenario& scenario);

/// Throws mpcg::InputError naming the first bad field.
void validate(const Scenario& scenario);

const char* to_string(VehicleKind kind);
VehicleKind parse_vehicle(const std::string& text, const std::string& field = "vehicle");

const char* to_string(GuidanceKind kind);
/// "mpc" | "lcf" | "ilos" | "los"; throws mpcg::InputError naming `field`.
GuidanceKind parse_guidance(const std::string& text, const std::string& field = "guidance");

/// The paper's experiments (section V) in simulation, by name: "surface"
/// (GPS) or "underwater" (USBL); the same as config/experiment-*.yaml.
/// Throws mpcg::InputError ("scenario") for another name.
Scenario experiment_scenario(const std::string& name);

}  // namespace mpcg::simulation
