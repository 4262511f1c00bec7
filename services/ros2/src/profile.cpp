#include "mpcg/ros2/profile.hpp"

#include <cctype>
#include <cmath>
#include <limits>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::ros2 {

namespace {

/// How far a quaternion's norm may be from 1: float32 round trips and
/// filters that renormalize now and then stay well inside it; a quaternion
/// filled in by hand (w = 0 everywhere) does not.
constexpr double kUnitQuaternionTolerance = 1e-3;

bool valid_token(const std::string& token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token.front()))) return false;
  for (const char c : token) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

void check_frame(const std::string& field, const std::string& frame, const std::string& map_frame) {
  if (frame != map_frame) {
    throw InputError(field, "is '" + frame + "'; poses must be in the map frame '" + map_frame +
                                "' (--frame-id)");
  }
}

}  // namespace

std::string normalize_namespace(const std::string& ns, const std::string& field) {
  std::size_t begin = 0;
  std::size_t end = ns.size();
  while (begin < end && ns[begin] == '/') ++begin;
  while (end > begin && ns[end - 1] == '/') --end;
  const std::string trimmed = ns.substr(begin, end - begin);
  if (trimmed.empty()) throw InputError(field, "must name a namespace, e.g. asv1");
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = trimmed.find('/', start);
    const std::string token = trimmed.substr(start, slash - start);
    if (!valid_token(token)) {
      throw InputError(field, "'" + ns +
                                  "' is not a ROS 2 namespace: tokens of letters, digits and '_', "
                                  "not starting with a digit, separated by '/'");
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  if (trimmed.size() > msg::kVehicleIdMax) {
    throw InputError(field, "'" + trimmed + "' is longer than " +
                                std::to_string(msg::kVehicleIdMax) +
                                " characters (it is the vehicle id)");
  }
  return trimmed;
}

VehicleTopics vehicle_topics(const std::string& ns) {
  const std::string prefix = "rt/" + ns + "/";
  return {prefix + "odom", prefix + "mission", prefix + "cmd_vel", prefix + "mpc/predicted_path",
          prefix + "cmd_wrench"};
}

msg::Time from_ros(const msg::ros2::Time& time) {
  return {time.sec, time.nanosec};
}

msg::ros2::Time to_ros(const msg::Time& time, const std::string& field) {
  if (time.sec < std::numeric_limits<std::int32_t>::min() ||
      time.sec > std::numeric_limits<std::int32_t>::max()) {
    throw InputError(field, "seconds " + std::to_string(time.sec) + " do not fit ROS's int32");
  }
  return {static_cast<std::int32_t>(time.sec), time.nanosec};
}

double yaw_of(const msg::ros2::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

msg::ros2::Quaternion quaternion_of_yaw(double yaw) {
  return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

msg::NavState to_nav_state(const msg::ros2::Odometry& odometry, const std::string& vehicle_id,
                           std::uint64_t seq, const std::string& map_frame) {
  check_frame("Odometry.header.frame_id", odometry.header.frame_id, map_frame);
  const msg::ros2::Pose& pose = odometry.pose.pose;
  const msg::ros2::Twist& twist = odometry.twist.twist;
  require_finite("Odometry.pose.pose.position.x", pose.position.x);
  require_finite("Odometry.pose.pose.position.y", pose.position.y);
  require_finite("Odometry.pose.pose.position.z", pose.position.z);
  const msg::ros2::Quaternion& q = pose.orientation;
  for (const double c : {q.x, q.y, q.z, q.w}) require_finite("Odometry.pose.pose.orientation", c);
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::abs(norm - 1.0) > kUnitQuaternionTolerance) {
    throw InputError("Odometry.pose.pose.orientation",
                     "is not a unit quaternion (norm " + std::to_string(norm) + ")");
  }
  require_finite("Odometry.twist.twist.linear.x", twist.linear.x);
  require_finite("Odometry.twist.twist.angular.z", twist.angular.z);
  msg::NavState nav;
  nav.vehicle_id = vehicle_id;
  nav.stamp = from_ros(odometry.header.stamp);
  nav.seq = seq;
  nav.x = pose.position.x;
  nav.y = pose.position.y;
  nav.psi = yaw_of(q);
  nav.u = twist.linear.x;
  nav.r = twist.angular.z;
  nav.depth = -pose.position.z;
  nav.source = msg::NavSource::kFilter;
  nav.quality = 1.0;
  return nav;
}

msg::ros2::Odometry to_odometry(const msg::NavState& nav, const std::string& map_frame) {
  msg::ros2::Odometry odometry;
  odometry.header.stamp = to_ros(nav.stamp, "NavState.stamp");
  odometry.header.frame_id = map_frame;
  odometry.child_frame_id = "base_link";
  odometry.pose.pose.position = {nav.x, nav.y, -nav.depth};
  odometry.pose.pose.orientation = quaternion_of_yaw(nav.psi);
  odometry.twist.twist.linear.x = nav.u;
  odometry.twist.twist.angular.z = nav.r;
  return odometry;
}

std::uint64_t SampleNumbering::number(const msg::Time& stamp) {
  if (!newest_) {
    newest_ = stamp;
    return seq_;
  }
  if (stamp == *newest_) return seq_;
  if (stamp.seconds() < newest_->seconds() - kRestartAfter) {
    newest_ = stamp;
    seq_ = 0;
    return seq_;
  }
  if (stamp.seconds() < newest_->seconds()) return seq_ == 0 ? 0 : seq_ - 1;
  newest_ = stamp;
  return ++seq_;
}

msg::Mission to_mission(const msg::ros2::Path& path, const MissionParameters& parameters,
                        const std::string& vehicle_id, std::uint32_t mission_id,
                        const std::string& map_frame) {
  check_frame("Path.header.frame_id", path.header.frame_id, map_frame);
  if (path.poses.size() < 2 || path.poses.size() > msg::kMaxWaypoints) {
    throw InputError("Path.poses", "has " + std::to_string(path.poses.size()) +
                                       " poses; a mission needs 2 to " +
                                       std::to_string(msg::kMaxWaypoints));
  }
  msg::Mission mission;
  mission.vehicle_id = vehicle_id;
  mission.mission_id = mission_id;
  mission.kind = msg::MissionKind::kWaypoints;
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const std::string field = "Path.poses[" + std::to_string(i) + "]";
    const msg::ros2::PoseStamped& pose = path.poses[i];
    if (!pose.header.frame_id.empty()) {
      check_frame(field + ".header.frame_id", pose.header.frame_id, map_frame);
    }
    require_finite(field + ".pose.position.x", pose.pose.position.x);
    require_finite(field + ".pose.position.y", pose.pose.position.y);
    mission.waypoints.push_back({pose.pose.position.x, pose.pose.position.y});
  }
  mission.surge_speed = parameters.surge_speed;
  mission.switch_distance = parameters.switch_distance;
  mission.turn_radius = parameters.turn_radius;
  mission.guidance_law = parameters.guidance_law;
  checks::check(mission);
  return mission;
}

msg::ros2::Path to_path(const std::vector<msg::Point2>& waypoints, const msg::Time& stamp,
                        const std::string& map_frame) {
  msg::ros2::Path path;
  path.header.stamp = to_ros(stamp);
  path.header.frame_id = map_frame;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    msg::ros2::PoseStamped pose;
    pose.header = path.header;
    pose.pose.position = {waypoints[i].x, waypoints[i].y, 0.0};
    // Facing the next waypoint (the last one the way it was reached), for rviz.
    const std::size_t from = i + 1 < waypoints.size() ? i : (i == 0 ? 0 : i - 1);
    const std::size_t to = from + 1 < waypoints.size() ? from + 1 : from;
    const double yaw =
        std::atan2(waypoints[to].y - waypoints[from].y, waypoints[to].x - waypoints[from].x);
    pose.pose.orientation = quaternion_of_yaw(yaw);
    path.poses.push_back(pose);
  }
  return path;
}

msg::ros2::Twist to_cmd_vel(const msg::YawRateReference& reference) {
  msg::ros2::Twist twist;
  twist.linear.x = reference.u_ref;
  twist.angular.z = reference.r_ref;
  return twist;
}

msg::ros2::Wrench to_wrench(const msg::ActuatorCommand& command) {
  msg::ros2::Wrench wrench;
  wrench.force.x = command.surge_force;
  wrench.torque.z = command.yaw_torque;
  return wrench;
}

msg::YawRateReference to_reference(const msg::ros2::Twist& twist, const std::string& vehicle_id,
                                   const msg::Time& stamp, std::uint64_t seq) {
  require_finite("Twist.linear.x", twist.linear.x);
  require_finite("Twist.angular.z", twist.angular.z);
  msg::YawRateReference ref;
  ref.vehicle_id = vehicle_id;
  ref.stamp = stamp;
  ref.seq = seq;
  ref.guidance_law = msg::GuidanceLaw::kMpc;
  ref.r_ref = twist.angular.z;
  ref.u_ref = twist.linear.x;
  ref.solver_status = msg::SolverStatus::kOk;
  return ref;
}

msg::ros2::Path predicted_path(const msg::YawRateReference& reference, const msg::NavState& nav,
                               double current_x, double current_y, const std::string& map_frame) {
  msg::ros2::Path path;
  path.header.stamp = to_ros(reference.stamp, "YawRateReference.stamp");
  path.header.frame_id = map_frame;
  const double stamp = reference.stamp.seconds();
  const double speed = reference.u_ref;
  double x = nav.x;
  double y = nav.y;
  double psi = nav.psi;
  double t = 0.0;
  auto add_pose = [&] {
    msg::ros2::PoseStamped pose;
    pose.header.stamp = to_ros(msg::Time::from_seconds(stamp + t), "YawRateReference.stamp");
    pose.header.frame_id = map_frame;
    pose.pose.position = {x, y, -nav.depth};
    pose.pose.orientation = quaternion_of_yaw(psi);
    path.poses.push_back(pose);
  };
  add_pose();
  const std::vector<msg::HorizonPoint>& horizon = reference.horizon;
  for (std::size_t i = 0; i + 1 < horizon.size(); ++i) {
    // The yaw rate of point i is held until point i + 1: along an arc.
    const double dt = horizon[i + 1].t - horizon[i].t;
    if (!(dt > 0.0)) continue;
    const double r = horizon[i].r;
    const double turned = psi + r * dt;
    if (std::abs(r) > 1e-9) {
      x += speed / r * (std::sin(turned) - std::sin(psi));
      y -= speed / r * (std::cos(turned) - std::cos(psi));
    } else {
      x += speed * dt * std::cos(psi);
      y += speed * dt * std::sin(psi);
    }
    x += current_x * dt;
    y += current_y * dt;
    psi = turned;
    t = horizon[i + 1].t;
    add_pose();
  }
  return path;
}

}  // namespace mpcg::ros2
