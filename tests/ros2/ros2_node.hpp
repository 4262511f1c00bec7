// A test's own "ROS 2 node": a plain DDS participant that speaks the ROS 2
// wire format (docs/ros2.md) without the project's publish/subscribe layer,
// so that guidance_server's ROS 2 profile is judged by a peer it did not
// write. Two implementations: the Cyclone DDS C API on the idlc types
// (cyclone_node.hpp) and Fast DDS on the fastddsgen types
// (fastdds_node.hpp). This header has only the vendor-neutral messages the
// tests fill and read, and the interface.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mpcg::ros2_test {

/// The ROS 2 topics of vehicle "asv1" and the process-wide diagnostics, as
/// rmw names them on DDS.
inline constexpr const char* kMissionTopic = "rt/asv1/mission";
inline constexpr const char* kOdomTopic = "rt/asv1/odom";
inline constexpr const char* kCmdVelTopic = "rt/asv1/cmd_vel";
inline constexpr const char* kDiagnosticsTopic = "rt/diagnostics";

/// nav_msgs/msg/Odometry, only the fields a vehicle fills (the covariances
/// are sent as zeros).
struct OdomMsg {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string frame_id = "map";
  std::string child_frame_id = "base_link";
  double px = 0.0, py = 0.0, pz = 0.0;
  double qx = 0.0, qy = 0.0, qz = 0.0, qw = 1.0;
  double u = 0.0;  ///< twist.twist.linear.x
  double r = 0.0;  ///< twist.twist.angular.z
};

/// nav_msgs/msg/Path: one PoseStamped per point, each with the Path's stamp,
/// an empty frame and the identity orientation.
struct PathMsg {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string frame_id = "map";
  std::vector<std::array<double, 2>> points;
};

/// geometry_msgs/msg/Twist.
struct TwistMsg {
  double lx = 0.0, ly = 0.0, lz = 0.0;
  double ax = 0.0, ay = 0.0, az = 0.0;
};

/// One diagnostic_msgs/msg/DiagnosticStatus with its key/values.
struct DiagStatus {
  std::uint8_t level = 0;
  std::string name;
  std::string message;
  std::string hardware_id;
  std::map<std::string, std::string> values;
};
using DiagArray = std::vector<DiagStatus>;

/// Which endpoints a node has.
struct NodeOptions {
  /// The vehicle's side (what the tests play): writes the mission Path (two
  /// writers on the topic, so bad Paths can come from a second one) and
  /// Odometry, reads cmd_vel and /diagnostics.
  bool vehicle = true;
  /// Odometry writer reliable (else best-effort); the server's reader is
  /// best-effort, which matches both.
  bool odom_reliable = true;
  /// The server's side with the server's QoS, for the self-check of the
  /// harness before a guidance_server with --ros2 exists: reads Path and
  /// Odometry, writes cmd_vel and /diagnostics.
  bool server_stand_in = false;
};

class Node {
 public:
  virtual ~Node() = default;
  virtual const char* vendor() const = 0;

  // ---------------------------------------------------------- vehicle side
  /// `writer` 0: the mission's writer, 1: the second writer.
  virtual void publish_path(const PathMsg& path, int writer) = 0;
  /// True once every matched reader acknowledged what `writer` wrote.
  virtual bool path_acknowledged(int writer) = 0;
  virtual void publish_odom(const OdomMsg& odom) = 0;
  /// Waits up to `timeout` s for cmd_vel samples; true if any are there.
  virtual bool wait_cmd_vel(double timeout) = 0;
  virtual std::vector<TwistMsg> take_cmd_vel() = 0;
  virtual std::vector<DiagArray> take_diagnostics() = 0;
  virtual int path_readers() = 0;
  virtual int odom_readers() = 0;
  virtual int cmd_vel_writers() = 0;

  // -------------------------------------------------- server stand-in side
  virtual std::vector<PathMsg> take_paths() = 0;
  virtual std::vector<OdomMsg> take_odoms() = 0;
  virtual void publish_cmd_vel(const TwistMsg& twist) = 0;
  virtual void publish_diagnostics(const DiagArray& array) = 0;
};

}  // namespace mpcg::ros2_test
