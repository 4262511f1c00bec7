// low_level_controller's ROS 2 adapter (docs/ros2.md): per vehicle
// namespace NS, the guidance's geometry_msgs/Twist on rt/NS/cmd_vel and the
// vehicle's nav_msgs/Odometry on rt/NS/odom in, the yaw torque and surge
// force of the same LowLevelService as a body-frame geometry_msgs/Wrench on
// rt/NS/cmd_wrench out, for a thruster allocation; a safe hold when cmd_vel
// stops. Real time only: in a lock-step simulation vehicle_sim --ros2 runs
// the controller itself.
#include <spdlog/spdlog.h>

#include <cmath>

#include "controller_options.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/ros2/profile.hpp"

namespace mpcg::low_level_controller {

namespace {

using namespace std::chrono_literals;
using process::Ros2Topic;

struct Vehicle {
  std::string id;  // the namespace
  dds::Reader<msg::ros2::Twist> cmd_vel;
  dds::Reader<msg::ros2::Odometry> odometry;
  dds::Writer<msg::ros2::Wrench> wrench;
  ros2::SampleNumbering numbering;
  msg::Time stamp;  // of the latest odometry
  std::uint64_t references = 0;
  std::uint64_t rejected = 0;
};

class Ros2Controller {
 public:
  Ros2Controller(const ControllerOptions& options, const scenarios::Scenario& scenario)
      : options_(options),
        ts_(scenario.Ts),
        participant_(process::make_participant(options.process, "low_level_controller")),
        service_(service_options(options, scenario)) {
    for (const std::string& ns : options.namespaces) {
      const ros2::VehicleTopics topics = ros2::vehicle_topics(ns);
      Vehicle v;
      v.id = ns;
      v.cmd_vel = participant_->create_reader<msg::ros2::Twist>(
          topics.cmd_vel, process::ros2_qos(Ros2Topic::kCommand, false));
      v.odometry = participant_->create_reader<msg::ros2::Odometry>(
          topics.odom, process::ros2_qos(Ros2Topic::kOdometryIn, false));
      v.wrench = participant_->create_writer<msg::ros2::Wrench>(
          topics.cmd_wrench, process::ros2_qos(Ros2Topic::kCommand, false));
      v.cmd_vel.set_on_data([this] { wakeup_.notify(); });
      v.odometry.set_on_data([this] { wakeup_.notify(); });
      vehicles_.push_back(std::move(v));
    }
  }

  void run() {
    spdlog::info("low_level_controller: ROS 2 profile on {} domain {}, {} vehicle(s)",
                 options_.process.dds, participant_->domain_id(), vehicles_.size());
    double next_tick = process::monotonic_seconds() + ts_;
    while (!process::stop_requested()) {
      wakeup_.wait(10ms);
      for (Vehicle& v : vehicles_) {
        take_odometry(v);
        take_commands(v);
      }
      const double now = process::monotonic_seconds();
      if (now >= next_tick) {
        next_tick += ts_ * std::ceil((now - next_tick) / ts_ + 1e-9);
        for (const msg::ActuatorCommand& command : service_.poll(now)) write(command);
      }
    }
  }

 private:
  void reject(Vehicle& v, const std::string& what, const InputError& error) {
    if (++v.rejected < 10 || v.rejected % 100 == 0) {
      spdlog::warn("low_level_controller: /{}: {} rejected: {} (rejected so far: {})", v.id, what,
                   error.what(), v.rejected);
    }
  }

  // The measurement the next command uses.
  void take_odometry(Vehicle& v) {
    for (const msg::ros2::Odometry& odometry : v.odometry.take()) {
      try {
        const msg::Time stamp = ros2::from_ros(odometry.header.stamp);
        const msg::NavState nav = ros2::to_nav_state(odometry, v.id, v.numbering.number(stamp));
        v.stamp = nav.stamp;
        service_.on_nav_state(nav, process::monotonic_seconds());
      } catch (const InputError& error) {
        reject(v, "Odometry", error);
      }
    }
  }

  void take_commands(Vehicle& v) {
    for (const msg::ros2::Twist& twist : v.cmd_vel.take()) {
      try {
        const msg::YawRateReference ref = ros2::to_reference(twist, v.id, v.stamp, ++v.references);
        if (auto command = service_.on_reference(ref, process::monotonic_seconds())) {
          write(*command);
        }
      } catch (const InputError& error) {
        reject(v, "Twist", error);
      }
    }
  }

  void write(const msg::ActuatorCommand& command) {
    for (Vehicle& v : vehicles_) {
      if (v.id != command.vehicle_id) continue;
      try {
        v.wrench.write(ros2::to_wrench(command));
      } catch (const std::exception& error) {
        spdlog::error("low_level_controller: /{}: wrench not published: {}", v.id, error.what());
      }
    }
  }

  ControllerOptions options_;
  double ts_;
  std::shared_ptr<dds::Participant> participant_;
  low_level::LowLevelService service_;
  std::vector<Vehicle> vehicles_;
  process::Wakeup wakeup_;
};

}  // namespace

int run_ros2_controller(const ControllerOptions& options, const scenarios::Scenario& scenario) {
  if (options.process.lockstep) {
    throw InputError("lockstep", "not with --ros2: vehicle_sim --ros2 runs the controller itself");
  }
  if (scenario.vehicle != scenarios::VehicleKind::kDynamic) {
    throw InputError("vehicle",
                     "--ros2 publishes a force and a torque: it needs vehicle: dynamic "
                     "(a kinematic vehicle takes cmd_vel as it is)");
  }
  if (options.namespaces.empty()) {
    throw InputError("namespace", "--ros2 needs at least one --namespace NS (e.g. asv1)");
  }
  ControllerOptions normalized = options;
  for (std::string& ns : normalized.namespaces) ns = ros2::normalize_namespace(ns, "namespace");
  Ros2Controller controller(normalized, scenario);
  controller.run();
  return 0;
}

}  // namespace mpcg::low_level_controller
