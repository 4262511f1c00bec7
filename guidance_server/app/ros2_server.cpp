// guidance_server's ROS 2 adapter (docs/ros2.md): per vehicle namespace NS,
// nav_msgs/Odometry on rt/NS/odom and nav_msgs/Path on rt/NS/mission in,
// geometry_msgs/Twist on rt/NS/cmd_vel and the MPC's nav_msgs/Path on
// rt/NS/mpc/predicted_path out, one DiagnosticArray on rt/diagnostics about
// once a second and at once when a vehicle's segment, completion or health
// changes. In lock-step only answers go out on cmd_vel (no safe reference
// for stale odometry: a Twist names no sample). The same GuidanceService as the native adapter does
// the work: this file only turns ROS 2 messages into the service's and back.
#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <optional>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/process/reader_pacing.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/ros2/diagnostics.hpp"
#include "mpcg/ros2/parameters.hpp"
#include "mpcg/ros2/profile.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "server_options.hpp"

namespace mpcg::guidance_server {

namespace {

using namespace std::chrono_literals;
using process::Ros2Topic;

constexpr const char* kNodeName = "guidance_server";

/// The settings of one vehicle: the command line's scenario with the
/// parameters file's blocks for its namespace.
scenarios::Scenario vehicle_scenario(const ServerOptions& options, const std::string& ns) {
  scenarios::Scenario scenario = options.scenario;
  if (!options.params_file.empty()) {
    ros2::apply_parameters_file(scenario, options.params_file, kNodeName, ns);
    scenarios::validate(scenario);
  }
  if (scenario.guidance != guidance::LawKind::kMpc) {
    throw InputError("guidance", std::string("'") + guidance::to_string(scenario.guidance) +
                                     "' for /" + ns +
                                     ": the ROS 2 profile flies yaw-rate laws only (mpc); "
                                     "cmd_vel has no heading reference for the baselines");
  }
  return scenario;
}

/// One vehicle's ROS 2 endpoints and what the adapter knows of it.
struct Vehicle {
  std::string id;  // the namespace
  ros2::MissionParameters mission_parameters;
  std::optional<msg::GuidanceConfig> config;
  dds::Reader<msg::ros2::Odometry> odometry;
  dds::Reader<msg::ros2::Path> missions;
  dds::Writer<msg::ros2::Twist> cmd_vel;
  dds::Writer<msg::ros2::Path> predicted;
  ros2::SampleNumbering numbering;
  std::uint32_t mission_id = 0;
  std::vector<msg::Point2> waypoints;  // of the current mission
  std::optional<msg::YawRateReference> reference;
  service::Counters rejected;  // refused here, before the service saw them
  std::uint64_t reader_invalid = 0;
  // What the last DiagnosticArray said, to publish at once when it changes.
  std::int32_t reported_line = -2;
  bool reported_complete = false;
  msg::SolverStatus reported_status = msg::SolverStatus::kIdle;
};

class Ros2GuidanceServer {
 public:
  explicit Ros2GuidanceServer(const ServerOptions& options)
      : options_(options),
        participant_(process::make_participant(options.process, kNodeName)),
        service_(service_options(options)),
        diagnostics_(participant_->create_writer<msg::ros2::DiagnosticArray>(
            ros2::kDiagnosticsTopic, process::ros2_qos(Ros2Topic::kDiagnostics, false))) {
    for (const std::string& ns : options.namespaces) add_vehicle(ns);
  }

  void run() {
    spdlog::info("guidance_server: ROS 2 profile on {} domain {}, {}, {} vehicle(s), frame '{}'",
                 options_.process.dds, participant_->domain_id(),
                 options_.process.lockstep ? "lock-step" : "real time", vehicles_.size(),
                 options_.frame_id);
    double next_tick = process::monotonic_seconds() + options_.ts;
    while (!process::stop_requested()) {
      wakeup_.wait(10ms);
      const double round_start = process::monotonic_seconds();
      for (Vehicle& v : vehicles_) {
        take_missions(v);
        take_odometry(v);
        note_reader_rejections(v);
      }
      const double now = process::monotonic_seconds();
      if (now >= next_tick) {
        next_tick += options_.ts * std::ceil((now - next_tick) / options_.ts + 1e-9);
        for (const msg::YawRateReference& ref : service_.stale_references(round_start)) {
          if (Vehicle* v = find(ref.vehicle_id)) publish(*v, ref, std::nullopt);
        }
      }
      publish_diagnostics(false);
    }
    publish_diagnostics(true);
  }

 private:
  void add_vehicle(const std::string& ns) {
    const scenarios::Scenario scenario = vehicle_scenario(options_, ns);
    const ros2::VehicleTopics topics = ros2::vehicle_topics(ns);
    const bool lockstep = options_.process.lockstep;
    Vehicle v;
    v.id = ns;
    v.mission_parameters = {scenario.U, scenario.switch_distance, scenario.turn_radius,
                            scenario.guidance};
    if (options_.guidance_settings_given) {
      std::optional<navigation::CurrentEstimatorSettings> estimator;
      if (scenario.current_estimation) estimator = scenario.current_estimator;
      v.config = checks::to_guidance_config(scenarios::effective_mpc(scenario), estimator);
      v.config->vehicle_id = ns;
      v.config->config_id = 1;
    }
    v.odometry = participant_->create_reader<msg::ros2::Odometry>(
        topics.odom, process::ros2_qos(Ros2Topic::kOdometryIn, lockstep));
    v.missions = participant_->create_reader<msg::ros2::Path>(
        topics.mission, process::ros2_qos(Ros2Topic::kMission, false));
    v.cmd_vel = participant_->create_writer<msg::ros2::Twist>(
        topics.cmd_vel, process::ros2_qos(Ros2Topic::kCommand, lockstep));
    v.predicted = participant_->create_writer<msg::ros2::Path>(
        topics.predicted_path, process::ros2_qos(Ros2Topic::kPredictedPath, false));
    v.odometry.set_on_data([this] { wakeup_.notify(); });
    v.missions.set_on_data([this] { wakeup_.notify(); });
    if (v.config && !service_.on_config(*v.config)) {
      throw InputError("params-file", "the guidance settings of /" + ns + " were refused");
    }
    vehicles_.push_back(std::move(v));
  }

  Vehicle* find(const std::string& id) {
    for (Vehicle& v : vehicles_) {
      if (v.id == id) return &v;
    }
    return nullptr;
  }

  void reject(Vehicle& v, const std::string& what, const std::string& reason) {
    ++v.rejected.rejected;
    v.rejected.last_problem = what + " rejected: " + reason;
    if (v.rejected.rejected < 10 || v.rejected.rejected % 100 == 0) {
      spdlog::warn("guidance_server: /{}: {} (rejected so far: {})", v.id, v.rejected.last_problem,
                   v.rejected.rejected);
    }
  }

  // A new Path replaces the mission; the same Path again (a latched
  // re-delivery) changes nothing; a refused one leaves the mission as it was.
  void take_missions(Vehicle& v) {
    for (const msg::ros2::Path& path : v.missions.take()) {
      msg::Mission mission;
      try {
        mission =
            ros2::to_mission(path, v.mission_parameters, v.id, v.mission_id + 1, options_.frame_id);
      } catch (const InputError& error) {
        reject(v, "Path", error.what());
        continue;
      }
      if (v.mission_id > 0 && mission.waypoints == v.waypoints) continue;
      if (!service_.on_mission(mission)) continue;  // the service logged and counted it
      v.mission_id = mission.mission_id;
      v.waypoints = mission.waypoints;
      spdlog::info("guidance_server: /{}: mission {} ({} waypoints)", v.id, v.mission_id,
                   v.waypoints.size());
    }
  }

  void take_odometry(Vehicle& v) {
    for (const msg::ros2::Odometry& odometry : v.odometry.take()) {
      msg::NavState nav;
      try {
        const std::uint64_t seq = v.numbering.number(ros2::from_ros(odometry.header.stamp));
        nav = ros2::to_nav_state(odometry, v.id, seq, options_.frame_id);
      } catch (const InputError& error) {
        reject(v, "Odometry", error.what());
        continue;
      }
      if (std::optional<msg::YawRateReference> ref =
              service_.on_nav_state(nav, process::monotonic_seconds())) {
        publish(v, *ref, nav);
      }
    }
  }

  /// A sample refused by the readers' bound checks (a 100000-pose Path):
  /// counted there, logged here with the reader's reason.
  void note_reader_rejections(Vehicle& v) {
    const dds::ReaderStatus odometry = v.odometry.status();
    const dds::ReaderStatus missions = v.missions.status();
    const std::uint64_t invalid = odometry.invalid_samples + missions.invalid_samples;
    if (invalid == v.reader_invalid) return;
    v.reader_invalid = invalid;
    const std::string& reason = missions.last_invalid_reason.empty() ? odometry.last_invalid_reason
                                                                     : missions.last_invalid_reason;
    v.rejected.last_problem = "sample dropped on receipt: " + reason;
    spdlog::warn("guidance_server: /{}: {} (dropped on receipt so far: {})", v.id,
                 v.rejected.last_problem, invalid);
  }

  /// cmd_vel, and with the pose it answers the predicted path before it;
  /// /diagnostics at once when the vehicle's segment, completion or health
  /// changes with this sample (so it names the sample of the change).
  void publish(Vehicle& v, const msg::YawRateReference& ref,
               const std::optional<msg::NavState>& nav) {
    try {
      if (nav) {
        pacing_.before_write(v.cmd_vel, v.predicted);
        const std::optional<msg::CurrentEstimate> estimate = service_.current_estimate(v.id);
        const double cx = estimate ? estimate->nu_x : 0.0;
        const double cy = estimate ? estimate->nu_y : 0.0;
        v.predicted.write(ros2::predicted_path(ref, *nav, cx, cy, options_.frame_id));
      }
      // A lock-step vehicle takes each cmd_vel as the answer to its latest
      // odometry (a Twist names no sample), so a safe reference that answers
      // none is not sent; the vehicle holds by itself while it waits.
      if (nav || !options_.process.lockstep) v.cmd_vel.write(ros2::to_cmd_vel(ref));
    } catch (const std::exception& error) {
      spdlog::error("guidance_server: /{}: cmd_vel not published: {}", v.id, error.what());
    }
    v.reference = ref;
    if (ref.active_line != v.reported_line || ref.mission_complete != v.reported_complete ||
        ros2::level_of(ref.solver_status) != ros2::level_of(v.reported_status)) {
      publish_diagnostics(true);
    }
  }

  service::Counters vehicle_counters(const Vehicle& v) const {
    service::Counters counters = service_.vehicle_counters(v.id);
    counters.rejected += v.rejected.rejected + v.reader_invalid;
    if (!v.rejected.last_problem.empty()) counters.last_problem = v.rejected.last_problem;
    return counters;
  }

  void publish_diagnostics(bool force) {
    const double now = process::monotonic_seconds();
    if (!force && now - last_diagnostics_ < 1.0) return;
    last_diagnostics_ = now;
    msg::ros2::DiagnosticArray array;
    array.header.stamp = ros2::to_ros(process::wall_time());
    service::Counters total = service_.counters();
    const dds::DdsEventTotals events = participant_->event_totals();
    for (Vehicle& v : vehicles_) {
      ros2::VehicleHealth health{
          v.id,  vehicle_counters(v), v.mission_id, v.reference, service_.current_estimate(v.id),
          events};
      array.status.push_back(ros2::vehicle_status(health));
      total.rejected += v.rejected.rejected + v.reader_invalid;
      if (v.reference) {
        v.reported_line = v.reference->active_line;
        v.reported_complete = v.reference->mission_complete;
        v.reported_status = v.reference->solver_status;
      }
    }
    array.status.insert(array.status.begin(), ros2::process_status(total, service_.degraded(),
                                                                   participant_->event_totals()));
    try {
      diagnostics_.write(array);
    } catch (const std::exception& error) {
      spdlog::warn("guidance_server: diagnostics not published: {}", error.what());
    }
  }

  ServerOptions options_;
  std::shared_ptr<dds::Participant> participant_;
  guidance_service::GuidanceService service_;
  dds::Writer<msg::ros2::DiagnosticArray> diagnostics_;
  std::vector<Vehicle> vehicles_;
  process::ReaderPacing pacing_{"guidance_server", options_.process.lockstep};
  process::Wakeup wakeup_;
  double last_diagnostics_ = -1e9;
};

}  // namespace

int run_ros2_server(const ServerOptions& options) {
  Ros2GuidanceServer server(options);
  server.run();
  return 0;
}

}  // namespace mpcg::guidance_server
