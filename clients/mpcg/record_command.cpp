// mpcg record: subscribes NavState, YawRateReference, ActuatorCommand and
// CurrentEstimate of one vehicle (plus its Mission and GuidanceConfig) and
// writes the same log.csv and summary.json as `mpcg simulate`, one row per
// NavState seq (with the estimate's columns when the guidance estimates the
// current).
// summary.json also gets "processes": the last Status heard from each
// process (its deadline misses, rejections, solver failures), and their sum
// "deadline_misses_total", so a run's health is in one file.
//
// --ros2: the ROS 2 profile's topics instead (ros2_record.cpp).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "record_options.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

constexpr double kEstimateGrace = 2.0;  // s

// What the topics said about one seq.
struct Entry {
  std::optional<msg::NavState> nav;
  std::optional<msg::YawRateReference> ref;
  std::optional<msg::ActuatorCommand> command;
  std::optional<msg::CurrentEstimate> estimate;
};

simulation::EstimateColumns estimate_columns(const msg::CurrentEstimate& e) {
  return {e.nu_x, e.nu_y, e.sigma_x, e.sigma_y, e.valid, e.samples};
}

std::pair<const char*, const char*> status_and_source(msg::SolverStatus status) {
  switch (status) {
    case msg::SolverStatus::kOk:
      return {"solved", "optimal"};
    case msg::SolverStatus::kAcceptable:
      return {"acceptable", "optimal"};
    case msg::SolverStatus::kFallbackShifted:
      return {"failed", "previous_plan"};
    case msg::SolverStatus::kFallbackSaturated:
      return {"failed", "fallback_law"};
    case msg::SolverStatus::kFailed:
      return {"failed", "safe"};
    case msg::SolverStatus::kStaleNav:
      return {"none", "stale_nav"};
    case msg::SolverStatus::kIdle:
      return {"none", "idle"};
    case msg::SolverStatus::kNotUsed:
      break;
  }
  return {"none", "law"};
}

class Recorder {
 public:
  explicit Recorder(const RecordOptions& o) : o_(o) {
    scenarios::apply_preset_and_config(scenario_, o.preset, o.config);
    participant_ = process::make_participant(o.process, "mpcg-record");
    using dds::MessageType;
    navs_ = participant_->create_reader<msg::NavState>(
        process::stream_qos(*participant_, MessageType::kNavState, true));
    refs_ = participant_->create_reader<msg::YawRateReference>(
        process::stream_qos(*participant_, MessageType::kYawRateReference, true));
    commands_ = participant_->create_reader<msg::ActuatorCommand>(
        process::stream_qos(*participant_, MessageType::kActuatorCommand, true));
    estimates_ = process::optional_entity(dds::kTopicCurrentEstimate, [this] {
      return participant_->create_reader<msg::CurrentEstimate>(
          process::stream_qos(*participant_, dds::MessageType::kCurrentEstimate, true));
    });
    missions_ = participant_->create_reader<msg::Mission>();
    configs_ = participant_->create_reader<msg::GuidanceConfig>();
    statuses_ = participant_->create_reader<msg::Status>();
    navs_.set_on_data([this] { wakeup_.notify(); });
    refs_.set_on_data([this] { wakeup_.notify(); });
    commands_.set_on_data([this] { wakeup_.notify(); });
  }

  int run() {
    const double start = process::monotonic_seconds();
    while (!process::stop_requested() && !done()) {
      if (process::monotonic_seconds() - start > o_.timeout) {
        spdlog::error("mpcg record: timed out after {} s", o_.timeout);
        break;
      }
      wakeup_.wait(20ms);
      drain();
    }
    drain();
    return write(process::monotonic_seconds() - start);
  }

 private:
  void drain() {
    for (auto& m : missions_.take()) {
      if (m.vehicle_id == o_.vehicle) mission_ = m;
    }
    for (auto& c : configs_.take()) {
      if (c.vehicle_id == o_.vehicle) config_ = c;
    }
    for (auto& n : navs_.take()) {
      if (n.vehicle_id == o_.vehicle && !entries_[n.seq].nav) entries_[n.seq].nav = n;
    }
    for (auto& r : refs_.take()) {
      if (r.vehicle_id != o_.vehicle || entries_[r.seq].ref) continue;
      entries_[r.seq].ref = r;
      if (r.mission_complete && !complete_seq_) complete_seq_ = r.seq;
    }
    for (auto& c : commands_.take()) {
      if (c.vehicle_id == o_.vehicle && !entries_[c.seq].command) entries_[c.seq].command = c;
    }
    for (auto& e : estimates_ ? estimates_.take() : std::vector<msg::CurrentEstimate>{}) {
      if (e.vehicle_id != o_.vehicle || entries_[e.seq].estimate) continue;
      entries_[e.seq].estimate = e;
      saw_estimate_ = true;
    }
    for (auto& st : statuses_.take()) {
      // Process-wide ones and this vehicle's (the server has one per vehicle).
      if (st.vehicle_id.empty() || st.vehicle_id == o_.vehicle) {
        last_status_[{st.process, st.vehicle_id}] = st;
      }
    }
  }

  // The Status part of summary.json.
  void add_statuses(const std::filesystem::path& file) const {
    std::ifstream in(file);
    nlohmann::json summary = nlohmann::json::parse(in);
    in.close();
    nlohmann::json processes = nlohmann::json::array();
    std::uint64_t deadline_misses = 0;
    for (const auto& [key, st] : last_status_) {
      processes.push_back({{"process", st.process},
                           {"vehicle_id", st.vehicle_id},
                           {"state", msg::to_string(st.state)},
                           {"deadline_misses", st.deadline_misses},
                           {"rejected_messages", st.rejected_messages},
                           {"solver_failures", st.solver_failures},
                           {"published", st.published},
                           {"received", st.received},
                           {"text", st.text}});
      // The server's per-vehicle status repeats part of its process-wide one.
      if (st.vehicle_id.empty()) deadline_misses += st.deadline_misses;
    }
    summary["processes"] = processes;
    summary["deadline_misses_total"] = deadline_misses;
    std::ofstream(file) << summary.dump(2) << "\n";
  }

  double t0() const {
    for (const auto& [seq, e] : entries_) {
      // Lock-step stamps are simulation time from 0; real-time ones the epoch.
      if (e.nav) return e.nav->stamp.sec < 1000000000 ? 0.0 : e.nav->stamp.seconds();
    }
    return 0.0;
  }

  // The last row is there, and in a run that estimates the current its
  // estimate too: that comes on a topic of its own, in no fixed order with
  // the reference (waited for kEstimateGrace s of wall time at most).
  bool done() {
    const Entry* last = last_entry();
    if (last == nullptr) return false;
    if (!saw_estimate_ || last->estimate) return true;
    const double now = process::monotonic_seconds();
    if (!estimate_wait_since_) estimate_wait_since_ = now;
    return now - *estimate_wait_since_ > kEstimateGrace;
  }

  const Entry* last_entry() const {
    if (o_.until_complete && complete_seq_) {
      const auto found = entries_.find(*complete_seq_);
      return found != entries_.end() && found->second.nav ? &found->second : nullptr;
    }
    const double origin = t0();
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
      if (!it->second.nav) continue;
      return it->second.nav->stamp.seconds() - origin >= o_.duration - 1e-9 ? &it->second : nullptr;
    }
    return nullptr;
  }

  scenarios::Scenario scenario() const {
    scenarios::Scenario s = scenario_;
    if (mission_) {
      try {
        s.waypoints = checks::mission_waypoints(*mission_);
        s.U = mission_->surge_speed;
        s.switch_distance = mission_->switch_distance;
        s.turn_radius = mission_->turn_radius;
      } catch (const std::exception& error) {
        spdlog::warn("mpcg record: mission not usable: {}", error.what());
      }
    }
    if (config_) {
      try {
        s.mpc = checks::to_mpc_settings(*config_, s.mpc, s.U);
        s.r_max = config_->r_max;
        s.Ts = config_->Ts;
        const auto estimator = checks::to_estimator_settings(*config_);
        s.current_estimation = estimator.has_value();
        if (estimator) s.current_estimator = *estimator;
      } catch (const std::exception& error) {
        spdlog::warn("mpcg record: configuration not usable: {}", error.what());
      }
    }
    return s;
  }

  std::optional<simulation::LogRow> row(const Entry& e, const std::optional<path::Path>& path,
                                        double origin, int& line) const {
    if (!e.nav || (!e.ref && !e.command)) return std::nullopt;
    simulation::LogRow row;
    row.t = e.nav->stamp.seconds() - origin;
    row.x = e.nav->x;
    row.y = e.nav->y;
    row.psi = e.nav->psi;
    row.u = e.nav->u;
    row.r = e.nav->r;
    row.x_nav = e.nav->x;  // what guidance was given: the NavState itself
    row.y_nav = e.nav->y;
    if (e.ref) {
      row.r_ref = e.ref->r_ref;
      if (e.ref->active_line >= 0) line = e.ref->active_line;
      row.solve_ms = e.ref->solve_time * 1e3;
      row.iterations = e.ref->iterations;
      std::tie(row.solver_status, row.reference_source) = status_and_source(e.ref->solver_status);
    } else {
      // No reference reached the recorder: a hold, or a command tracking a
      // reference whose writer died before it got here (a killed server).
      row.r_ref = e.command->yaw_rate;
      row.solver_status = "none";
      row.reference_source =
          e.command->mode == msg::ActuatorMode::kSafeHold ? "safe_hold" : "unrecorded";
    }
    if (e.command && e.command->mode == msg::ActuatorMode::kSafeHold) {
      // The vehicle got the hold, whatever reference came too late for it.
      row.r_ref = e.command->yaw_rate;
      row.solver_status = "none";
      row.reference_source = "safe_hold";
    }
    row.line = line;
    if (path) {
      // active_line is the segment of the path with its arcs, as in `mpcg simulate`.
      const std::vector<path::PathSegment>& segments = path->segments();
      const path::Segment& segment =
          segments[std::min<std::size_t>(static_cast<std::size_t>(line), segments.size() - 1)]
              .geometry;
      const path::LineFrame frame = segment.frame({row.x, row.y}, row.psi);
      row.s = frame.s;
      row.d = frame.d;
      row.beta = frame.beta;
    }
    if (e.ref) row.d_int = e.ref->d_int;
    if (e.estimate) row.estimate = estimate_columns(*e.estimate);
    return row;
  }

  int write(double wall_s) {
    const scenarios::Scenario s = scenario();
    std::optional<path::Path> path;
    try {
      path = scenarios::mission_path(s);
    } catch (const std::exception&) {
    }
    simulation::RunResult result;
    const double origin = t0();
    int line = 0;
    for (const auto& [seq, e] : entries_) {
      if (complete_seq_ && seq > *complete_seq_) break;
      if (auto r = row(e, path, origin, line)) {
        if (r->t > o_.duration + 1e-9) break;
        result.max_abs_r_ref = std::max(result.max_abs_r_ref, std::abs(r->r_ref));
        result.log.push_back(std::move(*r));
      }
    }
    result.mission_complete = complete_seq_.has_value();
    result.legs = simulation::evaluate_legs(result.log, {s.epsilon, s.r_max});
    result.solver = simulation::solver_statistics(result.log);
    result.wall_s = wall_s;
    simulation::write_run(o_.out, s, result);
    add_statuses(std::filesystem::path(o_.out) / "summary.json");
    std::printf(
        "mpcg record: vehicle '%s': %zu rows, %s, max |r_ref| = %.4f deg/s, %zu legs; wrote %s\n",
        o_.vehicle.c_str(), result.log.size(),
        result.mission_complete ? "mission complete" : "mission not complete",
        rad_to_deg(result.max_abs_r_ref), result.legs.size(), o_.out.c_str());
    return result.log.empty() ? 1 : 0;
  }

  RecordOptions o_;
  scenarios::Scenario scenario_ = scenarios::preset_scenario();  // as `mpcg simulate`
  std::shared_ptr<dds::Participant> participant_;
  dds::Reader<msg::NavState> navs_;
  dds::Reader<msg::YawRateReference> refs_;
  dds::Reader<msg::ActuatorCommand> commands_;
  dds::Reader<msg::CurrentEstimate> estimates_;
  dds::Reader<msg::Mission> missions_;
  dds::Reader<msg::GuidanceConfig> configs_;
  dds::Reader<msg::Status> statuses_;
  process::Wakeup wakeup_;
  std::map<std::uint64_t, Entry> entries_;
  std::optional<msg::Mission> mission_;
  std::optional<msg::GuidanceConfig> config_;
  std::optional<std::uint64_t> complete_seq_;
  bool saw_estimate_ = false;
  std::optional<double> estimate_wait_since_;
  std::map<std::pair<std::string, std::string>, msg::Status> last_status_;
};

}  // namespace

CommandRunner add_record_command(CLI::App& app) {
  CLI::App* command =
      app.add_subcommand("record", "Record a vehicle's topics into log.csv and summary.json");
  auto o = std::make_shared<RecordOptions>();
  process::add_process_flags(*command, o->process);
  process::add_ros2_flag(*command, o->process);
  command->add_option("--vehicle", o->vehicle, "vehicle id")->capture_default_str();
  command
      ->add_option("--namespace", o->ros2_namespace,
                   "--ros2: the vehicle's ROS 2 namespace (rt/NS/odom, ...), also its id")
      ->capture_default_str();
  command->add_option("--frame-id", o->frame_id, "--ros2: the map frame of odometry and Path")
      ->capture_default_str();
  command->add_option("--duration", o->duration, "s of run time to record (simulated in lock-step)")
      ->capture_default_str();
  command->add_option("--out", o->out, "output directory")->capture_default_str();
  command->add_option("--preset", o->preset,
                      "the scenario's guidance settings: mission (default) | paper; overrides "
                      "the config's preset");
  command->add_flag("--until-complete", o->until_complete,
                    "stop at the reference that reports the mission complete");
  command
      ->add_option("--config", o->config,
                   "scenario YAML for what the topics do not carry (epsilon, current, ...)")
      ->check(CLI::ExistingFile);
  command->add_option("--timeout", o->timeout, "give up after this many s of wall time")
      ->capture_default_str();
  return [command, o]() {
    if (!command->parsed()) return -1;
    process::install_stop_handlers();
    if (o->process.ros2) {
      if (command->count("--vehicle") > 0) {
        throw InputError("vehicle", "with --ros2 the vehicle id is the --namespace");
      }
      o->ros2_namespace = ros2::normalize_namespace(o->ros2_namespace);
      if (o->frame_id.empty()) throw InputError("frame-id", "must not be empty");
      return run_ros2_record(*o);
    }
    for (const std::string name : {"namespace", "frame-id"}) {
      if (command->count("--" + name) > 0) throw InputError(name, "needs --ros2");
    }
    Recorder recorder(*o);
    return recorder.run();
  };
}

}  // namespace mpcg::cli
