// The simulated vehicle behind the vehicle_sim process: the scenario's
// vehicle model, initial state and current, stepped one Ts at a time with the
// latest actuator command. No middleware: vehicle_sim/app wraps it in DDS.
//
// Lock-step (simulated time): NavState seq k carries t = k Ts; the step to
// k + 1 waits for the ActuatorCommand answering seq k (answered()), and
// integrates exactly what the in-process loop integrates, so a multi-process
// run repeats `mpcg simulate` of the same scenario.
// Real time: step() integrates with whatever command came last.
//
// Commands going stale (the low-level controller down): once commands have
// flowed, a sample whose command is command_timeout late (lock-step: since
// the sample's NavState first went out; real time: since the last command)
// is integrated with the safe command instead: no yaw rate (kinematic) or no
// yaw torque (dynamic), the last surge speed or surge force held. Counted
// (one deadline miss per episode, safe_steps() per sample) and logged.
//
// The NavState reports what navigation::NavigationSource measures (the
// truth unless the scenario adds a sensor or noise), drawn once per seq.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "mpcg/dds/messages.hpp"
#include "mpcg/navigation/navigation_source.hpp"
#include "mpcg/scenario/scenario.hpp"
#include "mpcg/service/counters.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::vehicle_service {

class VehicleSimulator {
 public:
  /// Validates `scenario` (mpcg::InputError naming the key); command_timeout
  /// in s of wall time (> 0).
  VehicleSimulator(const scenarios::Scenario& scenario, std::string vehicle_id, bool lockstep,
                   double command_timeout = 1.0);
  ~VehicleSimulator();

  /// The current sample as measured, NavState seq(), stamped `stamp`
  /// (simulation time seq() Ts in lock-step, the wall clock in real time).
  msg::NavState nav_state(msg::Time stamp) const;
  /// The lock-step stamp of the current sample: seq() Ts.
  msg::Time simulation_stamp() const;

  /// Takes a command for this vehicle (others are ignored, false; so are,
  /// in lock-step, commands answering another seq); a bad one is rejected
  /// and counted (false). `now`: monotonic s.
  bool apply(const msg::ActuatorCommand& command, double now);
  /// Whether the command answering the current seq has arrived.
  bool answered() const { return answered_; }

  /// The current seq's NavState went out for the first time at `now`.
  void published(double now) { published_at_ = now; }
  /// Whether the next step(now) would use the safe command.
  bool command_stale(double now) const;

  /// Integrates one Ts with the latest command (or the safe one, if
  /// command_stale(now)) and moves to the next seq.
  void step(double now);

  /// Writes seq, state and the latest command to `file` (atomically: a
  /// temporary file renamed over it), so a restarted vehicle_sim resumes.
  void save(const std::filesystem::path& file) const;
  /// Resumes from a file save() wrote; false (and nothing changed) if there
  /// is none. Throws mpcg::InputError ("state-file") for a corrupt one.
  bool resume(const std::filesystem::path& file);

  std::uint64_t seq() const { return seq_; }
  double time() const { return static_cast<double>(seq_) * ts_; }
  const vehicle::VehicleState& state() const { return state_; }
  const service::Counters& counters() const { return counters_; }
  std::uint64_t safe_steps() const { return safe_steps_; }
  /// Whether the last step used the safe command.
  bool holding() const { return holding_; }

 private:
  vehicle::ActuatorCommand safe_command() const;
  void measure();

  std::string vehicle_id_;
  bool lockstep_;
  double command_timeout_;
  std::unique_ptr<vehicle::VehicleModel> model_;
  double ts_;
  int substeps_;
  vehicle::VehicleState state_;
  vehicle::ActuatorCommand command_;
  std::uint64_t seq_ = 0;
  bool answered_ = false;
  navigation::NavigationSource navigation_;
  scenarios::Scenario scenario_;  // for a fresh navigation on resume
  navigation::Measurement measured_;
  msg::NavSource source_ = msg::NavSource::kSimulator;
  bool seen_command_ = false;
  double command_at_ = 0.0;
  double published_at_ = 0.0;
  bool holding_ = false;
  std::uint64_t safe_steps_ = 0;
  service::Counters counters_;
};

}  // namespace mpcg::vehicle_service
