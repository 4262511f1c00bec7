// mpcg record --ros2: the ROS 2 profile's topics of one vehicle namespace
// (rt/NS/odom, rt/NS/cmd_vel, rt/NS/mission and rt/diagnostics) into the
// same log.csv and summary.json as the native recorder, one row per
// distinct odometry stamp.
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

// What the topics said about one odometry stamp.
struct Entry {
  msg::NavState nav;
  std::optional<msg::ros2::Twist> cmd_vel;
  std::optional<SolverFigures> solver;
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

class Ros2Recorder {
 public:
  explicit Ros2Recorder(const RecordOptions& o)
      : o_(o), topics_(ros2::vehicle_topics(o.ros2_namespace)) {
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
    for (auto& path : mission_.take()) path_ = path;
    // cmd_vels first: the odometry they answer was written before them.
    const std::vector<msg::ros2::Twist> cmd_vels = cmd_vel_.take();
    const std::size_t before = entries_.size();
    for (const msg::ros2::Odometry& odometry : odom_.take()) add_odometry(odometry);
    if (o_.process.lockstep) {
      const double now = process::monotonic_seconds();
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
      while (answered_ < entries_.size() && entries_[answered_].cmd_vel) ++answered_;
      if (answered_ < entries_.size()) {
        entries_[answered_++].cmd_vel = unpaired_.front().cmd_vel;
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
    std::size_t next = before == 0 ? 0 : before - 1;
    for (const msg::ros2::Twist& cmd_vel : cmd_vels) {
      while (next < entries_.size() && entries_[next].cmd_vel) ++next;
      if (next < entries_.size()) entries_[next].cmd_vel = cmd_vel;
    }
  }

  void add_odometry(const msg::ros2::Odometry& odometry) {
    msg::NavState nav;
    try {
      nav = ros2::to_nav_state(odometry, o_.ros2_namespace, entries_.size(), o_.frame_id);
    } catch (const InputError& error) {
      spdlog::warn("mpcg record: odometry rejected: {}", error.what());
      return;
    }
    // A repeat (lock-step discovery) or a late sample adds no row.
    if (!entries_.empty() && nanoseconds(nav.stamp) <= nanoseconds(entries_.back().nav.stamp)) {
      return;
    }
    // A quaternion's yaw is wrapped to (-pi, pi]; the log's heading is
    // continuous, as the simulator's is (and the native recorder logs).
    if (!entries_.empty()) {
      const double previous = entries_.back().nav.psi;
      nav.psi = previous + wrap_to_pi(nav.psi - previous);
    }
    entries_.push_back({nav, std::nullopt, std::nullopt});
  }

  // The row of a diagnostics' last_stamp: the entry with that stamp, or
  // nothing yet if its odometry is still on the way (the status is kept for
  // the next drain). A stamp too long for the 9 digits it is printed with
  // (the wall clock's) names the newest entry, which the guidance answered
  // last as far as the recorder knows.
  std::optional<std::size_t> row_of(const msg::ros2::DiagnosticStatus& status) const {
    if (entries_.empty()) return std::nullopt;
    const double stamp = number_or(status, "last_stamp", std::nan(""));
    if (!std::isfinite(stamp) || stamp >= kResolvableStamp) return entries_.size() - 1;
    const double tolerance = 0.25 * scenario_.Ts;
    for (std::size_t i = entries_.size(); i-- > 0;) {
      const double t = entries_[i].nav.stamp.seconds();
      if (std::abs(t - stamp) <= tolerance) return i;
      if (t < stamp - tolerance) return i + 1 < entries_.size() ? std::optional(i) : std::nullopt;
    }
    return 0;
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
    if (const auto solver = ros2::value_of(status, "solver_status"); solver && *solver != "none") {
      entries_[*row].solver = SolverFigures{*solver, number_or(status, "solve_time_ms", 0.0),
                                            static_cast<int>(number_or(status, "iterations", 0))};
    }
    if (!complete_ && ros2::value_of(status, "mission_complete") == std::string("true")) {
      complete_ = row;
    }
    return true;
  }

  double t0() const {
    if (entries_.empty()) return 0.0;
    // Lock-step stamps are simulation time from 0; real-time ones the epoch.
    const msg::Time& first = entries_.front().nav.stamp;
    return first.sec < 1000000000 ? 0.0 : first.seconds();
  }

  // The last row is there with its cmd_vel: the completing one, or the one
  // --duration asks for.
  bool done() const {
    if (o_.until_complete) return complete_ && entries_[*complete_].cmd_vel;
    const double origin = t0();
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
      if (!it->cmd_vel) continue;
      return it->nav.stamp.seconds() - origin >= o_.duration - 1e-9;
    }
    return false;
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

  simulation::LogRow row(const Entry& e, std::optional<path::PathFollower>& follower,
                         double origin) const {
    simulation::LogRow row;
    row.t = e.nav.stamp.seconds() - origin;
    row.x = e.nav.x;
    row.y = e.nav.y;
    row.psi = e.nav.psi;
    row.u = e.nav.u;
    row.r = e.nav.r;
    row.x_nav = e.nav.x;  // what guidance was given: the odometry itself
    row.y_nav = e.nav.y;
    row.r_ref = e.cmd_vel->angular.z;
    row.solver_status = "none";
    row.reference_source = "cmd_vel";  // the solver's figures came for some rows only
    if (e.solver) {
      std::tie(row.solver_status, row.reference_source) = status_and_source(e.solver->status);
      row.solve_ms = e.solver->solve_ms;
      row.iterations = e.solver->iterations;
    }
    if (follower) {
      // The guidance's own leg switching, on the position it was given.
      follower->update({row.x_nav, row.y_nav});
      row.line = static_cast<int>(follower->active_index());
      const path::LineFrame frame = follower->active_segment().frame({row.x, row.y}, row.psi);
      row.s = frame.s;
      row.d = frame.d;
      row.beta = frame.beta;
    }
    return row;
  }

  int write(double wall_s) {
    const scenarios::Scenario s = scenario();
    std::optional<path::PathFollower> follower;
    try {
      follower.emplace(scenarios::mission_path(s), s.switch_distance);
    } catch (const std::exception& error) {
      spdlog::warn("mpcg record: no path to measure against: {}", error.what());
    }
    simulation::RunResult result;
    const double origin = t0();
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      if (complete_ && i > *complete_) break;
      if (!entries_[i].cmd_vel) continue;  // unanswered: no command to log
      simulation::LogRow r = row(entries_[i], follower, origin);
      if (r.t > o_.duration + 1e-9) break;
      result.max_abs_r_ref = std::max(result.max_abs_r_ref, std::abs(r.r_ref));
      result.log.push_back(std::move(r));
    }
    result.mission_complete = complete_.has_value();
    result.legs = simulation::evaluate_legs(result.log, {s.epsilon, s.r_max});
    result.solver = simulation::solver_statistics(result.log);
    result.wall_s = wall_s;
    simulation::write_run(o_.out, s, result);
    add_statuses(std::filesystem::path(o_.out) / "summary.json");
    std::printf(
        "mpcg record: ROS 2 namespace '%s': %zu rows, %s, max |r_ref| = %.4f deg/s, %zu legs; "
        "wrote %s\n",
        o_.ros2_namespace.c_str(), result.log.size(),
        result.mission_complete ? "mission complete" : "mission not complete",
        rad_to_deg(result.max_abs_r_ref), result.legs.size(), o_.out.c_str());
    return result.log.empty() ? 1 : 0;
  }

  // summary.json's "processes", as natively from Status: the last
  // DiagnosticStatus of the server and of this vehicle.
  void add_statuses(const std::filesystem::path& file) const {
    std::ifstream in(file);
    nlohmann::json summary = nlohmann::json::parse(in);
    in.close();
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
    summary["processes"] = processes;
    summary["deadline_misses_total"] = deadline_misses;
    std::ofstream(file) << summary.dump(2) << "\n";
  }

  RecordOptions o_;
  ros2::VehicleTopics topics_;
  scenarios::Scenario scenario_ = scenarios::preset_scenario();  // as `mpcg simulate`
  std::shared_ptr<dds::Participant> participant_;
  dds::Reader<msg::ros2::Odometry> odom_;
  dds::Reader<msg::ros2::Twist> cmd_vel_;
  dds::Reader<msg::ros2::Path> mission_;
  dds::Reader<msg::ros2::DiagnosticArray> diagnostics_;
  process::Wakeup wakeup_;
  std::vector<Entry> entries_;  // by stamp, each newer than the one before
  std::optional<msg::ros2::Path> path_;
  std::optional<std::size_t> complete_;  // the row the mission completed at
  std::size_t answered_ = 0;             // lock-step: entries before it have their cmd_vel
  struct Unpaired {
    msg::ros2::Twist cmd_vel;
    double arrived;  // monotonic s
  };
  std::deque<Unpaired> unpaired_;  // lock-step: cmd_vels waiting for their odometry
  std::map<std::string, msg::ros2::DiagnosticStatus> last_status_;
  std::vector<msg::ros2::DiagnosticStatus> waiting_;  // for odometry still on the way
  static constexpr std::size_t kMaxWaiting = 64;
};

}  // namespace

int run_ros2_record(const RecordOptions& options) {
  Ros2Recorder recorder(options);
  return recorder.run();
}

}  // namespace mpcg::cli
