// vehicle_sim: the DDS adapter around VehicleSimulator. Publishes NavState,
// integrates the vehicle with the latest ActuatorCommand.
//
// Real time: one sample every Ts of wall clock, stamped with the wall clock.
// Lock-step: NavState seq k (stamp k Ts) is republished every few ms until
// the ActuatorCommand answering seq k arrives; then the vehicle advances Ts
// and k + 1 goes out. The scenario (initial state, current, vehicle model,
// Ts, duration, sensor noise) comes from the same keys as `mpcg simulate`
// (--config; the noise keys also as flags). Commands going stale get the
// safe command (VehicleSimulator); --state-file lets a restarted vehicle_sim
// resume where the vehicle was.
//
// --ros2: the ROS 2 profile instead (ros2_vehicle_sim.hpp): Odometry out,
// Twist in, the low-level controller in-process.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <thread>

#include "mpcg/common/input_error.hpp"
#include "mpcg/process/command_line.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/reader_pacing.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/vehicle_service/vehicle_simulator.hpp"
#include "ros2_vehicle_sim.hpp"
#include "sim_options.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

// Above low_level_controller's lock-step reference timeout (1 s), so its
// safe hold comes first when a reference is late.
constexpr double kLockstepCommandTimeout = 2.0;

using vehicle_app::SimOptions;

// The sensor settings vehicle_sim takes as flags too (docs/integration.md).
const std::vector<std::string> kNoiseKeys = {"navigation",         "seed",
                                             "position-noise",     "heading-noise-deg",
                                             "yaw-rate-noise-deg", "surge-noise"};

class VehicleSim {
 public:
  VehicleSim(const SimOptions& options, const scenarios::Scenario& scenario)
      : options_(options),
        scenario_(scenario),
        participant_(process::make_participant(options.process, "vehicle_sim", options.vehicle)),
        sim_(scenario, options.vehicle, options.process.lockstep, options.command_timeout),
        navs_(participant_->create_writer<msg::NavState>(process::stream_qos(
            *participant_, dds::MessageType::kNavState, options.process.lockstep))),
        commands_(participant_->create_reader<msg::ActuatorCommand>()),
        status_(*participant_, "vehicle_sim") {
    commands_.set_on_data([this] { wakeup_.notify(); });
  }

  int run() {
    spdlog::info("vehicle_sim: '{}' on {} domain {}, {}, {} s", options_.vehicle,
                 options_.process.dds, options_.process.domain,
                 options_.process.lockstep ? "lock-step" : "real time", scenario_.duration);
    if (!options_.state_file.empty()) sim_.resume(options_.state_file);
    if (!vehicle_app::wait_for_peers(options_, navs_, commands_)) return 1;
    const auto last =
        static_cast<std::uint64_t>(std::floor(scenario_.duration / scenario_.Ts + 1e-9));
    if (options_.process.lockstep) {
      run_lockstep(last);
    } else {
      run_real_time(last);
    }
    publish_status(true);
    spdlog::info(
        "vehicle_sim: '{}' stopped at t = {:.3f} s (seq {}), {} samples on the safe command",
        options_.vehicle, sim_.time(), sim_.seq(), sim_.safe_steps());
    return 0;
  }

 private:
  void run_lockstep(std::uint64_t last) {
    const std::chrono::duration<double, std::milli> republish(options_.republish_ms);
    while (!process::stop_requested() && sim_.seq() <= last) {
      const msg::NavState nav = sim_.nav_state(sim_.simulation_stamp());
      pacing_.before_write(navs_);
      write(nav);
      double written = process::monotonic_seconds();
      sim_.published(written);
      while (!sim_.answered() && !sim_.command_stale(process::monotonic_seconds()) &&
             !process::stop_requested()) {
        wakeup_.wait(std::chrono::duration_cast<std::chrono::nanoseconds>(republish));
        take_commands();
        // Volatile topics can lose a sample (to a reader that matched just
        // after it): ask again, once every reader has acknowledged it, so
        // that copies never push a slow reader's originals out of the
        // history (process::ReaderPacing).
        if (!sim_.answered() &&
            process::monotonic_seconds() - written >= republish.count() * 1e-3 &&
            navs_.wait_for_acknowledgments(std::chrono::nanoseconds::zero())) {
          write(nav);
          written = process::monotonic_seconds();
        }
        publish_status(false);
      }
      if (process::stop_requested()) break;
      sim_.step(process::monotonic_seconds());
      save_state();
    }
  }

  void run_real_time(std::uint64_t last) {
    auto next = std::chrono::steady_clock::now();
    const auto ts = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(scenario_.Ts));
    while (!process::stop_requested() && sim_.seq() <= last) {
      write(sim_.nav_state(process::wall_time()));
      next += ts;
      while (std::chrono::steady_clock::now() < next && !process::stop_requested()) {
        wakeup_.wait(next - std::chrono::steady_clock::now());
        take_commands();
      }
      publish_status(false);
      sim_.step(process::monotonic_seconds());
      save_state();
    }
  }

  void save_state() {
    if (options_.state_file.empty()) return;
    try {
      sim_.save(options_.state_file);
    } catch (const std::exception& error) {
      spdlog::error("vehicle_sim: state not saved: {}", error.what());
    }
  }

  void take_commands() {
    for (const msg::ActuatorCommand& command : commands_.take()) {
      sim_.apply(command, process::monotonic_seconds());
    }
  }

  void write(const msg::NavState& nav) {
    try {
      navs_.write(nav);
      ++published_;
    } catch (const std::exception& error) {
      spdlog::error("vehicle_sim: NavState not published: {}", error.what());
    }
  }

  void publish_status(bool stopping) {
    if (!stopping && !status_.due()) return;
    service::Counters counters = sim_.counters();
    counters.published = published_;
    counters.rejected += commands_.status().invalid_samples;
    counters.deadline_misses += commands_.status().deadline_missed;
    msg::ProcessState state =
        sim_.holding() ? msg::ProcessState::kDegraded : msg::ProcessState::kRunning;
    if (stopping) state = msg::ProcessState::kStopping;
    status_.publish(options_.vehicle, counters, state, true);
    status_.mark_published();
  }

  SimOptions options_;
  scenarios::Scenario scenario_;
  std::shared_ptr<dds::Participant> participant_;
  vehicle_service::VehicleSimulator sim_;
  dds::Writer<msg::NavState> navs_;
  dds::Reader<msg::ActuatorCommand> commands_;
  process::StatusPublisher status_;
  process::ReaderPacing pacing_{"vehicle_sim", options_.process.lockstep};
  process::Wakeup wakeup_;
  std::uint64_t published_ = 0;
};

// What the flags mean together: --ros2 names the vehicle by its namespace
// (checked here, before any participant, so a bad one exits 2 at once).
void check_profile_flags(const CLI::App& app, SimOptions& options) {
  if (!options.process.ros2) {
    for (const std::string name : {"namespace", "frame-id"}) {
      if (app.count("--" + name) > 0) throw InputError(name, "needs --ros2");
    }
    return;
  }
  if (app.count("--vehicle") > 0) {
    throw InputError("vehicle", "with --ros2 the vehicle id is the --namespace");
  }
  options.ros2_namespace = ros2::normalize_namespace(options.ros2_namespace);
  if (options.frame_id.empty()) throw InputError("frame-id", "must not be empty");
  // Only guidance_server reads odom in this profile (the recorder too, under launch).
  if (app.count("--wait-readers") == 0) options.wait_readers = 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vehicle_sim: a simulated vehicle publishing NavState over DDS"};
  process::prepare_command_line(app, "vehicle_sim");  // before any option
  SimOptions options;
  process::add_process_flags(app, options.process);
  process::add_ros2_flag(app, options.process);
  app.add_option("--namespace", options.ros2_namespace,
                 "--ros2: the vehicle's ROS 2 namespace (rt/NS/odom, rt/NS/cmd_vel), also its id")
      ->capture_default_str();
  app.add_option("--frame-id", options.frame_id, "--ros2: the map frame of the odometry")
      ->capture_default_str();
  app.add_option("--vehicle", options.vehicle, "vehicle id (the DDS key)")->capture_default_str();
  // --config: the scenario YAML (the keys of mpcg simulate: waypoints, d0,
  // beta0, U, current-x, vehicle, Ts, duration, navigation, ...).
  scenarios::ScenarioOptions scenario_options;
  scenario_options.add_to(app, kNoiseKeys);
  app.add_option("--command-timeout", options.command_timeout,
                 "wall time without an ActuatorCommand before the safe command (lock-step: 2) [s]")
      ->check(process::in_range(0.0, 3600.0, "s", true));
  app.add_option("--state-file", options.state_file,
                 "save the state here every step, and resume from it at start if it exists");
  app.add_option("--wait-readers", options.wait_readers,
                 "NavState readers to wait for before the first sample")
      ->check(process::in_range(0.0, 64.0, ""));
  app.add_option("--republish-ms", options.republish_ms,
                 "lock-step: republish an unanswered NavState after this long [ms]")
      ->check(process::in_range(0.0, 60000.0, "ms", true));
  const int parsed = process::parse_command_line(app, argc, argv, "vehicle_sim");
  if (parsed >= 0) return parsed;  // --help, --version, or a bad command line (2)
  if (options.process.lockstep && app.count("--command-timeout") == 0) {
    options.command_timeout = kLockstepCommandTimeout;
  }
  process::install_stop_handlers();
  try {
    check_profile_flags(app, options);
    const scenarios::Scenario scenario = scenario_options.build();
    if (options.process.ros2) return vehicle_app::run_ros2_vehicle_sim(options, scenario);
    VehicleSim sim(options, scenario);
    return sim.run();
  } catch (const InputError& error) {
    std::fprintf(stderr, "vehicle_sim: invalid input: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "vehicle_sim: error: %s\n", error.what());
    return 1;
  }
}
