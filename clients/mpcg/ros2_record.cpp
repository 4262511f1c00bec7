// mpcg record --ros2: the ROS 2 profile's topics of one vehicle namespace
// (rt/NS/odom, rt/NS/cmd_vel, rt/NS/mission and rt/diagnostics) into the
// same log.csv and summary.json as the native recorder, one row per
// distinct odometry stamp, streamed as the native one streams (RecordLog).
//
// What the profile's messages do not carry is rebuilt the way the guidance
// has it: a Twist has no stamp, so a cmd_vel is paired by order (cmd_vels
// are taken before odometry, so the sample a cmd_vel answers is usually in
// hand; pair_in_order and pair_with_newest say how, in lock-step and in
// real time); one finding no sample to answer repeats an answer, as the
// guidance does for a repeated stamp. The active line is the same leg
// switching (path::PathFollower) run over the recorded positions; the
// completion and the solver's figures come from /diagnostics
// (mission_complete, last_stamp, solver_status, ...).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/path/path_follower.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/ros2/diagnostics.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "record_log.hpp"
#include "record_options.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

// The solver's figures of one answered sample, from /diagnostics.
struct SolverFigures {
  std::string status;  // msg::to_string(SolverStatus)
  double solve_ms = 0.0;
  int iterations = 0;
};

std::int64_t nanoseconds(const msg::Time& time) {
  return static_cast<std::int64_t>(time.sec) * 1000000000 + time.nanosec;
}

// Below this a last_stamp's 9 digits resolve a sample (simulation time);
// above, the wall clock's stamps, they do not.
constexpr double kResolvableStamp = 1e6;  // s

// Lock-step: how long a cmd_vel waits for the odometry it answers; well
// below vehicle_sim's 0.3 s of quiet after the repeats of a sample.
constexpr double kEarlyGrace = 0.15;  // s

using process::Ros2Topic;

// The profile's QoS (process::ros2_qos), keeping every sample.
dds::QosProfile qos(Ros2Topic topic) {
  dds::QosProfile q = process::ros2_qos(topic, true);
  // Several arrays a second while lines switch fast in lock-step; the
  // reader's depth does not take part in matching.
  if (topic == Ros2Topic::kDiagnostics) q.history_depth = 256;
  return q;
}

// summary.json's solver_status / reference_source, as the native recorder
// names a reference's status.
std::pair<std::string, std::string> status_and_source(const std::string& status) {
  if (status == "ok") return {"solved", "optimal"};
  if (status == "acceptable") return {"acceptable", "optimal"};
  if (status == "fallback-shifted") return {"failed", "previous_plan"};
  if (status == "fallback-saturated") return {"failed", "fallback_law"};
  if (status == "failed") return {"failed", "safe"};
  if (status == "stale-nav") return {"none", "stale_nav"};
  if (status == "idle") return {"none", "idle"};
  return {"none", "law"};
}

double number_or(const msg::ros2::DiagnosticStatus& status, const std::string& key,
                 double otherwise) {
  const std::optional<std::string> text = ros2::value_of(status, key);
  if (!text) return otherwise;
  try {
    return std::stod(*text);
  } catch (const std::exception&) {
    return otherwise;
  }
}

// Rows go to log.csv as they are decided (crash-safe recording,
// docs/reliability.md section 5), in the order the odometry came: a sample
// with its cmd_vel waits at most kRowGrace s of wall time for its solver
// figures; one without waits kRowGrace (real time) or kLockstepGrace
// (lock-step: the vehicle waits for the answer too) and is written marked
// no_guidance once a newer sample is in. Only the rows still waiting and
// the last kKeptRows written stay in memory.
constexpr double kRowGrace = 0.5;       // s
constexpr double kLockstepGrace = 5.0;  // s
constexpr std::size_t kKeptRows = 256;  // written rows a late /diagnostics may still name
constexpr double kProgressEvery = 5.0;  // s of wall time between progress lines

class Ros2Recorder {
 public:
  explicit Ros2Recorder(const RecordOptions& o)
      : o_(o), topics_(ros2::vehicle_topics(o.ros2_namespace)), log_(o.out) {
    scenarios::apply_preset_and_config(scenario_, o.preset, o.config);
    participant_ = process::make_participant(o.process, "mpcg-record");
    odom_ =
        participant_->create_reader<msg::ros2::Odometry>(topics_.odom, qos(Ros2Topic::kOdometryIn));
    cmd_vel_ =
        participant_->create_reader<msg::ros2::Twist>(topics_.cmd_vel, qos(Ros2Topic::kCommand));
    mission_ =
        participant_->create_reader<msg::ros2::Path>(topics_.mission, qos(Ros2Topic::kMission));
    diagnostics_ = participant_->create_reader<msg::ros2::DiagnosticArray>(
        ros2::kDiagnosticsTopic, qos(Ros2Topic::kDiagnostics));
    odom_.set_on_data([this] { wakeup_.notify(); });
    cmd_vel_.set_on_data([this] { wakeup_.notify(); });
    diagnostics_.set_on_data([this] { wakeup_.notify(); });
  }

  int run() { return run_recording(*this, wakeup_, o_.timeout); }

 private:
  template <class Recorder>
  friend int cli::run_recording(Recorder& recorder, process::Wakeup& wakeup, double timeout);
  bool finished() const { return finished_; }
  // What the topics said about one odometry stamp.
  struct Entry {
    msg::NavState nav;
    std::optional<msg::ros2::Twist> cmd_vel;
    std::optional<SolverFigures> solver;
    double arrived = 0.0;  // monotonic s
    bool late = false;     // older than a sample before it: written, never answered
    bool written = false;
  };

  // Entries by absolute index (rows written and trimmed keep their numbers).
  std::size_t end() const { return base_ + entries_.size(); }
  Entry& at(std::size_t i) { return entries_[i - base_]; }
  const Entry& at(std::size_t i) const { return entries_[i - base_]; }
  // Whether a cmd_vel may still be paired with entry i.
  bool open(std::size_t i) const {
    const Entry& e = at(i);
    return !e.cmd_vel && !e.late && !e.written;
  }

  void drain() {
    for (auto& path : mission_.take()) {
      path_ = path;
      follower_.reset();  // the rows from now on use its path
    }
    // cmd_vels first: the odometry they answer was written before them.
    const std::vector<msg::ros2::Twist> cmd_vels = cmd_vel_.take();
    const std::size_t before = end();
    const double now = process::monotonic_seconds();
    for (const msg::ros2::Odometry& odometry : odom_.take()) add_odometry(odometry, now);
    if (o_.process.lockstep) {
      for (const msg::ros2::Twist& cmd_vel : cmd_vels) unpaired_.push_back({cmd_vel, now});
      pair_in_order(now);
    } else {
      pair_with_newest(cmd_vels, before);
    }
    std::vector<msg::ros2::DiagnosticStatus> statuses;
    for (msg::ros2::DiagnosticArray& array : diagnostics_.take()) {
      for (msg::ros2::DiagnosticStatus& status : array.status)
        statuses.push_back(std::move(status));
    }
    on_statuses(statuses);
  }

  // Lock-step: the answers come in order, one per sample (the vehicle
  // waits for each), so a cmd_vel answers the sample after the one answered
  // last, even when it came in after the next sample's odometry between the
  // two takes. One that finds every sample answered may have outrun the
  // odometry it answers (another vendor's transport): it waits kEarlyGrace
  // for it, and is the answer to a repeat after that (the repeats of a
  // sample stop kQuiet before the vehicle's next sample).
  void pair_in_order(double now) {
    while (!unpaired_.empty()) {
      answered_ = std::max(answered_, base_);
      while (answered_ < end() && !open(answered_)) ++answered_;
      if (answered_ < end()) {
        at(answered_++).cmd_vel = unpaired_.front().cmd_vel;
      } else if (now - unpaired_.front().arrived <= kEarlyGrace) {
        return;
      }
      unpaired_.pop_front();
    }
  }

  // Real time: samples may go unanswered, so a cmd_vel answers the newest
  // sample seen before this drain, or else the first new in it, not yet
  // answered; none: the answer to a repeat.
  void pair_with_newest(const std::vector<msg::ros2::Twist>& cmd_vels, std::size_t before) {
    std::size_t next = std::max(base_, before == 0 ? 0 : before - 1);
    for (const msg::ros2::Twist& cmd_vel : cmd_vels) {
      while (next < end() && !open(next)) ++next;
      if (next < end()) at(next).cmd_vel = cmd_vel;
    }
  }

  // The newest sample in hand that is not a late one.
  const Entry* newest() const {
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
      if (!it->late) return &*it;
    }
    return nullptr;
  }

  void add_odometry(const msg::ros2::Odometry& odometry, double now) {
    msg::NavState nav;
    try {
      nav = ros2::to_nav_state(odometry, o_.ros2_namespace, end(), o_.frame_id);
    } catch (const InputError& error) {
      spdlog::warn("mpcg record: odometry rejected: {}", error.what());
      return;
    }
    Entry entry{nav, std::nullopt, std::nullopt, now, false, false};
    if (const Entry* previous = newest()) {
      const std::int64_t stamp = nanoseconds(nav.stamp);
      const std::int64_t newest_stamp = nanoseconds(previous->nav.stamp);
      if (stamp == newest_stamp) {
        ++resent_;  // a repeat (lock-step republishing): no new row
        return;
      }
      entry.late = stamp < newest_stamp;
      // A quaternion's yaw is wrapped to (-pi, pi]; the log's heading is
      // continuous, as the simulator's is (and the native recorder logs).
      entry.nav.psi = previous->nav.psi + wrap_to_pi(nav.psi - previous->nav.psi);
    } else if (last_psi_) {
      entry.nav.psi = *last_psi_ + wrap_to_pi(nav.psi - *last_psi_);
    }
    entries_.push_back(entry);
  }

  // The row of a diagnostics' last_stamp: the entry with that stamp, or
  // nothing yet if its odometry is still on the way (the status is kept for
  // the next drain). A stamp too long for the 9 digits it is printed with
  // (the wall clock's) names the newest entry, which the guidance answered
  // last as far as the recorder knows.
  std::optional<std::size_t> row_of(const msg::ros2::DiagnosticStatus& status) const {
    if (entries_.empty()) return std::nullopt;
    const double stamp = number_or(status, "last_stamp", std::nan(""));
    if (!std::isfinite(stamp) || stamp >= kResolvableStamp) return end() - 1;
    const double tolerance = 0.25 * scenario_.Ts;
    for (std::size_t i = end(); i-- > base_;) {
      if (at(i).late) continue;
      const double t = at(i).nav.stamp.seconds();
      if (std::abs(t - stamp) <= tolerance) return i;
      if (t < stamp - tolerance) return i + 1 < end() ? std::optional(i) : std::nullopt;
    }
    return base_;
  }

  void on_statuses(const std::vector<msg::ros2::DiagnosticStatus>& statuses) {
    std::vector<msg::ros2::DiagnosticStatus> mine;
    mine.swap(waiting_);  // the older ones first
    for (const msg::ros2::DiagnosticStatus& status : statuses) {
      if (status.name == ros2::vehicle_diagnostic_name(o_.ros2_namespace)) {
        mine.push_back(status);
      } else if (status.name != ros2::kGuidanceDiagnosticName) {
        continue;
      }
      last_status_[status.name] = status;
    }
    for (const msg::ros2::DiagnosticStatus& status : mine) {
      if (!place(status) && waiting_.size() < kMaxWaiting) waiting_.push_back(status);
    }
  }

  // Puts the vehicle's status on its row; false if that row is not here yet.
  bool place(const msg::ros2::DiagnosticStatus& status) {
    const std::optional<std::size_t> row = row_of(status);
    if (!row) return false;
    Entry& entry = at(*row);
    if (const auto solver = ros2::value_of(status, "solver_status");
        solver && *solver != "none" && !entry.written) {
      entry.solver = SolverFigures{*solver, number_or(status, "solve_time_ms", 0.0),
                                   static_cast<int>(number_or(status, "iterations", 0))};
    }
    if (!complete_ && ros2::value_of(status, "mission_complete") == std::string("true")) {
      complete_ = row;
      // Its row already written (the status came after kRowGrace): done.
      if (o_.until_complete && entry.written) finished_ = true;
    }
    return true;
  }

  // `newer`: a sample came after this one.
  bool ready(const Entry& e, double now, bool newer) const {
    if (e.late) return true;
    const double waited = now - e.arrived;
    if (e.cmd_vel) return (e.solver && path_) || waited > kRowGrace;
    return newer && waited > (o_.process.lockstep ? kLockstepGrace : kRowGrace);
  }

  void write_ready(bool everything) {
    const double now = process::monotonic_seconds();
    bool wrote = false;
    while (!finished_ && next_write_ < end() &&
           (everything || ready(at(next_write_), now, next_write_ + 1 < end()))) {
      wrote = write_row(next_write_) || wrote;
      ++next_write_;
    }
    if (wrote) log_.flush();
    while (!entries_.empty() && base_ < next_write_ && entries_.size() > kKeptRows) {
      last_psi_ = entries_.front().nav.psi;
      entries_.pop_front();
      ++base_;
    }
  }

  // Writes row i unless it is past the end of the record; false if not.
  bool write_row(std::size_t i) {
    Entry& e = at(i);
    if (!origin_) {
      // Lock-step stamps are simulation time from 0; real-time ones the epoch.
      origin_ = e.nav.stamp.sec < 1000000000 ? 0.0 : e.nav.stamp.seconds();
    }
    const double t = e.nav.stamp.seconds() - *origin_;
    if (!o_.until_complete && t > o_.duration + 1e-9) {
      finished_ = true;
      return false;
    }
    log_.write(row(e, t), "", e.cmd_vel.has_value());
    e.written = true;
    if (o_.until_complete ? complete_ && i >= *complete_ : t >= o_.duration - 1e-9) {
      finished_ = true;
    }
    return true;
  }

  // The scenario the rows are measured against: --config's, with the
  // mission Path's waypoints (the server's parameters are the config's).
  scenarios::Scenario scenario() const {
    scenarios::Scenario s = scenario_;
    if (!path_) return s;
    try {
      const msg::Mission mission = ros2::to_mission(*path_, {s.U, s.switch_distance, s.turn_radius},
                                                    o_.ros2_namespace, 1, o_.frame_id);
      s.waypoints = checks::mission_waypoints(mission);
    } catch (const std::exception& error) {
      spdlog::warn("mpcg record: mission Path not usable: {}", error.what());
    }
    return s;
  }

  /// The guidance's own leg switching over the recorded positions, on the
  /// mission heard last (the config's without one); nothing if no path.
  std::optional<path::PathFollower>& follower() {
    if (!follower_) {
      follower_.emplace(std::nullopt);
      const scenarios::Scenario s = scenario();
      try {
        follower_->emplace(scenarios::mission_path(s), s.switch_distance);
      } catch (const std::exception& error) {
        spdlog::warn("mpcg record: no path to measure against: {}", error.what());
      }
    }
    return *follower_;
  }

  simulation::LogRow row(const Entry& e, double t) {
    simulation::LogRow row;
    row.t = t;
    row.x = e.nav.x;
    row.y = e.nav.y;
    row.psi = e.nav.psi;
    row.u = e.nav.u;
    row.r = e.nav.r;
    row.x_nav = e.nav.x;  // what guidance was given: the odometry itself
    row.y_nav = e.nav.y;
    row.solver_status = "none";
    if (e.cmd_vel) {
      row.r_ref = e.cmd_vel->angular.z;
      row.reference_source = "cmd_vel";  // the solver's figures came for some rows only
    } else {
      row.reference_source = "unrecorded";  // marked no_guidance, left out of the indices
    }
    if (e.cmd_vel && e.solver) {
      std::tie(row.solver_status, row.reference_source) = status_and_source(e.solver->status);
      row.solve_ms = e.solver->solve_ms;
      row.iterations = e.solver->iterations;
    }
    if (std::optional<path::PathFollower>& f = follower()) {
      // The guidance's own leg switching, on the position it was given; a
      // late sample does not move it back.
      if (!e.late) f->update({row.x_nav, row.y_nav});
      row.line = static_cast<int>(f->active_index());
      const path::LineFrame frame = f->active_segment().frame({row.x, row.y}, row.psi);
      row.s = frame.s;
      row.d = frame.d;
      row.beta = frame.beta;
    }
    line_ = row.line;
    if (e.cmd_vel) ++answered_rows_;
    return row;
  }

  // About every kProgressEvery s: rows, leg and answers so far (stderr).
  void progress() {
    const double now = process::monotonic_seconds();
    if (now - last_progress_ < kProgressEvery) return;
    last_progress_ = now;
    const std::optional<double> last_t = log_.last_t();
    std::fprintf(stderr, "mpcg record: %zu rows (t = %s s), line %d, %zu answered, %zu marked\n",
                 log_.rows(), last_t ? std::to_string(*last_t).c_str() : "n/a", line_,
                 answered_rows_, log_.marked_rows());
  }

  // summary.json from log.csv read back, as `mpcg evaluate` reads it.
  int finish(double wall_s) {
    const auto [processes, deadline_misses] = statuses();
    const RecordLog::Outcome outcome =
        log_.finish(scenario(), complete_.has_value(), wall_s, resent_, processes, deadline_misses);
    const simulation::RunResult& result = outcome.result;
    std::printf(
        "mpcg record: ROS 2 namespace '%s': %zu rows (%zu marked, %zu left out of the indices), "
        "%s, max |r_ref| = %.4f deg/s, %zu legs; wrote %s\n",
        o_.ros2_namespace.c_str(), outcome.written, log_.marked_rows(), outcome.skipped.total(),
        result.mission_complete ? "mission complete" : "mission not complete",
        rad_to_deg(result.max_abs_r_ref), result.legs.size(), o_.out.c_str());
    return result.log.empty() ? 1 : 0;
  }

  // summary.json's "processes", as natively from Status (the last
  // DiagnosticStatus of the server and of this vehicle), and their deadline
  // misses in all.
  std::pair<nlohmann::json, std::uint64_t> statuses() const {
    nlohmann::json processes = nlohmann::json::array();
    std::uint64_t deadline_misses = 0;
    for (const auto& [name, st] : last_status_) {
      const bool vehicle = name != ros2::kGuidanceDiagnosticName;
      auto count = [&st](const char* key) {
        return static_cast<std::uint64_t>(number_or(st, key, 0.0));
      };
      processes.push_back({{"process", ros2::kGuidanceDiagnosticName},
                           {"vehicle_id", vehicle ? st.hardware_id : ""},
                           {"state", ros2::level_name(st.level)},
                           {"deadline_misses", count("deadline_misses")},
                           {"rejected_messages", count("rejected_messages")},
                           {"solver_failures", count("solver_failures")},
                           {"published", count("published")},
                           {"received", count("received")},
                           {"text", st.message}});
      // The vehicle's entry repeats part of the process-wide one.
      if (!vehicle) deadline_misses += count("deadline_misses");
    }
    return {processes, deadline_misses};
  }

  RecordOptions o_;
  ros2::VehicleTopics topics_;
  RecordLog log_;
  scenarios::Scenario scenario_ = scenarios::preset_scenario();  // as `mpcg simulate`
  std::shared_ptr<dds::Participant> participant_;
  dds::Reader<msg::ros2::Odometry> odom_;
  dds::Reader<msg::ros2::Twist> cmd_vel_;
  dds::Reader<msg::ros2::Path> mission_;
  dds::Reader<msg::ros2::DiagnosticArray> diagnostics_;
  process::Wakeup wakeup_;
  std::deque<Entry> entries_;  // in the order the odometry came
  std::size_t base_ = 0;       // the absolute index of entries_.front()
  std::size_t next_write_ = 0;
  std::optional<double> last_psi_;  // of the newest entry trimmed, for a continuous heading
  std::optional<msg::ros2::Path> path_;
  std::optional<std::optional<path::PathFollower>> follower_;  // unset: to build
  std::optional<double> origin_;
  std::optional<std::size_t> complete_;  // the row the mission completed at
  bool finished_ = false;
  std::size_t answered_ = 0;  // lock-step: entries before it have their cmd_vel
  struct Unpaired {
    msg::ros2::Twist cmd_vel;
    double arrived;  // monotonic s
  };
  std::deque<Unpaired> unpaired_;  // lock-step: cmd_vels waiting for their odometry
  std::map<std::string, msg::ros2::DiagnosticStatus> last_status_;
  std::vector<msg::ros2::DiagnosticStatus> waiting_;  // for odometry still on the way
  static constexpr std::size_t kMaxWaiting = 64;
  std::size_t resent_ = 0;  // odometry that came again with the same stamp
  std::size_t answered_rows_ = 0;
  int line_ = 0;
  double last_progress_ = process::monotonic_seconds();
};

}  // namespace

int run_ros2_record(const RecordOptions& options) {
  Ros2Recorder recorder(options);
  return recorder.run();
}

}  // namespace mpcg::cli
