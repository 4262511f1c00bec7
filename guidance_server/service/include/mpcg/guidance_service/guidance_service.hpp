// The guidance service of a fleet: missions, configurations and navigation
// in, yaw-rate references out, one session per vehicle id. No middleware:
// the guidance_server process feeds it from DDS and publishes what it
// returns; the unit tests feed it directly.
//
// Bad input (a NaN or out-of-range field, a mission with fewer than two
// distinct waypoints, a configuration mpc::validate refuses, a NavState of a
// vehicle without a mission) is rejected with a logged reason and counted;
// the session keeps its previous mission, configuration and solver state.
//
// Turn radius (Mission.turn_radius, tangent arcs between the lines): refused
// when negative or not finite, when a leg is too short for its arcs, and
// when the yaw-rate bound cannot fly it, R < (U + c) / r_max. The server
// does not know the current c: it takes the magnitude of the vehicle's
// latest current estimate when its configuration has current_estimation
// (0 before the first estimate), else |nu_hat| of its configuration. A
// GuidanceConfig whose r_max (or nu_hat) would make the mission's arcs
// unflyable is refused naming GuidanceConfig.r_max. Estimator settings out
// of range are refused naming them (GuidanceConfig.current_estimator.gate).
//
// Where a session starts following its mission (documented in
// docs/integration.md):
// - the first mission this service sees for a vehicle, when resume() named
//   the vehicle with that mission id (a restarted server's --state-file),
//   or another server's reference did (on_peer_reference, the newer of the
//   two): the segment it was on, or idle if it was complete;
// - else the first mission this service sees for a vehicle: the line
//   nearest to the vehicle's first position (resume_from_position), so a
//   restarted server without a state file picks the mission up where the
//   vehicle is, and a fresh mission with the vehicle at its start begins at
//   line 0;
// - a later, different mission for the same vehicle: line 0;
// - a new configuration, or NavState coming back after going stale: the
//   current line, and the lines after it if the vehicle went past its end
//   meanwhile (the leg-switching rule; the solver and d_int restart;
//   progress is never lost, and a vehicle blown towards a later leg of a
//   lawnmower does not skip to it).
//
// A NavState whose position is further from the last accepted one than the
// vehicle can have moved since (GuidanceServiceOptions::position_gate: the
// time from the stamps, at most 4 Ts per seq so a stepped clock does not
// widen it) is refused, logged and counted (Counters::rejected); a vehicle
// that keeps being reported at the new place (8 consecutive consistent
// samples) has really moved: guidance restarts on its current line there.
// A mission is complete only when the vehicle passes its end by plausible
// moves.
//
// Capacity (docs/reliability.md, "Capacity"): at most max_vehicles
// sessions. A Mission or GuidanceConfig that would open one more is refused
// (counted in rejected and CapacityCounters::refused, logged at most a few
// lines a second), so a flood of vehicle ids costs a map lookup per message
// and never memory. close_idle_sessions() closes a session that answered no
// NavState for session_timeout (a vehicle that never sent one: from the
// first pass after its session opened): no more stale references for it,
// its solver freed, its room given to another vehicle. The closed session's
// mission, configuration and active segment are kept (for max_vehicles
// closed vehicles at most, the longest closed forgotten first): a vehicle
// that comes back (its NavState, or a GuidanceConfig) gets its session
// again, on the leg it was on, without sending its mission again. A session
// holds one mission (at most msg::kMaxWaypoints waypoints), one
// configuration and one solver, so memory is bounded per vehicle.
//
// Solve budget: a GuidanceConfig may ask for less wall time per solve than
// mpc_defaults.ipopt.max_solve_time (the server's budget, guidance_server
// --max-solve-time), never more: the server solves its vehicles one after
// another, so one vehicle's budget is every other's delay. A larger one is
// capped at the server's and logged.
//
// NavState that arrives overtaken by a newer one (delayed, reordered; at
// most VehicleSession::kLateWindow samples back) is dropped and counted
// (Counters::late, rejected); further back means the source restarted. A
// stepped source clock is not integrated as time that passed (guidance_time
// in vehicle_session.cpp; Counters::clock_steps).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/dds/messages.hpp"
#include "mpcg/guidance_service/progress.hpp"
#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/navigation/position_gate.hpp"
#include "mpcg/service/counters.hpp"

namespace mpcg::guidance_service {

using service::Counters;

struct GuidanceServiceOptions {
  /// MPC parameters of vehicles without a GuidanceConfig (U comes from the
  /// mission). Real time: the 0.1 s solve budget; lock-step runs pass
  /// mpc::simulated_time_settings() so they match `mpcg simulate`.
  mpc::MpcSettings mpc_defaults;
  /// The current estimator of vehicles without a GuidanceConfig; none: no
  /// estimation (a GuidanceConfig says for itself).
  std::optional<navigation::CurrentEstimatorSettings> estimator_defaults;
  /// s on the caller's clock without a NavState before a vehicle's
  /// navigation counts as stale (system.md: a few Ts).
  double stale_after = 0.5;
  /// On in both modes; `now` is wall time (lock-step vehicles republish an
  /// unanswered NavState every few ms, and a repeat counts as a sign of life).
  bool detect_stale = true;
  checks::NavLimits nav_limits;
  /// NavState positions further than the vehicle can have moved are
  /// refused (navigation::PositionGate), so one cannot switch legs or
  /// complete the mission; a move confirmed by consecutive samples is taken.
  navigation::PositionGateSettings position_gate;
  /// Sessions at most (the stated fleet, guidance_server --max-vehicles).
  std::size_t max_vehicles = 128;
  /// s on the caller's clock without an answered NavState before
  /// close_idle_sessions() closes a session; 0: never.
  double session_timeout = 60.0;
};

/// What capacity did: the sessions open, the new vehicles refused, the
/// sessions closed for silence (guidance_server logs them; `rejected` of
/// Counters includes `refused`).
struct CapacityCounters {
  std::size_t sessions = 0;
  std::size_t max_vehicles = 0;
  std::uint64_t refused = 0;  ///< Missions and GuidanceConfigs of vehicles beyond capacity
  std::uint64_t expired = 0;  ///< sessions closed by close_idle_sessions
};

class VehicleSession;

class GuidanceService {
 public:
  explicit GuidanceService(GuidanceServiceOptions options = {});
  ~GuidanceService();
  GuidanceService(const GuidanceService&) = delete;
  GuidanceService& operator=(const GuidanceService&) = delete;

  /// A new or repeated mission; false if rejected (previous one kept).
  bool on_mission(const msg::Mission& mission);
  /// A new or repeated configuration; false if rejected (previous one kept).
  bool on_config(const msg::GuidanceConfig& config);

  /// The reference answering `nav` (same vehicle_id, seq and stamp), or
  /// nothing if `nav` was rejected. `now` is the caller's monotonic clock in
  /// s (for staleness). A repeat of the NavState just answered (same seq and
  /// stamp: lock-step republishing) gets the same reference again without a
  /// new solve, so a repeat never changes the trajectory.
  std::optional<msg::YawRateReference> on_nav_state(const msg::NavState& nav, double now);

  /// A message the adapter refuses before it reaches the service (e.g. a
  /// NavState for another vehicle in `vehicle_id`'s DDS partition):
  /// counted and logged as the service's own rejections are, for
  /// `vehicle_id` ("NAME rejected: REASON").
  void refuse(const std::string& vehicle_id, const std::string& what, const std::string& reason) {
    reject(vehicle_id, what, reason);
  }

  /// The current estimate of `vehicle_id` after its last answered NavState,
  /// while its configuration has current_estimation (the CurrentEstimate topic).
  std::optional<msg::CurrentEstimate> current_estimate(const std::string& vehicle_id) const;

  /// Safe references (r_ref = 0, kStaleNav) for every vehicle whose
  /// NavState is older than stale_after at `now`; call it once per Ts.
  std::vector<msg::YawRateReference> stale_references(double now);

  /// Closes the sessions silent for session_timeout at `now` and returns
  /// their ids (the adapter unregisters their instances); call it once per
  /// Ts. O(sessions).
  std::vector<std::string> close_idle_sessions(double now);
  CapacityCounters capacity() const;

  /// Totals over every vehicle and the messages no vehicle could be named for.
  const Counters& counters() const { return total_; }
  /// The MPC settings of a vehicle's GuidanceConfig as the session uses
  /// them (the solve budget capped); nothing without one.
  std::optional<mpc::MpcSettings> config_settings(const std::string& vehicle_id) const;
  /// Ids of the closed sessions kept for their vehicle's return.
  std::vector<std::string> closed_vehicle_ids() const;
  /// One vehicle's counters (zeros for an unknown id).
  Counters vehicle_counters(const std::string& vehicle_id) const;
  std::vector<std::string> vehicle_ids() const;

  /// Every vehicle's mission, active segment and completion, the closed
  /// sessions' too (for --state-file).
  std::vector<VehicleProgress> progress() const;
  /// What a previous server had (its state file): a vehicle's first mission
  /// with the mission id named goes on from that segment.
  void resume(const std::vector<VehicleProgress>& progress);
  /// Another guidance_server's reference (a standby's, or the primary's
  /// when this server is a late standby; the topic is transient-local, so
  /// a server that starts late hears each vehicle's last one at once). Its
  /// mission id, active segment, completion and d_int are where this
  /// server's session starts, in place of the nearest line or an older
  /// state file, until the session has answered a NavState. A session that
  /// had only the nearest line to go by also takes it in its first
  /// answers (VehicleSession::kGuessWindow) if it names another segment for
  /// a sample the session answered: the reference came after the vehicle's
  /// first NavState. Otherwise the session computes its own, as a standby
  /// computes the same from the same inputs. True if taken. Ours (the same
  /// participant hears them) agree with what we answered, so they are
  /// never taken.
  bool on_peer_reference(const msg::YawRateReference& ref);
  /// Another server's current estimate: the estimator's prior in the
  /// progress on_peer_reference takes on the same mission.
  void on_peer_estimate(const msg::CurrentEstimate& estimate);

  /// Whether any vehicle is on a fallback right now (stale nav, failed solve).
  bool degraded() const;
  /// Whether `vehicle_id` has an open session with a mission that has
  /// answered a NavState: a vehicle under way (NavBacklog answers it first).
  bool under_way(const std::string& vehicle_id) const;

 private:
  /// The vehicle's session, opened if there is room; nullptr (refused,
  /// counted, logged) if not.
  VehicleSession* open_session(const std::string& vehicle_id, const std::string& what);
  const VehicleSession* find(const std::string& vehicle_id) const;
  void check_turns(const msg::GuidanceConfig& config, const mpc::MpcSettings& settings,
                   bool estimation) const;
  void reject(const std::string& vehicle_id, const std::string& what, const std::string& reason);
  /// A closed session's vehicle is back (`what` arrived): its session
  /// again, with its configuration and mission, on the segment it was on.
  /// False only if it was closed and there is no room (refused, counted).
  bool reopen(const std::string& vehicle_id, const std::string& what);
  void keep_closed(const std::string& vehicle_id, const VehicleSession& session);
  /// Takes a closed session out of the table: its segment to resume from
  /// and its configuration applied again; its mission returned (nothing if
  /// it was not closed).
  std::optional<msg::Mission> restore_closed(const std::string& vehicle_id);
  void cap_solve_budget(const msg::GuidanceConfig& config, mpc::MpcSettings& settings);

  GuidanceServiceOptions options_;
  std::map<std::string, std::unique_ptr<VehicleSession>> sessions_;
  std::map<std::string, VehicleProgress> resume_;  // by vehicle id, until its first mission
  // Other servers' latest estimate, by vehicle id (at most max_vehicles).
  std::map<std::string, msg::CurrentEstimate> peer_estimates_;
  // A closed session: what its vehicle's return needs.
  struct ClosedSession {
    msg::Mission mission;
    std::optional<msg::GuidanceConfig> config;
    VehicleProgress progress;
    std::uint64_t order = 0;  // when it closed; the smallest is forgotten first
  };
  std::map<std::string, ClosedSession> closed_;
  std::uint64_t closed_count_ = 0;
  Counters total_;
  std::string last_logged_;
  std::uint64_t repeats_ = 0;
  CapacityCounters capacity_;
  // Log lines of rejections: when each kind was last logged, the lines of
  // kinds beyond the table in the current second, and those left out.
  std::map<std::string, double> log_kinds_;
  double log_window_start_ = -1.0;
  int log_lines_ = 0;
  std::uint64_t log_suppressed_ = 0;

  bool log_allowed(const std::string& kind);
};

}  // namespace mpcg::guidance_service
