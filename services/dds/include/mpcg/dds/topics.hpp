// Topic names and the message type behind each topic (docs/dds.md).
#pragma once

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/ros2_messages.hpp"

namespace mpcg::dds {

/// The same strings as the IDL constants mpcg::TOPIC_* (checked at compile
/// time against both vendors' generated code).
inline constexpr const char* kTopicNavState = "mpcg/nav_state";
inline constexpr const char* kTopicMission = "mpcg/mission";
inline constexpr const char* kTopicGuidanceConfig = "mpcg/guidance_config";
inline constexpr const char* kTopicYawRateReference = "mpcg/yaw_rate_reference";
inline constexpr const char* kTopicActuatorCommand = "mpcg/actuator_command";
inline constexpr const char* kTopicStatus = "mpcg/status";
inline constexpr const char* kTopicCurrentEstimate = "mpcg/current_estimate";

/// Every topic type: X(Struct, Enumerator, default topic), the list that the
/// MessageType enumerators, MessageTraits, the topic and type names and each
/// vendor's type map expand, in this order.
#define MPCG_DDS_MESSAGE_TYPES(X)                                \
  X(NavState, kNavState, kTopicNavState)                         \
  X(Mission, kMission, kTopicMission)                            \
  X(GuidanceConfig, kGuidanceConfig, kTopicGuidanceConfig)       \
  X(YawRateReference, kYawRateReference, kTopicYawRateReference) \
  X(ActuatorCommand, kActuatorCommand, kTopicActuatorCommand)    \
  X(Status, kStatus, kTopicStatus)                               \
  X(CurrentEstimate, kCurrentEstimate, kTopicCurrentEstimate)

/// The ROS 2 messages of the ROS 2 profile (docs/ros2.md), the top-level
/// ones: X(Struct in msg::, Enumerator, default topic). Their topics are per
/// vehicle namespace ("rt/NS/odom"), so a process names them; the default is
/// the topic without a namespace; type_name() gives their ROS 2 type names.
#define MPCG_DDS_ROS2_MESSAGE_TYPES(X)          \
  X(ros2::Odometry, kRos2Odometry, "rt/odom")   \
  X(ros2::Path, kRos2Path, "rt/path")           \
  X(ros2::Twist, kRos2Twist, "rt/cmd_vel")      \
  X(ros2::Wrench, kRos2Wrench, "rt/cmd_wrench") \
  X(ros2::DiagnosticArray, kRos2DiagnosticArray, "rt/diagnostics")

/// Both lists, for what every topic type has alike (enumerator, traits,
/// dispatch, topic name).
#define MPCG_DDS_ALL_MESSAGE_TYPES(X) MPCG_DDS_MESSAGE_TYPES(X) MPCG_DDS_ROS2_MESSAGE_TYPES(X)

enum class MessageType {
#define MPCG_DDS_ENUMERATOR(Struct, Enumerator, topic) Enumerator,
  MPCG_DDS_ALL_MESSAGE_TYPES(MPCG_DDS_ENUMERATOR)
#undef MPCG_DDS_ENUMERATOR
};

/// True for the ROS 2 profile's types.
bool is_ros2_type(MessageType type);

/// The topic a message type is published on by default.
const char* default_topic(MessageType type);
/// The DDS type name on the wire, e.g. "mpcg::NavState" or
/// "nav_msgs::msg::dds_::Odometry_" (both vendors).
const char* type_name(MessageType type);

/// Maps a plain message struct to its MessageType.
template <class T>
struct MessageTraits;

#define MPCG_DDS_MESSAGE_TRAITS(Struct, Enumerator, topic)        \
  template <>                                                     \
  struct MessageTraits<msg::Struct> {                             \
    static constexpr MessageType kType = MessageType::Enumerator; \
  };
MPCG_DDS_ALL_MESSAGE_TYPES(MPCG_DDS_MESSAGE_TRAITS)
#undef MPCG_DDS_MESSAGE_TRAITS

}  // namespace mpcg::dds
