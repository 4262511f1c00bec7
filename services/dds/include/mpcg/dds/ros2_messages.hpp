// Plain C++ mirrors of the ROS 2 messages of idl/ros2.idl (the ROS 2
// profile, docs/ros2.md), field for field as rosidl defines them.
//
// As in ROS, strings and sequences are unbounded on the wire; the limits
// below are what mpcg accepts (Writer<T>::write() refuses more, readers drop
// and count a sample that has more), so that no peer can make a process
// hold an arbitrarily large message. Frames and units are ROS's (REP 103):
// metres, radians, x east, y north, yaw counter-clockwise from x.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mpcg/dds/messages.hpp"

namespace mpcg::msg::ros2 {

/// Characters of any string (frame ids, diagnostic names and values).
inline constexpr std::size_t kMaxStringLength = 256;
/// Poses of a nav_msgs/Path: a mission has at most kMaxWaypoints of them,
/// but a longer Path is refused by the mission check (naming Path.poses)
/// rather than dropped unseen, up to this many.
inline constexpr std::size_t kMaxPathPoses = 4096;
/// Entries of a DiagnosticArray, and key/values of one DiagnosticStatus.
inline constexpr std::size_t kMaxDiagnosticStatuses = 1024;
inline constexpr std::size_t kMaxDiagnosticValues = 64;

/// builtin_interfaces/msg/Time.
struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;  ///< 0..999999999
};
// clang-format off
#define MPCG_ROS2_TIME_FIELDS(X) X(sec) X(nanosec)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Time, MPCG_ROS2_TIME_FIELDS);

/// std_msgs/msg/Header.
struct Header {
  Time stamp;
  std::string frame_id;
};
// clang-format off
#define MPCG_ROS2_HEADER_FIELDS(X) X(stamp) X(frame_id)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Header, MPCG_ROS2_HEADER_FIELDS);

/// geometry_msgs/msg/Point.
struct Point {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};
// clang-format off
#define MPCG_ROS2_POINT_FIELDS(X) X(x) X(y) X(z)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Point, MPCG_ROS2_POINT_FIELDS);

/// geometry_msgs/msg/Quaternion (the identity by default, as in ROS).
struct Quaternion {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};
// clang-format off
#define MPCG_ROS2_QUATERNION_FIELDS(X) X(x) X(y) X(z) X(w)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Quaternion, MPCG_ROS2_QUATERNION_FIELDS);

/// geometry_msgs/msg/Pose.
struct Pose {
  Point position;
  Quaternion orientation;
};
// clang-format off
#define MPCG_ROS2_POSE_FIELDS(X) X(position) X(orientation)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Pose, MPCG_ROS2_POSE_FIELDS);

/// geometry_msgs/msg/PoseStamped.
struct PoseStamped {
  Header header;
  Pose pose;
};
// clang-format off
#define MPCG_ROS2_POSE_STAMPED_FIELDS(X) X(header) X(pose)
// clang-format on
MPCG_MSG_CHECK_FIELDS(PoseStamped, MPCG_ROS2_POSE_STAMPED_FIELDS);

/// Row-major 6x6 covariance (x, y, z, rotation about x, y, z).
using Covariance = std::array<double, 36>;

/// geometry_msgs/msg/PoseWithCovariance.
struct PoseWithCovariance {
  Pose pose;
  Covariance covariance{};
};
// clang-format off
#define MPCG_ROS2_POSE_WITH_COVARIANCE_FIELDS(X) X(pose) X(covariance)
// clang-format on
MPCG_MSG_CHECK_FIELDS(PoseWithCovariance, MPCG_ROS2_POSE_WITH_COVARIANCE_FIELDS);

/// geometry_msgs/msg/Vector3.
struct Vector3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};
// clang-format off
#define MPCG_ROS2_VECTOR3_FIELDS(X) X(x) X(y) X(z)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Vector3, MPCG_ROS2_VECTOR3_FIELDS);

/// geometry_msgs/msg/Twist: the cmd_vel of the ROS 2 profile.
struct Twist {
  Vector3 linear;   ///< m/s; linear.x surge
  Vector3 angular;  ///< rad/s; angular.z yaw rate
};
// clang-format off
#define MPCG_ROS2_TWIST_FIELDS(X) X(linear) X(angular)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Twist, MPCG_ROS2_TWIST_FIELDS);

/// geometry_msgs/msg/Wrench: the actuator command of low_level_controller --ros2.
struct Wrench {
  Vector3 force;   ///< N, body frame; force.x surge
  Vector3 torque;  ///< N m, body frame; torque.z yaw
};
// clang-format off
#define MPCG_ROS2_WRENCH_FIELDS(X) X(force) X(torque)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Wrench, MPCG_ROS2_WRENCH_FIELDS);

/// geometry_msgs/msg/TwistWithCovariance.
struct TwistWithCovariance {
  Twist twist;
  Covariance covariance{};
};
// clang-format off
#define MPCG_ROS2_TWIST_WITH_COVARIANCE_FIELDS(X) X(twist) X(covariance)
// clang-format on
MPCG_MSG_CHECK_FIELDS(TwistWithCovariance, MPCG_ROS2_TWIST_WITH_COVARIANCE_FIELDS);

/// nav_msgs/msg/Odometry: pose in header.frame_id, twist in child_frame_id.
struct Odometry {
  Header header;
  std::string child_frame_id;
  PoseWithCovariance pose;
  TwistWithCovariance twist;
};
// clang-format off
#define MPCG_ROS2_ODOMETRY_FIELDS(X) X(header) X(child_frame_id) X(pose) X(twist)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Odometry, MPCG_ROS2_ODOMETRY_FIELDS);

/// nav_msgs/msg/Path.
struct Path {
  Header header;
  std::vector<PoseStamped> poses;  ///< at most kMaxPathPoses
};
// clang-format off
#define MPCG_ROS2_PATH_FIELDS(X) X(header) X(poses)
// clang-format on
MPCG_MSG_CHECK_FIELDS(Path, MPCG_ROS2_PATH_FIELDS);

/// diagnostic_msgs/msg/KeyValue.
struct KeyValue {
  std::string key;
  std::string value;
};
// clang-format off
#define MPCG_ROS2_KEY_VALUE_FIELDS(X) X(key) X(value)
// clang-format on
MPCG_MSG_CHECK_FIELDS(KeyValue, MPCG_ROS2_KEY_VALUE_FIELDS);

/// diagnostic_msgs/msg/DiagnosticStatus levels.
enum class DiagnosticLevel : std::uint8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };

/// diagnostic_msgs/msg/DiagnosticStatus (level is a ROS byte: DiagnosticLevel).
struct DiagnosticStatus {
  std::uint8_t level = 0;
  std::string name;
  std::string message;
  std::string hardware_id;
  std::vector<KeyValue> values;  ///< at most kMaxDiagnosticValues
};
// clang-format off
#define MPCG_ROS2_DIAGNOSTIC_STATUS_FIELDS(X) X(level) X(name) X(message) X(hardware_id) \
  X(values)
// clang-format on
MPCG_MSG_CHECK_FIELDS(DiagnosticStatus, MPCG_ROS2_DIAGNOSTIC_STATUS_FIELDS);

/// diagnostic_msgs/msg/DiagnosticArray.
struct DiagnosticArray {
  Header header;
  std::vector<DiagnosticStatus> status;  ///< at most kMaxDiagnosticStatuses
};
// clang-format off
#define MPCG_ROS2_DIAGNOSTIC_ARRAY_FIELDS(X) X(header) X(status)
// clang-format on
MPCG_MSG_CHECK_FIELDS(DiagnosticArray, MPCG_ROS2_DIAGNOSTIC_ARRAY_FIELDS);

#define MPCG_ROS2_DECLARE_EQUALITY(Struct)                   \
  bool operator==(const Struct& a, const Struct& b);         \
  inline bool operator!=(const Struct& a, const Struct& b) { \
    return !(a == b);                                        \
  }
MPCG_ROS2_DECLARE_EQUALITY(Time)
MPCG_ROS2_DECLARE_EQUALITY(Header)
MPCG_ROS2_DECLARE_EQUALITY(Point)
MPCG_ROS2_DECLARE_EQUALITY(Quaternion)
MPCG_ROS2_DECLARE_EQUALITY(Pose)
MPCG_ROS2_DECLARE_EQUALITY(PoseStamped)
MPCG_ROS2_DECLARE_EQUALITY(PoseWithCovariance)
MPCG_ROS2_DECLARE_EQUALITY(Vector3)
MPCG_ROS2_DECLARE_EQUALITY(Twist)
MPCG_ROS2_DECLARE_EQUALITY(Wrench)
MPCG_ROS2_DECLARE_EQUALITY(TwistWithCovariance)
MPCG_ROS2_DECLARE_EQUALITY(Odometry)
MPCG_ROS2_DECLARE_EQUALITY(Path)
MPCG_ROS2_DECLARE_EQUALITY(KeyValue)
MPCG_ROS2_DECLARE_EQUALITY(DiagnosticStatus)
MPCG_ROS2_DECLARE_EQUALITY(DiagnosticArray)
#undef MPCG_ROS2_DECLARE_EQUALITY

}  // namespace mpcg::msg::ros2
