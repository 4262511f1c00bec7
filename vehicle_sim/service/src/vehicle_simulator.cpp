#include "mpcg/vehicle_service/vehicle_simulator.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/files.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::vehicle_service {

namespace {

constexpr const char* kStateHeader = "mpcg-vehicle-state 1";

}  // namespace

VehicleSimulator::VehicleSimulator(const scenarios::Scenario& scenario, std::string vehicle_id,
                                   bool lockstep, double command_timeout)
    : vehicle_id_(std::move(vehicle_id)),
      lockstep_(lockstep),
      command_timeout_(command_timeout),
      ts_(scenario.Ts),
      substeps_(scenario.rk4_substeps),
      navigation_(scenario.navigation),
      scenario_(scenario) {
  scenarios::validate(scenario);
  if (vehicle_id_.empty() || vehicle_id_.size() > msg::kVehicleIdMax) {
    throw InputError("vehicle", "must be 1.." + std::to_string(msg::kVehicleIdMax) + " characters");
  }
  require_positive("command-timeout", command_timeout_);
  model_ = scenarios::make_vehicle(scenario);
  state_ = scenarios::initial_state(scenario);
  if (scenario.navigation.sensor != navigation::SensorKind::kIdeal) {
    source_ = msg::NavSource::kFilter;
  }
  measure();
}

VehicleSimulator::~VehicleSimulator() = default;

void VehicleSimulator::measure() {
  measured_ = navigation_.observe(time(), state_);
}

msg::Time VehicleSimulator::simulation_stamp() const {
  return msg::Time::from_seconds(time());
}

msg::NavState VehicleSimulator::nav_state(msg::Time stamp) const {
  msg::NavState nav;
  nav.vehicle_id = vehicle_id_;
  nav.stamp = stamp;
  nav.seq = seq_;
  nav.x = measured_.state.x;
  nav.y = measured_.state.y;
  nav.psi = measured_.state.psi;
  nav.u = measured_.state.u;
  nav.r = measured_.state.r;
  nav.source = source_;
  nav.quality = 1.0;
  return nav;
}

bool VehicleSimulator::apply(const msg::ActuatorCommand& command, double now) {
  if (command.vehicle_id != vehicle_id_) return false;
  if (lockstep_ && command.seq != seq_) return false;  // a repeat of an older answer
  try {
    checks::check(command);
  } catch (const InputError& error) {
    ++counters_.rejected;
    counters_.last_problem = std::string("ActuatorCommand rejected: ") + error.what();
    spdlog::warn("vehicle_sim: {}", counters_.last_problem);
    return false;
  }
  ++counters_.received;
  command_ = {command.surge_speed, command.yaw_rate, command.surge_force, command.yaw_torque};
  if (command.seq == seq_) answered_ = true;
  seen_command_ = true;
  command_at_ = now;
  if (holding_) {
    spdlog::info("vehicle_sim: '{}': ActuatorCommand is back ({} samples on the safe command)",
                 vehicle_id_, safe_steps_);
    holding_ = false;
  }
  return true;
}

bool VehicleSimulator::command_stale(double now) const {
  if (!seen_command_) return false;  // nothing to miss yet (start-up)
  if (lockstep_) return !answered_ && now - published_at_ > command_timeout_;
  return now - command_at_ > command_timeout_;
}

vehicle::ActuatorCommand VehicleSimulator::safe_command() const {
  // Straight on: no turn, the surge the vehicle last had.
  return {command_.surge_speed, 0.0, command_.surge_force, 0.0};
}

void VehicleSimulator::step(double now) {
  vehicle::ActuatorCommand command = command_;
  if (command_stale(now)) {
    if (!holding_) {
      holding_ = true;
      ++counters_.deadline_misses;
      spdlog::warn(
          "vehicle_sim: '{}': no ActuatorCommand for seq {} within {:.2f} s: safe command "
          "(no yaw rate / torque, surge held)",
          vehicle_id_, seq_, command_timeout_);
    }
    ++safe_steps_;
    counters_.last_problem =
        "ActuatorCommand stale: " + std::to_string(safe_steps_) + " samples on the safe command";
    command = safe_command();
  }
  const vehicle::VehicleState before = state_;
  state_ = model_->step(state_, command, ts_, substeps_);
  navigation_.propagate(ts_, before, state_);
  ++seq_;
  answered_ = false;
  measure();
}

void VehicleSimulator::save(const std::filesystem::path& file) const {
  char line[512];
  std::snprintf(
      line, sizeof line, "%s\n%llu %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
      kStateHeader, static_cast<unsigned long long>(seq_), state_.x, state_.y, state_.psi, state_.u,
      state_.r, command_.surge_speed, command_.yaw_rate, command_.surge_force, command_.yaw_torque);
  write_file_atomically(file, line);
}

bool VehicleSimulator::resume(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return false;
  std::string header;
  std::getline(in, header);
  unsigned long long seq = 0;
  vehicle::VehicleState state;
  vehicle::ActuatorCommand command;
  in >> seq >> state.x >> state.y >> state.psi >> state.u >> state.r >> command.surge_speed >>
      command.yaw_rate >> command.surge_force >> command.yaw_torque;
  if (header != kStateHeader || !in) {
    throw InputError("state-file", file.string() + ": not a vehicle_sim state file");
  }
  for (double value : {state.x, state.y, state.psi, state.u, state.r}) {
    require_finite("state-file", value);
  }
  seq_ = seq;
  state_ = state;
  command_ = command;
  answered_ = false;
  // The navigation starts afresh where the vehicle is, as a rebooted one would.
  navigation_ = navigation::NavigationSource(scenario_.navigation);
  measure();
  spdlog::info("vehicle_sim: '{}': resumed at seq {} (t = {:.3f} s) at ({:.2f}, {:.2f}) from {}",
               vehicle_id_, seq_, time(), state_.x, state_.y, file.string());
  return true;
}

}  // namespace mpcg::vehicle_service
