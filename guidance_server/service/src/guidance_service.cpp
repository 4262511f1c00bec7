#include "mpcg/guidance_service/guidance_service.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "mpcg/common/input_error.hpp"
#include "mpcg/navigation/navigation_filter.hpp"
#include "vehicle_session.hpp"

namespace mpcg::guidance_service {

GuidanceService::GuidanceService(GuidanceServiceOptions options) : options_(std::move(options)) {
  mpc::validate(options_.mpc_defaults);
  require_positive("stale_after", options_.stale_after);
  navigation::validate(options_.position_gate, "position_gate.");
  if (options_.max_vehicles < 1) throw InputError("max-vehicles", "must be >= 1, got 0");
  require_non_negative("session-timeout", options_.session_timeout);
}

GuidanceService::~GuidanceService() = default;

namespace {

// A flood of bad messages (thousands of vehicle ids, each line different)
// gets this many lines a second, then a count of the ones left out.
constexpr int kLogLinesPerSecond = 5;
// Kinds of rejection (message and field) remembered for their own budget.
constexpr std::size_t kLogKinds = 64;

double log_clock() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

VehicleSession* GuidanceService::open_session(const std::string& vehicle_id,
                                              const std::string& what) {
  const auto found = sessions_.find(vehicle_id);
  if (found != sessions_.end()) return found->second.get();
  if (sessions_.size() >= options_.max_vehicles) {
    ++capacity_.refused;
    reject(vehicle_id, what,
           "new vehicle refused: " + std::to_string(options_.max_vehicles) +
               " vehicles served already (--max-vehicles; " + std::to_string(capacity_.refused) +
               " refused so far)");
    return nullptr;
  }
  auto& slot = sessions_[vehicle_id];
  slot = std::make_unique<VehicleSession>(vehicle_id, options_);
  return slot.get();
}

// A line a second per kind of rejection (a flood of one kind does not hide
// another, say an out-of-range GuidanceConfig among unknown vehicles'
// NavStates); kinds beyond the table share kLogLinesPerSecond.
bool GuidanceService::log_allowed(const std::string& kind) {
  const double now = log_clock();
  const auto known = log_kinds_.find(kind);
  if (known != log_kinds_.end() || log_kinds_.size() < kLogKinds) {
    if (known != log_kinds_.end() && now - known->second < 1.0) {
      ++log_suppressed_;
      return false;
    }
    log_kinds_[kind] = now;
    return true;
  }
  if (now - log_window_start_ >= 1.0) {
    log_window_start_ = now;
    log_lines_ = 0;
  }
  if (log_lines_ >= kLogLinesPerSecond) {
    ++log_suppressed_;
    return false;
  }
  ++log_lines_;
  return true;
}

void GuidanceService::reject(const std::string& vehicle_id, const std::string& what,
                             const std::string& reason) {
  const std::string text = what + " rejected: " + reason;
  ++total_.rejected;
  total_.last_problem = text;
  const auto found = sessions_.find(vehicle_id);
  if (found != sessions_.end()) {
    ++found->second->counters.rejected;
    found->second->counters.last_problem = text;
  }
  // A sender repeating the same bad message at 8 Hz gets one line, then one
  // per hundred repeats, not a flood.
  // Many different ones (a flood of vehicle ids) get a few lines a second.
  repeats_ = text == last_logged_ ? repeats_ + 1 : 0;
  last_logged_ = text;
  // The kind: the field named, or the reason up to its details (no vehicle
  // id in it: a flood of ids is one kind), and the message: every NavState
  // is one, a Mission or GuidanceConfig counts by its id (each one an
  // operator's action).
  const bool stream = what.rfind("NavState", 0) == 0;
  const std::string kind = (stream ? std::string("NavState") : what) + "|" +
                           reason.substr(0, std::min(reason.find_first_of(":('"), std::size_t{48}));
  if (repeats_ % 100 != 0 || !log_allowed(kind)) return;
  std::string suffix;
  if (repeats_) suffix += " (repeated " + std::to_string(repeats_) + " times)";
  if (log_suppressed_) {
    suffix += " (" + std::to_string(log_suppressed_) + " rejection lines left out before)";
    log_suppressed_ = 0;
  }
  spdlog::warn("guidance: vehicle '{}': {}{}", vehicle_id, text, suffix);
}

const VehicleSession* GuidanceService::find(const std::string& vehicle_id) const {
  const auto found = sessions_.find(vehicle_id);
  return found == sessions_.end() ? nullptr : found->second.get();
}

bool GuidanceService::on_mission(const msg::Mission& mission) {
  std::optional<path::Path> path;
  try {
    path = checks::mission_path(mission);
    const VehicleSession* known = find(mission.vehicle_id);
    const double current =
        known ? known->current_allowance() : std::abs(options_.mpc_defaults.nu_hat);
    path::require_flyable_turns("Mission.turn_radius", mission.turn_radius,
                                mission.surge_speed + current,
                                known ? known->r_max() : options_.mpc_defaults.r_max);
  } catch (const InputError& error) {
    reject(mission.vehicle_id, "Mission " + std::to_string(mission.mission_id), error.what());
    return false;
  }
  // A closed vehicle sending its mission again goes on from where it was;
  // its configuration comes back with it unless it sends one after.
  // (Without room the mission is refused below and the closed one kept.)
  if (!find(mission.vehicle_id) && sessions_.size() < options_.max_vehicles)
    restore_closed(mission.vehicle_id);
  VehicleSession* opened =
      open_session(mission.vehicle_id, "Mission " + std::to_string(mission.mission_id));
  if (!opened) return false;
  VehicleSession& vehicle = *opened;
  const auto known = resume_.find(mission.vehicle_id);
  if (known != resume_.end()) {
    if (!vehicle.has_mission() && known->second.mission_id == mission.mission_id) {
      vehicle.resume_at(known->second);
    }
    resume_.erase(known);  // only the first mission may be the one it was on
  }
  vehicle.set_mission(mission, std::move(*path));
  ++vehicle.counters.received;
  ++total_.received;
  return true;
}

bool GuidanceService::on_config(const msg::GuidanceConfig& config) {
  mpc::MpcSettings settings;
  std::optional<navigation::CurrentEstimatorSettings> estimator;
  try {
    // U arrives with the mission; any positive value validates the rest.
    settings = checks::to_mpc_settings(config, options_.mpc_defaults, options_.mpc_defaults.U);
    estimator = checks::to_estimator_settings(config);
    // A closed vehicle's mission comes back first: the turns are checked against it.
    if (!reopen(config.vehicle_id, "GuidanceConfig " + std::to_string(config.config_id))) {
      return false;
    }
    check_turns(config, settings, estimator.has_value());
  } catch (const InputError& error) {
    reject(config.vehicle_id, "GuidanceConfig " + std::to_string(config.config_id), error.what());
    return false;
  }
  cap_solve_budget(config, settings);
  VehicleSession* opened =
      open_session(config.vehicle_id, "GuidanceConfig " + std::to_string(config.config_id));
  if (!opened) return false;
  VehicleSession& vehicle = *opened;
  vehicle.set_config(config, settings, estimator);
  ++vehicle.counters.received;
  ++total_.received;
  return true;
}

// A new yaw-rate bound (or current allowance) must still fly the arcs of
// the mission the vehicle is on; the field named is the bound's.
void GuidanceService::check_turns(const msg::GuidanceConfig& config,
                                  const mpc::MpcSettings& settings, bool estimation) const {
  const VehicleSession* known = find(config.vehicle_id);
  if (!known || !known->mission()) return;
  const msg::Mission& mission = *known->mission();
  const std::optional<msg::CurrentEstimate>& estimate = known->current_estimate();
  double current = std::abs(settings.nu_hat);
  if (estimation) current = estimate ? std::hypot(estimate->nu_x, estimate->nu_y) : 0.0;
  path::require_flyable_turns("GuidanceConfig.r_max", mission.turn_radius,
                              mission.surge_speed + current, settings.r_max);
}

std::optional<msg::CurrentEstimate> GuidanceService::current_estimate(
    const std::string& vehicle_id) const {
  const VehicleSession* known = find(vehicle_id);
  return known ? known->current_estimate() : std::nullopt;
}

std::optional<msg::YawRateReference> GuidanceService::on_nav_state(const msg::NavState& nav,
                                                                   double now) {
  try {
    checks::check(nav, options_.nav_limits);
  } catch (const InputError& error) {
    reject(nav.vehicle_id, "NavState " + std::to_string(nav.seq), error.what());
    return std::nullopt;
  }
  if (!reopen(nav.vehicle_id, "NavState " + std::to_string(nav.seq))) return std::nullopt;
  const auto found = sessions_.find(nav.vehicle_id);
  if (found == sessions_.end() || !found->second->has_mission()) {
    reject(nav.vehicle_id, "NavState " + std::to_string(nav.seq),
           "unknown vehicle (no mission for '" + nav.vehicle_id + "')");
    return std::nullopt;
  }
  VehicleSession& vehicle = *found->second;
  if (vehicle.late(nav)) {
    // Overtaken on the way (delayed, reordered): answering it would steer
    // by where the vehicle was. Dropped, counted, logged now and then.
    ++vehicle.counters.late;
    ++vehicle.counters.rejected;
    ++total_.late;
    ++total_.rejected;
    if (total_.late == 1 || total_.late % 100 == 0) {
      spdlog::warn("guidance: vehicle '{}': NavState {} arrived late, dropped ({} so far)",
                   nav.vehicle_id, nav.seq, total_.late);
    }
    return std::nullopt;
  }
  if (const std::optional<std::string> why = vehicle.implausible(nav)) {
    reject(nav.vehicle_id, "NavState " + std::to_string(nav.seq), *why);
    return std::nullopt;
  }
  const Counters before = vehicle.counters;
  msg::YawRateReference ref = vehicle.answer(nav, now);
  ++vehicle.counters.received;
  ++total_.received;
  total_.published += vehicle.counters.published - before.published;
  total_.solver_failures += vehicle.counters.solver_failures - before.solver_failures;
  total_.clock_steps += vehicle.counters.clock_steps - before.clock_steps;
  if (vehicle.counters.last_problem != before.last_problem) {
    total_.last_problem = vehicle.counters.last_problem;
  }
  return ref;
}

std::vector<msg::YawRateReference> GuidanceService::stale_references(double now) {
  std::vector<msg::YawRateReference> out;
  for (auto& [id, vehicle] : sessions_) {
    const Counters before = vehicle->counters;
    if (auto ref = vehicle->stale_reference(now)) out.push_back(std::move(*ref));
    total_.deadline_misses += vehicle->counters.deadline_misses - before.deadline_misses;
    total_.published += vehicle->counters.published - before.published;
    if (vehicle->counters.last_problem != before.last_problem) {
      total_.last_problem = vehicle->counters.last_problem;
    }
  }
  return out;
}

std::vector<std::string> GuidanceService::close_idle_sessions(double now) {
  std::vector<std::string> closed;
  if (options_.session_timeout <= 0.0) return closed;
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    const double silence = it->second->silence(now);
    if (silence <= options_.session_timeout) {
      ++it;
      continue;
    }
    ++capacity_.expired;
    total_.last_problem = "session of '" + it->first + "' closed: no NavState for " +
                          std::to_string(options_.session_timeout) + " s";
    if (log_allowed("session closed")) {
      spdlog::warn("guidance: vehicle '{}': no NavState for {:.1f} s: session closed ({} so far)",
                   it->first, silence, capacity_.expired);
    }
    closed.push_back(it->first);
    keep_closed(it->first, *it->second);
    it = sessions_.erase(it);
  }
  return closed;
}

void GuidanceService::keep_closed(const std::string& vehicle_id, const VehicleSession& session) {
  const std::optional<VehicleProgress> progress = session.progress();
  if (!progress) return;  // nothing to go on with: no mission
  if (closed_.size() >= options_.max_vehicles && closed_.count(vehicle_id) == 0) {
    auto oldest = closed_.begin();
    for (auto it = closed_.begin(); it != closed_.end(); ++it) {
      if (it->second.order < oldest->second.order) oldest = it;
    }
    closed_.erase(oldest);
  }
  closed_[vehicle_id] =
      ClosedSession{*session.mission(), session.config(), *progress, ++closed_count_};
}

bool GuidanceService::reopen(const std::string& vehicle_id, const std::string& what) {
  const auto closed = closed_.find(vehicle_id);
  if (closed == closed_.end() || sessions_.count(vehicle_id) > 0) return true;
  const ClosedSession& kept = closed->second;
  if (sessions_.size() >= options_.max_vehicles) {
    open_session(vehicle_id, what);  // refused, counted, logged
    return false;
  }
  spdlog::info("guidance: vehicle '{}' is back: session reopened with mission {} on segment {}",
               vehicle_id, kept.mission.mission_id, kept.progress.segment);
  on_mission(*restore_closed(vehicle_id));
  return true;
}

std::optional<msg::Mission> GuidanceService::restore_closed(const std::string& vehicle_id) {
  auto node = closed_.extract(vehicle_id);
  if (!node) return std::nullopt;
  ClosedSession& kept = node.mapped();
  resume_[vehicle_id] = kept.progress;  // the next mission of this id goes on from there
  if (kept.config) on_config(*kept.config);
  return std::move(kept.mission);
}

// One vehicle's long solve is every other vehicle's delay: a configuration
// gets the server's budget at most.
void GuidanceService::cap_solve_budget(const msg::GuidanceConfig& config,
                                       mpc::MpcSettings& settings) {
  const double budget = options_.mpc_defaults.ipopt.max_solve_time;
  if (settings.ipopt.max_solve_time <= budget) return;
  if (log_allowed("solve budget capped")) {
    spdlog::warn(
        "guidance: vehicle '{}': GuidanceConfig {}: max_solve_time {} s capped at the server's "
        "budget {} s (--max-solve-time)",
        config.vehicle_id, config.config_id, settings.ipopt.max_solve_time, budget);
  }
  settings.ipopt.max_solve_time = budget;
}

std::optional<mpc::MpcSettings> GuidanceService::config_settings(
    const std::string& vehicle_id) const {
  const VehicleSession* known = find(vehicle_id);
  return known ? known->config_settings() : std::nullopt;
}

std::vector<std::string> GuidanceService::closed_vehicle_ids() const {
  std::vector<std::string> ids;
  for (const auto& entry : closed_) ids.push_back(entry.first);
  return ids;
}

CapacityCounters GuidanceService::capacity() const {
  CapacityCounters out = capacity_;
  out.sessions = sessions_.size();
  out.max_vehicles = options_.max_vehicles;
  return out;
}

Counters GuidanceService::vehicle_counters(const std::string& vehicle_id) const {
  const auto found = sessions_.find(vehicle_id);
  return found == sessions_.end() ? Counters{} : found->second->counters;
}

std::vector<std::string> GuidanceService::vehicle_ids() const {
  std::vector<std::string> ids;
  for (const auto& entry : sessions_) ids.push_back(entry.first);
  return ids;
}

std::vector<VehicleProgress> GuidanceService::progress() const {
  std::map<std::string, VehicleProgress> by_id;
  for (const auto& [id, closed] : closed_) by_id.emplace(id, closed.progress);
  for (const auto& [id, vehicle] : sessions_) {
    if (std::optional<VehicleProgress> p = vehicle->progress()) by_id.emplace(id, std::move(*p));
  }
  std::vector<VehicleProgress> out;
  for (auto& entry : by_id) out.push_back(std::move(entry.second));
  return out;
}

void GuidanceService::resume(const std::vector<VehicleProgress>& progress) {
  for (const VehicleProgress& p : progress) resume_[p.vehicle_id] = p;
}

bool GuidanceService::on_peer_reference(const msg::YawRateReference& ref) {
  if (ref.active_line < 0 || !std::isfinite(ref.d_int) || !std::isfinite(ref.stamp.seconds())) {
    return false;
  }
  VehicleProgress peer{ref.vehicle_id, ref.mission_id, static_cast<std::size_t>(ref.active_line),
                       ref.mission_complete};
  peer.stamp = ref.stamp.seconds();
  peer.d_int = ref.d_int;
  peer.from_peer = true;
  const auto estimate = peer_estimates_.find(ref.vehicle_id);
  if (estimate != peer_estimates_.end() && estimate->second.mission_id == ref.mission_id) {
    peer.current = current_progress(estimate->second);
  }
  const auto session = sessions_.find(ref.vehicle_id);
  if (session != sessions_.end()) return session->second->adopt(peer, ref.seq);
  if (closed_.count(ref.vehicle_id) > 0) return false;  // its own progress is kept
  const auto known = resume_.find(ref.vehicle_id);
  if (known == resume_.end()) {
    if (resume_.size() >= options_.max_vehicles) return false;
    resume_.emplace(ref.vehicle_id, peer);
    return true;
  }
  if (known->second.stamp >= peer.stamp) return false;
  known->second = peer;
  return true;
}

void GuidanceService::on_peer_estimate(const msg::CurrentEstimate& estimate) {
  const auto session = sessions_.find(estimate.vehicle_id);
  if (session != sessions_.end() && session->second->answered()) {
    peer_estimates_.erase(estimate.vehicle_id);
    return;
  }
  Eigen::Matrix2d covariance;
  covariance << estimate.sigma_x * estimate.sigma_x, estimate.cov_xy, estimate.cov_xy,
      estimate.sigma_y * estimate.sigma_y;
  if (!navigation::is_covariance(covariance) || !std::isfinite(estimate.nu_x) ||
      !std::isfinite(estimate.nu_y)) {
    return;
  }
  if (peer_estimates_.size() >= options_.max_vehicles &&
      peer_estimates_.count(estimate.vehicle_id) == 0) {
    return;
  }
  peer_estimates_[estimate.vehicle_id] = estimate;
}

bool GuidanceService::degraded() const {
  for (const auto& entry : sessions_) {
    if (entry.second->degraded()) return true;
  }
  return false;
}

bool GuidanceService::under_way(const std::string& vehicle_id) const {
  const VehicleSession* session = find(vehicle_id);
  return session != nullptr && session->has_mission() && session->answered();
}

}  // namespace mpcg::guidance_service
