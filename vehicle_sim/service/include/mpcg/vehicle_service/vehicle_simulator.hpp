// The simulated vehicle behind the vehicle_sim process: the scenario's
// vehicle model, initial state and current, stepped one Ts at a time with the
// latest actuator command. No middleware: vehicle_sim/app wraps it in DDS.
//
// Lock-step (simulated time): NavState seq k carries t = k Ts; the step to
// k + 1 waits for the ActuatorCommand answering seq k (answered()), and
// integrates exactly what the in-process loop integrates, so a multi-process
// run repeats `mpcg simulate` of the same scenario.
// Real time: step() integrates with whatever command came last.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "mpcg/dds/messages.hpp"
#include "mpcg/service/counters.hpp"
#include "mpcg/simulation/scenario.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::vehicle_service {

class VehicleSimulator {
 public:
  /// Validates `scenario` (mpcg::InputError naming the key).
  VehicleSimulator(const simulation::Scenario& scenario, std::string vehicle_id, bool lockstep);
  ~VehicleSimulator();

  /// The current state as NavState seq(), stamped `stamp` (simulation time
  /// seq() Ts in lock-step, the wall clock in real time).
  msg::NavState nav_state(msg::Time stamp) const;
  /// The lock-step stamp of the current sample: seq() Ts.
  msg::Time simulation_stamp() const;

  /// Takes a command for this vehicle (others are ignored, false; so are,
  /// in lock-step, commands answering another seq); a bad one is rejected
  /// and counted (false).
  bool apply(const msg::ActuatorCommand& command);
  /// Whether the command answering the current seq has arrived.
  bool answered() const { return answered_; }

  /// Integrates one Ts with the latest command and moves to the next seq.
  void step();

  std::uint64_t seq() const { return seq_; }
  double time() const { return static_cast<double>(seq_) * ts_; }
  const vehicle::VehicleState& state() const { return state_; }
  const service::Counters& counters() const { return counters_; }

 private:
  std::string vehicle_id_;
  bool lockstep_;
  std::unique_ptr<vehicle::VehicleModel> model_;
  double ts_;
  int substeps_;
  vehicle::VehicleState state_;
  vehicle::ActuatorCommand command_;
  std::uint64_t seq_ = 0;
  bool answered_ = false;
  service::Counters counters_;
};

}  // namespace mpcg::vehicle_service
