#include "view_ros2.hpp"

#include <spdlog/spdlog.h>

#include <cstdlib>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/ros2/diagnostics.hpp"

namespace mpcg::cli::view {

namespace {

std::uint64_t counter_value(const msg::ros2::DiagnosticStatus& status, const char* key) {
  const std::optional<std::string> text = ros2::value_of(status, key);
  return text ? std::strtoull(text->c_str(), nullptr, 10) : 0;
}

double number_value(const msg::ros2::DiagnosticStatus& status, const char* key) {
  const std::optional<std::string> text = ros2::value_of(status, key);
  return text ? std::strtod(text->c_str(), nullptr) : 0.0;
}

// The vehicle id of a guidance_server's per-vehicle entry; empty for the
// process's own entry and for any other node's.
std::string vehicle_of(const msg::ros2::DiagnosticStatus& status) {
  if (status.hardware_id.empty()) return {};
  return status.name == ros2::vehicle_diagnostic_name(status.hardware_id) ? status.hardware_id
                                                                          : std::string();
}

Polyline positions_of(const msg::ros2::Path& path) {
  Polyline out;
  out.reserve(path.poses.size());
  for (const msg::ros2::PoseStamped& pose : path.poses) {
    out.push_back({pose.pose.position.x, pose.pose.position.y});
  }
  return out;
}

}  // namespace

msg::SolverStatus solver_status_named(const std::string& name) {
  using S = msg::SolverStatus;
  for (S s : {S::kOk, S::kAcceptable, S::kFallbackShifted, S::kFallbackSaturated, S::kNotUsed,
              S::kStaleNav, S::kIdle, S::kFailed}) {
    if (name == msg::to_string(s)) return s;
  }
  return S::kIdle;
}

void Ros2Feed::refuse(const std::string& ns, const char* what, const std::exception& error) {
  ++refused_;
  spdlog::warn("mpcg view: {} of {} refused: {}", what, ns, error.what());
}

Ros2Feed::Vehicle& Ros2Feed::vehicle(const std::string& ns) {
  auto [it, added] = vehicles_.try_emplace(ns);
  if (added) {
    msg::GuidanceConfig config;  // r_max: what the scenario gave the guidance
    config.vehicle_id = ns;
    config.r_max = settings_.r_max;
    fleet_.on_config(config);
  }
  return it->second;
}

void Ros2Feed::on_odometry(const std::string& ns, const msg::ros2::Odometry& odometry) {
  Vehicle& v = vehicle(ns);
  try {
    msg::NavState nav = ros2::to_nav_state(odometry, ns, 0, settings_.frame_id);
    nav.seq = v.numbering.number(nav.stamp);
    v.nav = nav;
    fleet_.on_nav(nav);
  } catch (const InputError& error) {
    refuse(ns, "odometry", error);
  }
}

void Ros2Feed::on_path(const std::string& ns, const msg::ros2::Path& path) {
  Vehicle& v = vehicle(ns);
  ros2::MissionParameters parameters;
  parameters.turn_radius = settings_.turn_radius;
  parameters.switch_distance = settings_.switch_distance;
  try {
    const msg::Mission mission =
        ros2::to_mission(path, parameters, ns, ++v.missions, settings_.frame_id);
    v.follower.emplace(checks::mission_path(mission), mission.switch_distance);
    fleet_.on_mission(mission);
  } catch (const InputError& error) {
    refuse(ns, "mission Path", error);
  }
}

// The reference a cmd_vel is: the answer to the newest odometry, on the
// leg the same switching puts that position on.
void Ros2Feed::on_cmd_vel(const std::string& ns, const msg::ros2::Twist& cmd_vel) {
  Vehicle& v = vehicle(ns);
  if (!v.nav) return;  // nothing to draw it at yet
  msg::YawRateReference ref;
  try {
    ref = ros2::to_reference(cmd_vel, ns, v.nav->stamp, v.nav->seq);
  } catch (const InputError& error) {
    refuse(ns, "cmd_vel", error);
    return;
  }
  if (v.follower) {
    v.follower->update({v.nav->x, v.nav->y});
    const path::LineFrame frame =
        v.follower->active_segment().frame({v.nav->x, v.nav->y}, v.nav->psi);
    ref.active_line = static_cast<std::int32_t>(v.follower->active_index());
    ref.d = frame.d;
    ref.beta = frame.beta;
    ref.mission_id = v.missions;
  }
  ref.mission_complete = v.complete;
  ref.solver_status = v.solver_status;
  ref.solve_time = v.solve_time;
  ref.iterations = v.iterations;
  fleet_.on_reference(ref);
}

void Ros2Feed::on_predicted_path(const std::string& ns, const msg::ros2::Path& path) {
  fleet_.on_prediction(ns, positions_of(path));
}

void Ros2Feed::on_diagnostics(const msg::ros2::DiagnosticArray& array) {
  for (const msg::ros2::DiagnosticStatus& status : array.status) {
    const std::string ns = vehicle_of(status);
    if (ns.empty()) continue;
    Vehicle& v = vehicle(ns);
    v.solver_status = solver_status_named(ros2::value_of(status, "solver_status").value_or(""));
    v.solve_time = number_value(status, "solve_time_ms") * 1e-3;
    v.iterations = static_cast<int>(counter_value(status, "iterations"));
    v.complete = ros2::value_of(status, "mission_complete").value_or("") == "true";
    msg::Status counters;
    counters.vehicle_id = ns;
    counters.process = ros2::kGuidanceDiagnosticName;
    counters.deadline_misses = counter_value(status, "deadline_misses");
    counters.rejected_messages = counter_value(status, "rejected_messages");
    counters.solver_failures = counter_value(status, "solver_failures");
    counters.text = status.message;
    fleet_.on_status(counters);
    if (ros2::value_of(status, "current_x")) {
      msg::CurrentEstimate estimate;
      estimate.vehicle_id = ns;
      estimate.nu_x = number_value(status, "current_x");
      estimate.nu_y = number_value(status, "current_y");
      estimate.sigma_x = number_value(status, "current_sigma_x");
      estimate.sigma_y = number_value(status, "current_sigma_y");
      estimate.valid = ros2::value_of(status, "current_valid").value_or("") == "true";
      fleet_.on_estimate(estimate);
    }
  }
}

}  // namespace mpcg::cli::view
