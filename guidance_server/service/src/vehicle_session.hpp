// One vehicle's guidance state inside GuidanceService.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/guidance/guidance_law.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"
#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/navigation/position_gate.hpp"

namespace mpcg::guidance_service {

/// A CurrentEstimate's fields as progress (variances from the sigmas).
CurrentProgress current_progress(const msg::CurrentEstimate& estimate);

class VehicleSession {
 public:
  /// Samples (16 s at 8 Hz) a NavState may fall behind and count as late.
  static constexpr std::uint64_t kLateWindow = 128;

  VehicleSession(std::string vehicle_id, const GuidanceServiceOptions& options);

  /// Both return false when the message repeats what the session has.
  bool set_mission(const msg::Mission& mission, path::Path path);
  bool set_config(const msg::GuidanceConfig& config, const mpc::MpcSettings& settings,
                  const std::optional<navigation::CurrentEstimatorSettings>& estimator);

  bool has_mission() const { return mission_.has_value(); }
  /// The next set_mission (the first) goes on from `progress` (a previous
  /// server's state file) instead of the nearest line.
  void resume_at(const VehicleProgress& progress) { resume_at_ = progress; }
  /// Samples after a start on the nearest line during which another
  /// server's reference for the same sample on another segment replaces
  /// the guess (4 s at 8 Hz: under load, discovering the other server and
  /// hearing its reference can take more than a second).
  static constexpr std::size_t kGuessWindow = 32;

  /// Another server's progress on this vehicle (its reference of sample
  /// `seq`): taken while this session has answered no NavState, if it is on
  /// the session's mission and newer than what the session starts from; or
  /// within kGuessWindow answers of a nearest-line start, if it names
  /// another segment for a sample the session answered (or, within the
  /// window, for a newer one than the session's current segment). Otherwise the
  /// session computes its own. True if taken.
  bool adopt(const VehicleProgress& peer, std::uint64_t seq);
  /// Whether the session has answered a NavState.
  bool answered() const { return newest_seq_.has_value(); }
  /// Where the vehicle is in its mission; nothing without one.
  std::optional<VehicleProgress> progress() const;
  const std::optional<msg::Mission>& mission() const { return mission_; }
  const std::optional<msg::GuidanceConfig>& config() const { return config_; }
  /// The configuration's settings as checked (U set when guidance builds).
  const std::optional<mpc::MpcSettings>& config_settings() const { return config_settings_; }
  /// rad/s, the yaw-rate bound of the configuration in use.
  double r_max() const;
  /// m/s, the current the turn-radius check allows for (guidance_service.hpp).
  double current_allowance() const;
  /// The estimate after the last NavState answered, while estimation is on.
  const std::optional<msg::CurrentEstimate>& current_estimate() const { return estimate_; }
  /// Whether `nav` is older than a NavState answered already (overtaken on
  /// the way: delayed or reordered) by at most kLateWindow samples; further
  /// back, or any older seq once NavState has gone stale, means the source
  /// restarted.
  bool late(const msg::NavState& nav) const;
  /// Why `nav`'s position cannot be acted on (beyond the position gate's
  /// reach from the last accepted one), or nothing. Judges every new
  /// sample once, before answer(); a confirmed move restarts the guidance.
  std::optional<std::string> implausible(const msg::NavState& nav);
  /// The reference for a checked NavState of this vehicle (needs a mission).
  msg::YawRateReference answer(const msg::NavState& nav, double now);
  /// A safe reference if the NavState has gone stale at `now`.
  std::optional<msg::YawRateReference> stale_reference(double now);
  bool degraded() const { return stale_ || failing_; }
  /// s at `now` since the last NavState answered (none yet: since the
  /// first call).
  double silence(double now);

  Counters counters;

 private:
  /// Where the next guidance starts (see guidance_service.hpp).
  enum class Start { kNearest, kFirstLine, kCurrent };  // kCurrent: current_line_

  void build_guidance(path::Point position);
  msg::YawRateReference solve(const msg::NavState& nav);
  msg::YawRateReference safe_reference(const msg::NavState& nav, msg::SolverStatus status) const;
  void restart_guidance(Start start);
  /// Goes on from `progress` on the current mission (its segment, its law
  /// state), logged with where it came from.
  void start_from(const VehicleProgress& progress, const char* source);
  bool disagrees_with_guess(const VehicleProgress& peer, std::uint64_t seq);
  void record_estimate(const msg::NavState& nav);
  double sample_time() const;
  double guidance_time(const msg::NavState& nav);

  std::string vehicle_id_;
  const GuidanceServiceOptions& options_;
  std::optional<msg::Mission> mission_;
  std::optional<path::Path> path_;  // the mission's lines and arcs
  std::optional<msg::GuidanceConfig> config_;
  std::optional<mpc::MpcSettings> config_settings_;                // validated, U set at build
  std::optional<navigation::CurrentEstimatorSettings> estimator_;  // estimation on
  std::optional<msg::CurrentEstimate> estimate_;
  std::unique_ptr<guidance::GuidanceLaw> guidance_;
  std::size_t current_line_ = 0;  // the active segment of path_
  Start next_start_ = Start::kNearest;
  bool complete_ = false;
  std::optional<VehicleProgress> resume_at_;       // for the first mission
  std::optional<guidance::LawResume> law_resume_;  // from resume_at_, for the next build
  double start_stamp_ = 0.0;  // the stamp of the progress it starts from (0: none)
  // After a nearest-line start: the segment answered for each seq, for the
  // first kGuessWindow answers (adopt).
  bool guessing_ = false;
  std::map<std::uint64_t, std::size_t> guessed_answers_;
  // The law's state at the last answered NavState (VehicleProgress).
  double last_stamp_ = 0.0;
  double last_d_int_ = 0.0;

  // The NavState answered last: repeats get the same reference.
  std::optional<msg::NavState> last_nav_;
  msg::YawRateReference last_reference_;
  double last_nav_time_ = 0.0;
  std::optional<double> heard_at_;  // the last NavState answered, or the first silence()
  // The newest seq answered (not reset with the guidance: late samples stay late).
  std::optional<std::uint64_t> newest_seq_;
  // Guidance time: the stamps, with the clock's steps taken out (see guidance_time).
  bool has_time_ = false;
  double time_offset_ = 0.0;
  double last_time_ = 0.0;
  std::uint64_t last_time_seq_ = 0;
  bool stale_ = false;
  bool failing_ = false;
  navigation::PositionGate gate_;
  std::optional<msg::NavState> last_judged_;  // the sample the gate judged last
};

}  // namespace mpcg::guidance_service
