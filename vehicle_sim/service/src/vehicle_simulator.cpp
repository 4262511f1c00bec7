#include "mpcg/vehicle_service/vehicle_simulator.hpp"

#include <spdlog/spdlog.h>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/closed_loop.hpp"
#include "mpcg/vehicle/dynamic_model.hpp"
#include "mpcg/vehicle/kinematic_model.hpp"

namespace mpcg::vehicle_service {

namespace {

std::unique_ptr<vehicle::VehicleModel> make_model(const simulation::Scenario& scenario) {
  if (scenario.vehicle == simulation::VehicleKind::kDynamic) {
    return std::make_unique<vehicle::DynamicModel>(scenario.dynamics, scenario.current);
  }
  return std::make_unique<vehicle::KinematicModel>(scenario.current);
}

}  // namespace

VehicleSimulator::VehicleSimulator(const simulation::Scenario& scenario, std::string vehicle_id,
                                   bool lockstep)
    : vehicle_id_(std::move(vehicle_id)),
      lockstep_(lockstep),
      ts_(scenario.Ts),
      substeps_(scenario.rk4_substeps) {
  simulation::validate(scenario);
  if (vehicle_id_.empty() || vehicle_id_.size() > msg::kVehicleIdMax) {
    throw InputError("vehicle", "must be 1.." + std::to_string(msg::kVehicleIdMax) + " characters");
  }
  model_ = make_model(scenario);
  state_ = simulation::initial_state(scenario);
}

VehicleSimulator::~VehicleSimulator() = default;

msg::Time VehicleSimulator::simulation_stamp() const {
  return msg::Time::from_seconds(time());
}

msg::NavState VehicleSimulator::nav_state(msg::Time stamp) const {
  msg::NavState nav;
  nav.vehicle_id = vehicle_id_;
  nav.stamp = stamp;
  nav.seq = seq_;
  nav.x = state_.x;
  nav.y = state_.y;
  nav.psi = state_.psi;
  nav.u = state_.u;
  nav.r = state_.r;
  nav.source = msg::NavSource::kSimulator;
  nav.quality = 1.0;
  return nav;
}

bool VehicleSimulator::apply(const msg::ActuatorCommand& command) {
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
  return true;
}

void VehicleSimulator::step() {
  state_ = model_->step(state_, command_, ts_, substeps_);
  ++seq_;
  answered_ = false;
}

}  // namespace mpcg::vehicle_service
