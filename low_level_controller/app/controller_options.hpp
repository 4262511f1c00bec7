// What the low_level_controller's two adapters share: the process's
// options and the service they make of them.
#pragma once

#include <string>
#include <vector>

#include "mpcg/low_level/low_level_service.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace mpcg::low_level_controller {

struct ControllerOptions {
  process::ProcessOptions process;
  std::string vehicle;  // empty: every vehicle
  double stale_after = 0.5;
  // Lock-step: a hold here breaks the run's repeatability, so it waits long
  // enough for a slow solve on a busy machine (0.25 s did not, once in a
  // loaded CI run); vehicle_sim's command timeout (2 s) stays above it.
  double reference_timeout = 1.0;
  std::vector<std::string> namespaces;  ///< --ros2: the vehicles served, normalized
};

inline low_level::LowLevelServiceOptions service_options(const ControllerOptions& o,
                                                         const scenarios::Scenario& scenario) {
  low_level::LowLevelServiceOptions s;
  s.actuation = scenarios::actuation_of(scenario.vehicle);
  s.gains = scenario.low_level;
  s.model = scenario.dynamics;
  s.ts = scenario.Ts;
  s.stale_after = o.stale_after;
  s.lockstep = o.process.lockstep;
  s.reference_timeout = o.reference_timeout;
  s.r_max = scenario.r_max;
  return s;
}

/// --ros2 (docs/ros2.md): cmd_vel and odometry in, Wrench out, until
/// SIGINT/SIGTERM.
int run_ros2_controller(const ControllerOptions& options, const scenarios::Scenario& scenario);

}  // namespace mpcg::low_level_controller
