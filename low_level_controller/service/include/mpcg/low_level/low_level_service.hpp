// The low-level controller service of a fleet: yaw-rate references and
// navigation in, actuator commands out, one LowLevelController per vehicle.
// No middleware: low_level_controller/app wraps it in DDS.
//
// Real time: each reference is answered at once with the latest NavState as
// the measurement; a vehicle whose reference is older than stale_after gets
// a safe hold (LowLevelController::hold: zero yaw rate / yaw-rate loop on
// r = 0, surge held at the last u_ref) every poll.
//
// Lock-step: the command for seq k needs both the reference and the NavState
// of seq k (the measurement the in-process loop uses). Once references have
// flowed, a NavState left unanswered for reference_timeout of wall time gets
// a safe hold with its seq, so the simulation goes on while guidance is down.
// Repeats of a seq already answered get the same command again.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/control/low_level_controller.hpp"
#include "mpcg/dds/messages.hpp"
#include "mpcg/service/counters.hpp"

namespace mpcg::low_level {

using service::Counters;

struct LowLevelServiceOptions {
  vehicle::ActuationKind actuation = vehicle::ActuationKind::kSpeedAndYawRate;
  control::LowLevelGains gains;
  vehicle::DynamicParameters model;
  double ts = 0.125;         ///< s, the controller's sample time
  double stale_after = 0.5;  ///< s without a reference (real time) before holding
  bool lockstep = false;
  double reference_timeout = 0.25;  ///< s of wall time (lock-step) before holding
  double r_max = 0.0;               ///< rad/s; references beyond it are rejected (0: no check)
};

class LowLevelService {
 public:
  explicit LowLevelService(LowLevelServiceOptions options);

  /// A measurement; in lock-step it may complete a command (returned).
  std::optional<msg::ActuatorCommand> on_nav_state(const msg::NavState& nav, double now);
  /// A reference; the command answering it, unless rejected, (lock-step)
  /// still waiting for its NavState, or (real time) for a seq answered
  /// already or up to kLateSeqs older (a second server's, hot standby).
  std::optional<msg::ActuatorCommand> on_reference(const msg::YawRateReference& ref, double now);

  /// Seqs below the last answered one that are taken as late duplicates;
  /// further back, as a restarted vehicle's source.
  static constexpr std::uint64_t kLateSeqs = 16;
  /// Safe holds due at `now` (call every Ts in real time, every few ms in lock-step).
  std::vector<msg::ActuatorCommand> poll(double now);

  const Counters& counters() const { return counters_; }
  bool holding() const;

 private:
  struct Vehicle {
    explicit Vehicle(const LowLevelServiceOptions& o) : controller(o.actuation, o.gains, o.model) {}
    control::LowLevelController controller;
    std::optional<msg::NavState> nav;
    double nav_time = 0.0;
    std::optional<msg::YawRateReference> reference;  // latest (real time) / pending (lock-step)
    double reference_time = 0.0;
    bool seen_reference = false;
    std::optional<msg::ActuatorCommand> answered;  // the last command sent
    bool holding = false;
  };

  Vehicle& vehicle(const std::string& id);
  std::optional<msg::ActuatorCommand> try_answer(Vehicle& v);
  /// The command tracking `ref`, or nothing if the controller refuses it.
  std::optional<msg::ActuatorCommand> track(Vehicle& v, const msg::YawRateReference& ref);
  msg::ActuatorCommand hold(Vehicle& v, const std::string& id, double now);
  void reject(const std::string& what, const std::string& reason);
  static vehicle::VehicleState measured(const Vehicle& v);

  LowLevelServiceOptions options_;
  std::map<std::string, Vehicle> vehicles_;
  Counters counters_;
};

}  // namespace mpcg::low_level
