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
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "plot_command.hpp"
#include "record_log.hpp"
#include "record_options.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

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

// Rows go to log.csv as they come (crash-safe recording, docs/reliability.md):
// each NavState waits at most kRowGrace s of wall time for its reference,
// command and estimate, is written in the order the NavStates came, and
// what is written is flushed at once. Only the rows still waiting and a
// bounded window of seqs stay in memory.
constexpr double kRowGrace = 0.5;              // s
constexpr double kLockstepGrace = 5.0;         // s, lock-step: the loop waits for the answer too
constexpr std::size_t kRememberedSeqs = 4096;  // to mark a repeated seq
constexpr std::size_t kMaxEarlyParts = 4096;   // answers waiting for their NavState
constexpr double kProgressEvery = 5.0;         // s of wall time between progress lines

// A NavState and what came for it, waiting to be written.
struct Pending {
  Entry entry;
  double since = 0.0;  // wall time its NavState came
};

class Recorder {
 public:
  explicit Recorder(const RecordOptions& o) : o_(o), log_(o.out) {
    scenarios::apply_preset_and_config(scenario_, o.preset, o.config);
    participant_ = process::make_participant(o.process, "mpcg-record", o.vehicle);
    using dds::MessageType;
    refs_ = participant_->create_reader<msg::YawRateReference>(
        process::stream_qos(*participant_, MessageType::kYawRateReference, true));
    commands_ = participant_->create_reader<msg::ActuatorCommand>(
        process::stream_qos(*participant_, MessageType::kActuatorCommand, true));
    if (o.process.lockstep) wait_for_the_loop();
    navs_ = participant_->create_reader<msg::NavState>(
        process::stream_qos(*participant_, MessageType::kNavState, true));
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

  int run() { return run_recording(*this, wakeup_, o_.timeout); }

 private:
  /// Lock-step: the vehicle starts once its NavState readers are there, the
  /// recorder's among them, and does not wait for the recorder after that.
  /// So the recorder reads NavState only once it hears the references and
  /// the commands too: a pair that matches late (a secure cross-vendor
  /// handshake recovered by recreating a participant, docs/security.md)
  /// delays the run instead of leaving its rows without their answers.
  void wait_for_the_loop() {
    constexpr double kJoinWait = 20.0;  // s, below vehicle_sim's wait for its readers
    const double start = process::monotonic_seconds();
    while (!process::stop_requested() && process::monotonic_seconds() - start < kJoinWait) {
      if (refs_.matched_writers() > 0 && commands_.matched_writers() > 0) return;
      std::this_thread::sleep_for(20ms);
    }
    if (!process::stop_requested()) {
      spdlog::warn(
          "mpcg record: after {} s, {} reference and {} command writers: recording without them",
          kJoinWait, refs_.matched_writers(), commands_.matched_writers());
    }
  }

  template <class Recorder>
  friend int cli::run_recording(Recorder& recorder, process::Wakeup& wakeup, double timeout);
  bool finished() const { return finished_; }
  void drain() {
    for (auto& m : missions_.take()) {
      if (m.vehicle_id != o_.vehicle) continue;
      mission_ = m;
      path_.reset();  // the rows from now on use its path
    }
    for (auto& c : configs_.take()) {
      if (c.vehicle_id == o_.vehicle) config_ = c;
    }
    const double now = process::monotonic_seconds();
    for (auto& n : navs_.take()) {
      if (n.vehicle_id != o_.vehicle) continue;
      if (resent(n)) {
        ++resent_;  // the same sample again (lock-step resends it): no new row
        continue;
      }
      Pending pending{Entry{}, now};
      const auto early = early_.find(n.seq);
      if (early != early_.end()) {
        pending.entry = std::move(early->second);
        early_.erase(early);
      }
      pending.entry.nav = n;
      pending_.push_back(std::move(pending));
    }
    for (auto& r : refs_.take()) {
      if (r.vehicle_id != o_.vehicle) continue;
      if (r.mission_complete) note_complete(r.seq);
      attach(r.seq, &Entry::ref, r);
    }
    for (auto& c : commands_.take()) {
      if (c.vehicle_id == o_.vehicle) attach(c.seq, &Entry::command, c);
    }
    for (auto& e : estimates_ ? estimates_.take() : std::vector<msg::CurrentEstimate>{}) {
      if (e.vehicle_id != o_.vehicle) continue;
      saw_estimate_ = true;
      attach(e.seq, &Entry::estimate, e);
    }
    for (auto& st : statuses_.take()) {
      // Process-wide ones and this vehicle's (the server has one per vehicle).
      if (st.vehicle_id.empty() || st.vehicle_id == o_.vehicle) {
        last_status_[{st.process, st.vehicle_id}] = st;
      }
    }
  }

  /// A reference, command or estimate to the NavState of its seq still
  /// waiting (the newest one of that seq), or kept until its NavState comes.
  template <typename T>
  void attach(std::uint64_t seq, std::optional<T> Entry::*part, const T& value) {
    for (auto it = pending_.rbegin(); it != pending_.rend(); ++it) {
      if (it->entry.nav->seq != seq) continue;
      if (!(it->entry.*part)) it->entry.*part = value;
      return;
    }
    if (written_.count(seq) > 0) return;  // too late for its row
    Entry& early = early_[seq];
    if (!(early.*part)) early.*part = value;
    while (early_.size() > kMaxEarlyParts) early_.erase(early_.begin());
  }  /// The same NavState (seq and stamp) as one waiting or written.
  bool resent(const msg::NavState& n) const {
    for (const Pending& p : pending_) {
      if (p.entry.nav->seq == n.seq && p.entry.nav->stamp == n.stamp) return true;
    }
    const auto written = written_.find(n.seq);
    return written != written_.end() && written->second == n.stamp;
  }

  void note_complete(std::uint64_t seq) {
    mission_complete_ = true;
    if (!complete_seq_) complete_seq_ = seq;
    // Its row already written (the reference came after kRowGrace): done.
    if (o_.until_complete && written_.count(seq) > 0) finished_ = true;
  }  // `newer`: a NavState of another sample waits behind this one.
  bool ready(const Pending& p, double now, bool newer) const {
    const double waited = now - p.since;
    if (waited > kLockstepGrace) return true;
    const Entry& e = p.entry;
    const bool answered = e.ref && e.command && (!saw_estimate_ || e.estimate);
    // The header waits for the GuidanceConfig (are the estimate columns in?).
    if (answered && (log_.begun() || config_)) return true;
    if (waited <= kRowGrace) return false;
    // In lock-step the vehicle waits for this sample's command: until it
    // moves on, waiting loses nothing.
    return !o_.process.lockstep || newer;
  }

  void write_ready(bool everything) {
    const double now = process::monotonic_seconds();
    bool wrote = false;
    while (!finished_ && !pending_.empty() &&
           (everything || ready(pending_.front(), now, pending_.size() > 1))) {
      wrote = write_row(pending_.front().entry) || wrote;
      pending_.pop_front();
    }
    if (wrote) log_.flush();
  }

  void open_writer() {
    std::optional<bool> estimating;
    if (config_) {
      try {
        estimating = checks::to_estimator_settings(*config_).has_value();
      } catch (const std::exception&) {
      }
    }
    log_.begin(saw_estimate_ || estimating.value_or(false));
  }

  /// The seq marks of a row (LogRow::note) against the rows written before
  /// it; RecordLog adds time_back and no_guidance.
  std::string seq_marks(std::uint64_t seq) const {
    std::string note;
    const auto add = [&note](const char* mark) {
      note += (note.empty() ? "" : "+") + std::string(mark);
    };
    if (written_.count(seq) > 0) {
      add("repeated");
    } else if (last_seq_ && seq < *last_seq_) {
      add("seq_back");
    } else if (last_seq_ && seq > *last_seq_ + 1 && written_.count(seq - 1) == 0) {
      add("seq_gap");
    }
    return note;
  }

  // Writes the row of `e` unless past the end of the record; false if not.
  bool write_row(const Entry& e) {
    if (!origin_) {
      // Lock-step stamps are simulation time from 0; real-time ones the epoch.
      origin_ = e.nav->stamp.sec < 1000000000 ? 0.0 : e.nav->stamp.seconds();
    }
    const double t = e.nav->stamp.seconds() - *origin_;
    if (!o_.until_complete && t > o_.duration + 1e-9) {
      finished_ = true;
      return false;
    }
    if (!log_.begun()) open_writer();
    if (e.estimate && !log_.estimate_columns() && !warned_estimate_) {
      spdlog::warn(
          "mpcg record: current estimates came after log.csv was begun without their columns");
      warned_estimate_ = true;
    }
    const std::uint64_t seq = e.nav->seq;
    log_.write(row(e, t), seq_marks(seq), e.ref || e.command);
    // A repeated seq is out of the sequence: the next row is judged by the one before.
    if (written_.count(seq) == 0) last_seq_ = seq;
    remember(seq, e.nav->stamp);
    if (e.ref) {
      ++answered_;
      if (e.ref->solver_status == msg::SolverStatus::kFailed ||
          e.ref->solver_status == msg::SolverStatus::kFallbackShifted ||
          e.ref->solver_status == msg::SolverStatus::kFallbackSaturated) {
        ++solver_failures_;
      }
    }
    if (o_.until_complete ? complete_seq_ && written_.count(*complete_seq_) > 0
                          : t >= o_.duration - 1e-9) {
      finished_ = true;
    }
    return true;
  }

  void remember(std::uint64_t seq, const msg::Time& stamp) {
    if (!written_.emplace(seq, stamp).second) return;
    written_order_.push_back(seq);
    if (written_order_.size() > kRememberedSeqs) {
      written_.erase(written_order_.front());
      written_order_.pop_front();
    }
  }

  // About every kProgressEvery s: rows, leg and solver health so far (stderr).
  void progress() {
    const double now = process::monotonic_seconds();
    if (now - last_progress_ < kProgressEvery) return;
    last_progress_ = now;
    const std::size_t rows = log_.rows();
    const std::optional<double> last_t = log_.last_t();
    std::fprintf(stderr,
                 "mpcg record: %zu rows (t = %s s), line %d, %zu answered, %zu solver failures, "
                 "%zu marked\n",
                 rows, last_t ? std::to_string(*last_t).c_str() : "n/a", line_, answered_,
                 solver_failures_, log_.marked_rows());
  }

  // summary.json's "processes" and their deadline misses in all.
  std::pair<nlohmann::json, std::uint64_t> statuses() const {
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
    return {processes, deadline_misses};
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

  /// The path of the mission heard last (the config's without one).
  const std::optional<path::Path>& path() {
    if (!path_) {
      try {
        path_ = scenarios::mission_path(scenario());
      } catch (const std::exception&) {
        path_.emplace(std::nullopt);
      }
    }
    return *path_;
  }

  simulation::LogRow row(const Entry& e, double t) {
    simulation::LogRow row;
    row.t = t;
    row.x = e.nav->x;
    row.y = e.nav->y;
    row.psi = e.nav->psi;
    row.u = e.nav->u;
    row.r = e.nav->r;
    row.x_nav = e.nav->x;  // what guidance was given: the NavState itself
    row.y_nav = e.nav->y;
    if (e.ref) {
      row.r_ref = e.ref->r_ref;
      if (e.ref->active_line >= 0) line_ = e.ref->active_line;
      row.solve_ms = e.ref->solve_time * 1e3;
      row.iterations = e.ref->iterations;
      std::tie(row.solver_status, row.reference_source) = status_and_source(e.ref->solver_status);
    } else if (e.command) {
      // No reference reached the recorder: a hold, or a command tracking a
      // reference whose writer died before it got here (a killed server).
      row.r_ref = e.command->yaw_rate;
      row.solver_status = "none";
      row.reference_source =
          e.command->mode == msg::ActuatorMode::kSafeHold ? "safe_hold" : "unrecorded";
    } else {
      // Neither came: written, marked no_guidance, left out of the indices.
      row.solver_status = "none";
      row.reference_source = "unrecorded";
    }
    if (e.command && e.command->mode == msg::ActuatorMode::kSafeHold) {
      // The vehicle got the hold, whatever reference came too late for it.
      row.r_ref = e.command->yaw_rate;
      row.solver_status = "none";
      row.reference_source = "safe_hold";
    }
    row.line = line_;
    if (const std::optional<path::Path>& p = path()) {
      // active_line is the segment of the path with its arcs, as in `mpcg simulate`.
      const std::vector<path::PathSegment>& segments = p->segments();
      const path::Segment& segment =
          segments[std::min<std::size_t>(static_cast<std::size_t>(line_), segments.size() - 1)]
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

  // summary.json from log.csv read back, as `mpcg evaluate` reads it.
  int finish(double wall_s) {
    if (!log_.begun()) open_writer();  // no row: a log.csv of its header
    const auto [processes, deadline_misses] = statuses();
    const RecordLog::Outcome outcome =
        log_.finish(scenario(), mission_complete_, wall_s, resent_, processes, deadline_misses);
    const simulation::RunResult& result = outcome.result;
    std::printf(
        "mpcg record: vehicle '%s': %zu rows (%zu marked, %zu left out of the indices), %s, "
        "max |r_ref| = %.4f deg/s, %zu legs; wrote %s\n",
        o_.vehicle.c_str(), outcome.written, log_.marked_rows(), outcome.skipped.total(),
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
  std::deque<Pending> pending_;                 // in the order their NavStates came
  std::map<std::uint64_t, Entry> early_;        // answers before their NavState
  std::map<std::uint64_t, msg::Time> written_;  // the last kRememberedSeqs seqs written
  std::deque<std::uint64_t> written_order_;
  RecordLog log_;
  bool warned_estimate_ = false;
  std::optional<std::optional<path::Path>> path_;  // unset: to compute
  std::optional<double> origin_;
  std::optional<std::uint64_t> last_seq_;
  int line_ = 0;
  std::optional<msg::Mission> mission_;
  std::optional<msg::GuidanceConfig> config_;
  std::optional<std::uint64_t> complete_seq_;
  bool mission_complete_ = false;
  bool finished_ = false;
  bool saw_estimate_ = false;
  std::size_t resent_ = 0;  // NavStates that came again, same seq and stamp
  std::size_t answered_ = 0;
  std::size_t solver_failures_ = 0;
  double last_progress_ = process::monotonic_seconds();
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
  add_plot_flag(*command, o->plot);
  return [command, o]() {
    if (!command->parsed()) return -1;
    // Every value before anything starts or is written (exit 2 naming it).
    require_positive("duration", o->duration);
    require_positive("timeout", o->timeout);
    if (o->process.ros2) {
      if (command->count("--vehicle") > 0) {
        throw InputError("vehicle", "with --ros2 the vehicle id is the --namespace");
      }
      o->ros2_namespace = ros2::normalize_namespace(o->ros2_namespace);
      if (o->frame_id.empty()) throw InputError("frame-id", "must not be empty");
      simulation::prepare_run_directory(o->out, "out");
      process::install_stop_handlers();
      const int status = run_ros2_record(*o);
      plot_if_asked(o->plot, std::filesystem::path(o->out) / "log.csv");
      return status;
    }
    for (const std::string name : {"namespace", "frame-id"}) {
      if (command->count("--" + name) > 0) throw InputError(name, "needs --ros2");
    }
    simulation::prepare_run_directory(o->out, "out");
    process::install_stop_handlers();
    Recorder recorder(*o);
    const int status = recorder.run();
    plot_if_asked(o->plot, std::filesystem::path(o->out) / "log.csv");
    return status;
  };
}

}  // namespace mpcg::cli
