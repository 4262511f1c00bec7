// The DDS system's real-time loop in one process, on a simulated clock, with
// a FaultChannel between the vehicle's NavState and the guidance:
//
//   VehicleSimulator --NavState--> FaultChannel --> GuidanceService
//          ^        \--NavState (clean)--> LowLevelService <--YawRateReference
//          \---------------ActuatorCommand---------/
//
// The services run as in the processes in real time (stale NavState gives
// safe references, stale references safe holds; each Ts the server and the
// controller tick half a Ts after the vehicle writes), but the clock is
// simulated and the MPC has the simulator's solve budget, so a run repeats
// exactly whatever the machine's load. It records every reference the
// guidance produced, and how long the vehicle took to get back to its line
// once the faults stopped.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mpcg/faults/fault_channel.hpp"
#include "mpcg/scenario/scenario.hpp"
#include "mpcg/service/counters.hpp"

namespace mpcg::faults {

struct FaultLoopOptions {
  /// The vehicle, its start, the current, the mission (waypoints, U,
  /// switch distance), r_max, Ts and the longest run (duration).
  scenarios::Scenario scenario;
  /// The faults on the guidance's NavState (times in s of the run).
  FaultSettings faults;
  double tick = 0.005;            ///< s, the loop's resolution (delays are rounded up to it)
  double stale_after = 0.5;       ///< s, for both services, as the processes' default
  double recovered_within = 0.5;  ///< m: |d| below this counts as back on the line
  double recovered_for = 10.0;    ///< s it must stay below it
  std::string vehicle_id = "asv-1";
};

/// One sample of the vehicle (every Ts): where it truly was against the
/// line the guidance was following, and the reference it was flying.
struct LoopSample {
  double t = 0.0;
  double x = 0.0, y = 0.0;
  int line = 0;
  double d = 0.0;      ///< m, true cross-track error on `line`
  double r_ref = 0.0;  ///< rad/s, the latest reference's
};

struct FaultLoopResult {
  FaultCounts faults;
  double r_max = 0.0;            ///< rad/s, the bound
  std::uint64_t references = 0;  ///< every reference produced (answers and safe ones)
  std::uint64_t stale_references = 0;
  std::uint64_t out_of_bound = 0;  ///< references with |r_ref| > r_max (must be 0)
  double max_abs_r_ref = 0.0;      ///< rad/s, over every reference
  double max_abs_command = 0.0;    ///< rad/s, over every actuator yaw-rate command
  service::Counters guidance;      ///< GuidanceService's totals
  service::Counters low_level;     ///< LowLevelService's
  bool mission_complete = false;
  double completed_at = std::numeric_limits<double>::quiet_NaN();  ///< s
  /// s from the end of the faults (FaultSettings::stop) until |d| stayed
  /// below recovered_within for recovered_for (or to the mission's end);
  /// NaN if it never did.
  double recovery_time = std::numeric_limits<double>::quiet_NaN();
  double max_abs_d_during_faults = 0.0;  ///< m
  std::vector<LoopSample> samples;
};

/// Runs until the mission is complete or the scenario's duration. Throws
/// mpcg::InputError for bad options.
FaultLoopResult run_fault_loop(const FaultLoopOptions& options);

/// The samples as CSV: t,x,y,line,d,r_ref.
void write_samples_csv(const std::string& file, const FaultLoopResult& result);

/// One line of figures: faults, bound, recovery, completion.
std::string summary_line(const FaultLoopResult& result);

}  // namespace mpcg::faults
