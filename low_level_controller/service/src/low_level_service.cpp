#include "mpcg/low_level/low_level_service.hpp"

#include <spdlog/spdlog.h>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::low_level {

LowLevelService::LowLevelService(LowLevelServiceOptions options) : options_(std::move(options)) {
  require_positive("ts", options_.ts);
  require_positive("stale_after", options_.stale_after);
  require_positive("reference_timeout", options_.reference_timeout);
}

LowLevelService::Vehicle& LowLevelService::vehicle(const std::string& id) {
  return vehicles_.try_emplace(id, options_).first->second;
}

void LowLevelService::reject(const std::string& what, const std::string& reason) {
  ++counters_.rejected;
  counters_.last_problem = what + " rejected: " + reason;
  if (counters_.rejected < 10 || counters_.rejected % 100 == 0) {
    spdlog::warn("low_level_controller: {} (rejected so far: {})", counters_.last_problem,
                 counters_.rejected);
  }
}

vehicle::VehicleState LowLevelService::measured(const Vehicle& v) {
  return v.nav ? checks::vehicle_state(*v.nav) : vehicle::VehicleState{};
}

std::optional<msg::ActuatorCommand> LowLevelService::on_nav_state(const msg::NavState& nav,
                                                                  double now) {
  try {
    checks::check(nav);
  } catch (const InputError& error) {
    reject("NavState " + std::to_string(nav.seq), error.what());
    return std::nullopt;
  }
  ++counters_.received;
  Vehicle& v = vehicle(nav.vehicle_id);
  const bool repeat = v.nav && v.nav->seq == nav.seq && v.nav->stamp == nav.stamp;
  if (options_.lockstep && repeat && v.answered && v.answered->seq == nav.seq) {
    return v.answered;  // the simulator did not get our answer: send it again
  }
  if (!repeat) v.nav_time = now;
  v.nav = nav;
  return options_.lockstep ? try_answer(v) : std::nullopt;
}

std::optional<msg::ActuatorCommand> LowLevelService::on_reference(const msg::YawRateReference& ref,
                                                                  double now) {
  try {
    checks::check(ref, options_.r_max);
  } catch (const InputError& error) {
    reject("YawRateReference " + std::to_string(ref.seq), error.what());
    return std::nullopt;
  }
  ++counters_.received;
  Vehicle& v = vehicle(ref.vehicle_id);
  v.seen_reference = true;
  v.reference_time = now;
  if (!options_.lockstep) {
    // Hot standby: at a handover of ownership a reader can get a seq it had
    // from the other server too, even after a newer one (docs/reliability.md,
    // section 11). One command per sample: a reference for an answered seq,
    // or one up to kLateSeqs older, is dropped; further back the vehicle's
    // source restarted.
    if (v.answered && v.answered->mode != msg::ActuatorMode::kSafeHold &&
        ref.seq <= v.answered->seq && v.answered->seq - ref.seq <= kLateSeqs) {
      spdlog::debug("low_level_controller: vehicle '{}': reference for seq {} after {}: dropped",
                    ref.vehicle_id, ref.seq, v.answered->seq);
      return std::nullopt;
    }
    v.reference = ref;
    return track(v, ref);
  }
  if (v.answered && v.answered->seq == ref.seq) {
    // A repeat: answer again, unless we already held for this seq.
    return v.answered->mode == msg::ActuatorMode::kSafeHold ? std::nullopt : v.answered;
  }
  if (v.answered && ref.seq < v.answered->seq) return std::nullopt;  // late, superseded
  v.reference = ref;
  return try_answer(v);
}

std::optional<msg::ActuatorCommand> LowLevelService::try_answer(Vehicle& v) {
  if (!v.nav || !v.reference || v.reference->seq != v.nav->seq) return std::nullopt;
  if (v.answered && v.answered->seq == v.nav->seq) return std::nullopt;
  return track(v, *v.reference);
}

std::optional<msg::ActuatorCommand> LowLevelService::track(Vehicle& v,
                                                           const msg::YawRateReference& ref) {
  vehicle::ActuatorCommand command;
  msg::ActuatorMode mode = msg::ActuatorMode::kTracking;
  try {
    if (ref.solver_status == msg::SolverStatus::kIdle) {
      // Mission complete or none: stop turning, surge at the reference (0).
      command = v.controller.hold(ref.u_ref, measured(v), options_.ts);
      mode = msg::ActuatorMode::kIdle;
    } else {
      control::LowLevelReference reference;
      reference.surge_speed = ref.u_ref;
      reference.yaw_rate = ref.r_ref;
      reference.heading = ref.psi_ref;
      // MPC sends a yaw rate; the baselines (LCF, ILOS) a heading to hold.
      const control::YawMode yaw_mode = ref.guidance_law == msg::GuidanceLaw::kMpc
                                            ? control::YawMode::kYawRate
                                            : control::YawMode::kHeading;
      command = v.controller.step(reference, yaw_mode, measured(v), options_.ts);
    }
  } catch (const InputError& error) {
    // Finite but absurd (u_ref = 1e200: the damping feed-forward overflows).
    // The controller kept its state; the reference counts as rejected, not
    // received, and nothing is sent (a lock-step seq then times out to a hold).
    --counters_.received;
    reject("YawRateReference " + std::to_string(ref.seq), error.what());
    v.reference.reset();  // last: `ref` may be *v.reference
    return std::nullopt;
  }
  if (v.holding) spdlog::info("low_level_controller: vehicle '{}': tracking again", ref.vehicle_id);
  v.holding = false;
  msg::ActuatorCommand out{
      ref.vehicle_id,      ref.stamp,          ref.seq, command.surge_speed, command.yaw_rate,
      command.surge_force, command.yaw_torque, mode};
  v.answered = out;
  ++counters_.published;
  return out;
}

msg::ActuatorCommand LowLevelService::hold(Vehicle& v, const std::string& id, double now) {
  if (!v.holding) {
    ++counters_.deadline_misses;
    counters_.last_problem = "reference stale for '" + id + "': holding";
    spdlog::warn("low_level_controller: vehicle '{}': no reference for {:.2f} s: safe hold", id,
                 now - (options_.lockstep ? v.nav_time : v.reference_time));
  }
  v.holding = true;
  const double surge = v.reference ? v.reference->u_ref : 0.0;
  const vehicle::ActuatorCommand command = v.controller.safe_hold(surge, measured(v), options_.ts);
  msg::ActuatorCommand out;
  out.vehicle_id = id;
  out.stamp = v.nav ? v.nav->stamp : msg::Time{};
  out.seq = v.nav ? v.nav->seq : 0;
  out.surge_speed = command.surge_speed;
  out.yaw_rate = command.yaw_rate;
  out.surge_force = command.surge_force;
  out.yaw_torque = command.yaw_torque;
  out.mode = msg::ActuatorMode::kSafeHold;
  v.answered = out;
  ++counters_.published;
  return out;
}

std::vector<msg::ActuatorCommand> LowLevelService::poll(double now) {
  std::vector<msg::ActuatorCommand> out;
  for (auto& [id, v] : vehicles_) {
    if (!v.seen_reference || !v.nav) continue;  // nothing to hold yet
    if (options_.lockstep) {
      const bool unanswered = !v.answered || v.answered->seq != v.nav->seq;
      if (unanswered && now - v.nav_time > options_.reference_timeout) {
        out.push_back(hold(v, id, now));
      }
    } else if (now - v.reference_time > options_.stale_after) {
      out.push_back(hold(v, id, now));
    }
  }
  return out;
}

bool LowLevelService::holding() const {
  for (const auto& entry : vehicles_) {
    if (entry.second.holding) return true;
  }
  return false;
}

}  // namespace mpcg::low_level
