// The ROS 2 profile (docs/ros2.md): how a vehicle namespace becomes DDS
// topic names and a vehicle id, and the conversions between the ROS 2
// messages and the project's own, with the checks that refuse bad input
// naming the field. No middleware: the
// processes' ROS 2 adapters publish and take what these return.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/ros2_messages.hpp"

namespace mpcg::ros2 {

// ------------------------------------------------------------------- names

/// A ROS 2 namespace ("asv1", "/fleet/asv1/"): tokens of letters, digits
/// and '_', none starting with a digit, joined by single '/'. Returns it
/// without leading or trailing '/' ("fleet/asv1"), which is also the
/// vehicle's id (at most msg::kVehicleIdMax characters). Throws
/// InputError(field) otherwise.
std::string normalize_namespace(const std::string& ns, const std::string& field = "namespace");

/// The DDS topics of one vehicle's ROS 2 topics.
struct VehicleTopics {
  std::string odom;            ///< rt/NS/odom, nav_msgs/Odometry (in)
  std::string mission;         ///< rt/NS/mission, nav_msgs/Path (in)
  std::string cmd_vel;         ///< rt/NS/cmd_vel, geometry_msgs/Twist (out)
  std::string predicted_path;  ///< rt/NS/mpc/predicted_path, nav_msgs/Path (out)
  std::string cmd_wrench;      ///< rt/NS/cmd_wrench, geometry_msgs/Wrench (low-level out)
};
/// `ns` as normalize_namespace returns it.
VehicleTopics vehicle_topics(const std::string& ns);
/// rt/diagnostics, diagnostic_msgs/DiagnosticArray (out), shared by all.
inline constexpr const char* kDiagnosticsTopic = "rt/diagnostics";
/// The map frame poses are given in, unless --frame-id says otherwise.
inline constexpr const char* kDefaultMapFrame = "map";

// ------------------------------------------------------------------ time

msg::Time from_ros(const msg::ros2::Time& time);
/// Throws InputError(field) for a time outside ROS's int32 seconds.
msg::ros2::Time to_ros(const msg::Time& time, const std::string& field = "stamp");

// ------------------------------------------------------------ odometry in

/// Heading psi (rad, counter-clockwise from x) of a unit quaternion: its
/// rotation about z, whatever its roll and pitch.
double yaw_of(const msg::ros2::Quaternion& q);
/// The quaternion of a rotation by `yaw` about z.
msg::ros2::Quaternion quaternion_of_yaw(double yaw);

/// Turns Odometry into the NavState the guidance takes: x, y and yaw of the
/// pose, depth = -z, u = twist.linear.x, r = twist.angular.z, the header's
/// stamp; source kFilter, quality 1. Throws InputError naming the field in
/// Odometry's terms: a frame other than `map_frame`
/// ("Odometry.header.frame_id"), a non-finite number
/// ("Odometry.pose.pose.position.x"), a quaternion whose norm is not 1
/// within 1e-3 ("Odometry.pose.pose.orientation").
msg::NavState to_nav_state(const msg::ros2::Odometry& odometry, const std::string& vehicle_id,
                           std::uint64_t seq, const std::string& map_frame = kDefaultMapFrame);

/// The Odometry a simulated vehicle publishes for `nav` (the inverse of
/// to_nav_state; child frame "base_link").
msg::ros2::Odometry to_odometry(const msg::NavState& nav,
                                const std::string& map_frame = kDefaultMapFrame);

/// Odometry carries no sequence number: numbers the samples of one vehicle
/// by their stamps, so that a repeat keeps its number and a late sample gets
/// one behind the newest (which the guidance then drops as late). A stamp
/// more than kRestartAfter s older than the newest is a restarted source (a
/// simulator started afresh): the numbering starts again at 0, which the
/// guidance takes for a restart as it does a native NavState's seq going back.
class SampleNumbering {
 public:
  static constexpr double kRestartAfter = 1.0;  ///< s
  std::uint64_t number(const msg::Time& stamp);

 private:
  std::optional<msg::Time> newest_;
  std::uint64_t seq_ = 0;
};

// -------------------------------------------------------------- mission in

/// What a Path does not carry: the process's parameters.
struct MissionParameters {
  double surge_speed = 0.5;      ///< m/s
  double switch_distance = 0.0;  ///< m
  double turn_radius = 0.0;      ///< m
  msg::GuidanceLaw guidance_law = msg::GuidanceLaw::kMpc;
};

/// The waypoint mission of a Path: the poses' positions in order. Throws
/// InputError naming the field: a frame other than `map_frame`
/// ("Path.header.frame_id", or "Path.poses[3].header.frame_id" for a pose
/// in a frame of its own), fewer than 2 or more than msg::kMaxWaypoints
/// poses ("Path.poses"), a non-finite position ("Path.poses[3].pose.position.x").
/// The mission itself is then checked as a native one (checks::check).
msg::Mission to_mission(const msg::ros2::Path& path, const MissionParameters& parameters,
                        const std::string& vehicle_id, std::uint32_t mission_id,
                        const std::string& map_frame = kDefaultMapFrame);

/// The Path of a mission's waypoints (what `mpcg mission --ros2` publishes).
msg::ros2::Path to_path(const std::vector<msg::Point2>& waypoints, const msg::Time& stamp,
                        const std::string& map_frame = kDefaultMapFrame);

// ------------------------------------------------------------ outputs

/// cmd_vel: linear.x = u_ref, angular.z = r_ref, every other field 0.
msg::ros2::Twist to_cmd_vel(const msg::YawRateReference& reference);

/// The actuator command as a body-frame Wrench: force.x = surge force (N),
/// torque.z = yaw torque (N m), every other field 0.
msg::ros2::Wrench to_wrench(const msg::ActuatorCommand& command);

/// The yaw-rate reference a cmd_vel asks for, for the low-level controller:
/// the MPC's kind of reference (yaw rate, not heading), r_ref =
/// angular.z, u_ref = linear.x, stamped and numbered as the caller says.
/// Throws InputError for a non-finite field ("Twist.angular.z").
msg::YawRateReference to_reference(const msg::ros2::Twist& twist, const std::string& vehicle_id,
                                   const msg::Time& stamp, std::uint64_t seq);

/// The MPC's predicted positions over its horizon, from the pose the
/// reference answers: the horizon's yaw rates integrated at the surge
/// reference, with the water current (earth frame, m/s) the guidance
/// assumes. Empty horizon: a Path with the vehicle's position only.
msg::ros2::Path predicted_path(const msg::YawRateReference& reference, const msg::NavState& nav,
                               double current_x, double current_y,
                               const std::string& map_frame = kDefaultMapFrame);

}  // namespace mpcg::ros2
