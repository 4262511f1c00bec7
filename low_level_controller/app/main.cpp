// low_level_controller: the DDS adapter around LowLevelService. Subscribes
// YawRateReference and NavState, publishes ActuatorCommand (one per
// reference seq; a safe hold when references stop), Status once a second;
// with --ros2, cmd_vel and odometry in and a Wrench out (ros2_controller.cpp).
// The vehicle kind, gains and Ts come from the same scenario keys as
// `mpcg simulate` (--config FILE, --vehicle-model ...).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "controller_options.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/low_level/low_level_service.hpp"
#include "mpcg/process/command_line.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/reader_pacing.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/ros2/profile.hpp"
#include "mpcg/scenario/scenario_config.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;
using low_level_controller::ControllerOptions;
using low_level_controller::service_options;

class Controller {
 public:
  Controller(const ControllerOptions& options, const scenarios::Scenario& scenario)
      : options_(options),
        ts_(scenario.Ts),
        participant_(
            process::make_participant(options.process, "low_level_controller", options.vehicle)),
        service_(service_options(options, scenario)),
        navs_(participant_->create_reader<msg::NavState>()),
        references_(participant_->create_reader<msg::YawRateReference>()),
        commands_(participant_->create_writer<msg::ActuatorCommand>(process::stream_qos(
            *participant_, dds::MessageType::kActuatorCommand, options.process.lockstep))),
        status_(*participant_, "low_level_controller") {
    navs_.set_on_data([this] { wakeup_.notify(); });
    references_.set_on_data([this] { wakeup_.notify(); });
  }

  void run() {
    spdlog::info("low_level_controller: {} on domain {}, {}", options_.process.dds,
                 options_.process.domain, options_.process.lockstep ? "lock-step" : "real time");
    double next_tick = process::monotonic_seconds() + ts_;
    while (!process::stop_requested()) {
      wakeup_.wait(options_.process.lockstep ? 2ms : 10ms);
      for (const msg::NavState& nav : navs_.take()) {
        if (!serves(nav.vehicle_id)) continue;
        if (auto command = service_.on_nav_state(nav, process::monotonic_seconds()))
          write(*command);
      }
      for (const msg::YawRateReference& ref : references_.take()) {
        if (!serves(ref.vehicle_id)) continue;
        if (auto command = service_.on_reference(ref, process::monotonic_seconds()))
          write(*command);
      }
      const double now = process::monotonic_seconds();
      if (options_.process.lockstep || now >= next_tick) {
        if (now >= next_tick) next_tick += ts_ * std::ceil((now - next_tick) / ts_ + 1e-9);
        for (const msg::ActuatorCommand& command : service_.poll(now)) write(command);
      }
      publish_status(false);
    }
    publish_status(true);
  }

 private:
  bool serves(const std::string& vehicle) const {
    return options_.vehicle.empty() || vehicle == options_.vehicle;
  }

  void write(const msg::ActuatorCommand& command) {
    try {
      pacing_.before_write(commands_);
      commands_.write(command);
    } catch (const std::exception& error) {
      spdlog::error("low_level_controller: command not published: {}", error.what());
    }
  }

  void publish_status(bool stopping) {
    if (!stopping && !status_.due()) return;
    service::Counters counters = service_.counters();
    counters.rejected += navs_.status().invalid_samples + references_.status().invalid_samples;
    msg::ProcessState state =
        service_.holding() ? msg::ProcessState::kDegraded : msg::ProcessState::kRunning;
    if (stopping) state = msg::ProcessState::kStopping;
    status_.publish("", counters, state, true);
    status_.mark_published();
  }

  ControllerOptions options_;
  double ts_;
  std::shared_ptr<dds::Participant> participant_;
  low_level::LowLevelService service_;
  dds::Reader<msg::NavState> navs_;
  dds::Reader<msg::YawRateReference> references_;
  dds::Writer<msg::ActuatorCommand> commands_;
  process::StatusPublisher status_;
  process::ReaderPacing pacing_{"low_level_controller", options_.process.lockstep};
  process::Wakeup wakeup_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"low_level_controller: yaw-rate and surge tracking over DDS"};
  process::prepare_command_line(app, "low_level_controller");  // before any option
  ControllerOptions options;
  std::string config;
  process::add_process_flags(app, options.process);
  app.add_option("--vehicle", options.vehicle, "serve only this vehicle id (default: every one)");
  app.add_option("--stale-after", options.stale_after,
                 "time without a reference before a safe hold (real time) [s]")
      ->check(process::in_range(0.0, 3600.0, "s", true));
  app.add_option("--reference-timeout", options.reference_timeout,
                 "wall time a NavState waits for its reference before a safe hold (lock-step) [s]")
      ->check(process::in_range(0.0, 3600.0, "s", true));
  process::add_ros2_flag(app, options.process);
  app.add_option("--namespace", options.namespaces,
                 "--ros2: a vehicle namespace to serve (repeatable): rt/NS/cmd_vel and "
                 "rt/NS/odom in, rt/NS/cmd_wrench out");
  app.add_option("--config", config,
                 "scenario YAML (the keys of mpcg simulate: vehicle, Ts, rmax-deg, ...)")
      ->check(CLI::ExistingFile);
  const int parsed = process::parse_command_line(app, argc, argv, "low_level_controller");
  if (parsed >= 0) return parsed;  // --help, --version, or a bad command line (2)
  process::install_stop_handlers();
  try {
    scenarios::Scenario scenario;
    if (!config.empty()) scenarios::apply_yaml_file(scenario, config);
    scenarios::validate(scenario);
    if (options.process.ros2) return low_level_controller::run_ros2_controller(options, scenario);
    if (!options.namespaces.empty()) throw InputError("namespace", "is for --ros2 only");
    Controller controller(options, scenario);
    controller.run();
  } catch (const InputError& error) {
    std::fprintf(stderr, "low_level_controller: invalid input: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "low_level_controller: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
