// vehicle_sim --ros2 (ros2_vehicle_sim.hpp).
//
// Lock-step: Twist has no stamp or sequence number, so the answer to an
// odometry sample is known by order alone. At the start the first sample is
// republished every kDiscoveryRepublish until the first cmd_vel comes (the
// guidance may match late, or get its mission late); the guidance answers
// each repeat with the same cmd_vel, so the vehicle then waits until none
// has come for kQuiet and steps with the latest. From then on each sample
// goes out once (reliable, matched both ways; keep last 256 in lock-step,
// process::ros2_qos) and exactly one cmd_vel answers it. A sample left
// unanswered for kReferenceTimeout gets the safe hold, as natively from
// low_level_controller, and the next sample is synchronised as the first
// one was (its late answer may still come).
//
// Real time: as natively, one sample per Ts of wall clock; each cmd_vel is
// tracked as it comes from the latest sample, and the hold follows once
// none has come for kStaleAfter.
#include "ros2_vehicle_sim.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <deque>
#include <optional>
#include <thread>

#include "mpcg/common/input_error.hpp"
#include "mpcg/process/reader_pacing.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/vehicle_service/cmd_vel_tracker.hpp"
#include "mpcg/vehicle_service/vehicle_simulator.hpp"

namespace mpcg::vehicle_app {

namespace {

using namespace std::chrono_literals;

constexpr double kDiscoveryRepublish = 0.1;  // s
constexpr double kQuiet = 0.3;               // s without a cmd_vel: the repeats are over
// low_level_controller's lock-step reference timeout and real-time
// stale_after, whose holds the embedded controller takes over.
constexpr double kReferenceTimeout = 1.0;  // s, lock-step
constexpr double kStaleAfter = 0.5;        // s, real time
// Above kReferenceTimeout: the simulator's own safe command stays the
// backstop it is natively.
constexpr double kLockstepCommandTimeout = 2.0;

using process::Ros2Topic;

class Ros2VehicleSim {
 public:
  Ros2VehicleSim(const SimOptions& options, const scenarios::Scenario& scenario)
      : options_(options),
        scenario_(scenario),
        vehicle_id_(ros2::normalize_namespace(options.ros2_namespace)),
        topics_(ros2::vehicle_topics(vehicle_id_)),
        participant_(process::make_participant(options.process, "vehicle_sim")),
        sim_(scenario, vehicle_id_, options.process.lockstep,
             options.process.lockstep ? std::max(options.command_timeout, kLockstepCommandTimeout)
                                      : options.command_timeout),
        tracker_(scenario),
        odom_(participant_->create_writer<msg::ros2::Odometry>(
            topics_.odom, process::ros2_qos(Ros2Topic::kOdometryOut, options.process.lockstep))),
        cmd_vel_(participant_->create_reader<msg::ros2::Twist>(
            topics_.cmd_vel, process::ros2_qos(Ros2Topic::kCommand, options.process.lockstep))) {
    cmd_vel_.set_on_data([this] { wakeup_.notify(); });
  }

  int run() {
    spdlog::info("vehicle_sim: ROS 2 profile, namespace '{}' ({}, {}) on {} domain {}, {}, {} s",
                 vehicle_id_, topics_.odom, topics_.cmd_vel, options_.process.dds,
                 process::effective_domain(options_.process),
                 options_.process.lockstep ? "lock-step" : "real time", scenario_.duration);
    if (!options_.state_file.empty()) sim_.resume(options_.state_file);
    if (!wait_for_peers(options_, odom_, cmd_vel_)) return 1;
    const auto last =
        static_cast<std::uint64_t>(std::floor(scenario_.duration / scenario_.Ts + 1e-9));
    if (options_.process.lockstep) {
      run_lockstep(last);
    } else {
      run_real_time(last);
    }
    spdlog::info(
        "vehicle_sim: '{}' stopped at t = {:.3f} s (seq {}), {} odometry samples published, {} "
        "cmd_vel taken ({} rejected), {} holds",
        vehicle_id_, sim_.time(), sim_.seq(), published_, taken_, rejected_, holds_);
    return 0;
  }

 private:
  void run_lockstep(std::uint64_t last) {
    bool synchronise = true;
    bool first = true;
    while (!process::stop_requested() && sim_.seq() <= last) {
      const msg::NavState nav = sim_.nav_state(sim_.simulation_stamp());
      pacing_.before_write(odom_);
      write(nav);
      sim_.published(process::monotonic_seconds());
      // The very first sample waits as long as it takes, as natively.
      const std::optional<double> timeout =
          first ? std::nullopt : std::optional<double>(kReferenceTimeout);
      const std::optional<msg::ros2::Twist> answer =
          synchronise ? await_synchronised(nav, timeout) : await_one();
      if (process::stop_requested()) break;
      first = false;
      synchronise = !answer;
      if (!answer || !track(*answer, nav)) hold(nav);
      sim_.step(process::monotonic_seconds());
      save_state();
    }
  }

  // The latest cmd_vel once none has come for kQuiet, republishing `nav`
  // until the first; nothing if none came within `timeout` s.
  std::optional<msg::ros2::Twist> await_synchronised(const msg::NavState& nav,
                                                     std::optional<double> timeout) {
    const double start = process::monotonic_seconds();
    double written = start;
    double arrived = 0.0;
    std::optional<msg::ros2::Twist> latest;
    while (!process::stop_requested()) {
      wakeup_.wait(10ms);
      take();
      const double now = process::monotonic_seconds();
      if (!pending_.empty()) {
        latest = pending_.back();
        taken_ += pending_.size() - 1;  // the repeats' answers
        pending_.clear();
        arrived = now;
      }
      if (latest) {
        if (now - arrived >= kQuiet) return latest;
        continue;
      }
      if (timeout && now - start > *timeout) return std::nullopt;
      if (now - written >= kDiscoveryRepublish) {
        write(nav);  // not matched both ways yet, or no mission yet: ask again
        written = now;
      }
    }
    return std::nullopt;
  }

  // The one cmd_vel answering the sample just published.
  std::optional<msg::ros2::Twist> await_one() {
    const double start = process::monotonic_seconds();
    while (!process::stop_requested()) {
      take();
      if (!pending_.empty()) {
        const msg::ros2::Twist answer = pending_.front();
        pending_.pop_front();
        return answer;
      }
      if (process::monotonic_seconds() - start > kReferenceTimeout) return std::nullopt;
      wakeup_.wait(10ms);
    }
    return std::nullopt;
  }

  void run_real_time(std::uint64_t last) {
    auto next = std::chrono::steady_clock::now();
    const auto ts = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(scenario_.Ts));
    while (!process::stop_requested() && sim_.seq() <= last) {
      const msg::NavState nav = sim_.nav_state(process::wall_time());
      write(nav);
      next += ts;
      while (std::chrono::steady_clock::now() < next && !process::stop_requested()) {
        wakeup_.wait(next - std::chrono::steady_clock::now());
        track_pending(nav);
      }
      const double now = process::monotonic_seconds();
      if (last_cmd_vel_ && now - *last_cmd_vel_ > kStaleAfter) hold(nav);
      sim_.step(now);
      save_state();
    }
  }

  // Real time: each cmd_vel as it comes, from the latest sample.
  void track_pending(const msg::NavState& nav) {
    take();
    for (const msg::ros2::Twist& cmd_vel : pending_) {
      if (track(cmd_vel, nav)) last_cmd_vel_ = process::monotonic_seconds();
    }
    pending_.clear();
  }

  void take() {
    for (const msg::ros2::Twist& cmd_vel : cmd_vel_.take()) pending_.push_back(cmd_vel);
  }

  // Tracks one cmd_vel; false (counted, logged) if it is refused.
  bool track(const msg::ros2::Twist& cmd_vel, const msg::NavState& nav) {
    ++taken_;
    try {
      sim_.apply(tracker_.track(cmd_vel, nav), process::monotonic_seconds());
      return true;
    } catch (const InputError& error) {
      ++rejected_;
      spdlog::warn("vehicle_sim: cmd_vel rejected: {}", error.what());
      return false;
    }
  }

  void hold(const msg::NavState& nav) {
    if (holds_++ == 0 || holds_ % 100 == 0) {
      spdlog::warn("vehicle_sim: '{}': no usable cmd_vel for t = {:.3f} s: safe hold ({} so far)",
                   vehicle_id_, nav.stamp.seconds(), holds_);
    }
    sim_.apply(tracker_.hold(nav), process::monotonic_seconds());
  }

  void write(const msg::NavState& nav) {
    try {
      odom_.write(ros2::to_odometry(nav, options_.frame_id));
      ++published_;
    } catch (const std::exception& error) {
      spdlog::error("vehicle_sim: Odometry not published: {}", error.what());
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

  SimOptions options_;
  scenarios::Scenario scenario_;
  std::string vehicle_id_;
  ros2::VehicleTopics topics_;
  std::shared_ptr<dds::Participant> participant_;
  vehicle_service::VehicleSimulator sim_;
  vehicle_service::CmdVelTracker tracker_;
  dds::Writer<msg::ros2::Odometry> odom_;
  dds::Reader<msg::ros2::Twist> cmd_vel_;
  process::ReaderPacing pacing_{"vehicle_sim", options_.process.lockstep};
  process::Wakeup wakeup_;
  std::deque<msg::ros2::Twist> pending_;
  std::optional<double> last_cmd_vel_;
  std::uint64_t published_ = 0;
  std::uint64_t taken_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t holds_ = 0;
};

}  // namespace

int run_ros2_vehicle_sim(const SimOptions& options, const scenarios::Scenario& scenario) {
  Ros2VehicleSim sim(options, scenario);
  return sim.run();
}

}  // namespace mpcg::vehicle_app
