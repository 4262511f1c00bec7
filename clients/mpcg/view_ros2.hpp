// mpcg view --ros2: the ROS 2 profile's topics of each vehicle namespace
// (docs/ros2.md) turned into what the viewer's store takes from the native
// ones. No middleware here: view_command.cpp takes the samples and hands
// them over, so the conversions are tested without DDS.
//
// What the profile's messages do not carry is rebuilt as `mpcg record
// --ros2` does: a cmd_vel answers the newest odometry, the active leg and
// d, beta come from the same leg switching (path::PathFollower) over the
// vehicle's positions on the path of the scenario the guidance was given;
// the solver's figures and counters come from /diagnostics.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "mpcg/dds/ros2_messages.hpp"
#include "mpcg/path/path_follower.hpp"
#include "mpcg/ros2/profile.hpp"
#include "view_fleet.hpp"

namespace mpcg::cli::view {

/// What the guidance_server was given that a Path does not say.
struct Ros2ViewSettings {
  std::string frame_id = ros2::kDefaultMapFrame;
  double turn_radius = 0.0;                    ///< m, arcs between the Path's lines
  double switch_distance = 0.0;                ///< m
  double r_max = msg::GuidanceConfig{}.r_max;  ///< rad/s, the bound drawn
};

class Ros2Feed {
 public:
  Ros2Feed(Fleet& fleet, Ros2ViewSettings settings) : fleet_(fleet), settings_(settings) {}

  /// `ns` is the vehicle's normalized namespace (its id).
  void on_odometry(const std::string& ns, const msg::ros2::Odometry& odometry);
  void on_path(const std::string& ns, const msg::ros2::Path& path);
  void on_cmd_vel(const std::string& ns, const msg::ros2::Twist& cmd_vel);
  void on_predicted_path(const std::string& ns, const msg::ros2::Path& path);
  /// The guidance's per-vehicle entries ("guidance_server: NS").
  void on_diagnostics(const msg::ros2::DiagnosticArray& array);

  /// Samples refused (a bad frame, a non-finite number), with their reason.
  std::uint64_t refused() const { return refused_; }

 private:
  struct Vehicle {
    ros2::SampleNumbering numbering;
    std::optional<msg::NavState> nav;  ///< the newest odometry
    std::optional<path::PathFollower> follower;
    std::uint32_t missions = 0;
    // From the newest diagnostics entry.
    msg::SolverStatus solver_status = msg::SolverStatus::kIdle;
    double solve_time = 0.0;  ///< s
    int iterations = 0;
    bool complete = false;
  };

  Vehicle& vehicle(const std::string& ns);
  void refuse(const std::string& ns, const char* what, const std::exception& error);

  Fleet& fleet_;
  Ros2ViewSettings settings_;
  std::map<std::string, Vehicle> vehicles_;
  std::uint64_t refused_ = 0;
};

/// The SolverStatus a diagnostics "solver_status" value names
/// (msg::to_string's inverse); kIdle for anything else.
msg::SolverStatus solver_status_named(const std::string& name);

}  // namespace mpcg::cli::view
