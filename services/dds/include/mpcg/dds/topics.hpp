// Topic names and the message type behind each topic (docs/dds.md).
#pragma once

#include "mpcg/dds/messages.hpp"

namespace mpcg::dds {

/// The same strings as the IDL constants mpcg::TOPIC_* (checked at compile
/// time against both vendors' generated code).
inline constexpr const char* kTopicNavState = "mpcg/nav_state";
inline constexpr const char* kTopicMission = "mpcg/mission";
inline constexpr const char* kTopicGuidanceConfig = "mpcg/guidance_config";
inline constexpr const char* kTopicYawRateReference = "mpcg/yaw_rate_reference";
inline constexpr const char* kTopicActuatorCommand = "mpcg/actuator_command";
inline constexpr const char* kTopicStatus = "mpcg/status";

enum class MessageType {
  kNavState,
  kMission,
  kGuidanceConfig,
  kYawRateReference,
  kActuatorCommand,
  kStatus,
};

/// The topic a message type is published on by default.
const char* default_topic(MessageType type);
/// The DDS type name on the wire, e.g. "mpcg::NavState" (both vendors).
const char* type_name(MessageType type);

/// Maps a plain message struct to its MessageType.
template <class T>
struct MessageTraits;

template <>
struct MessageTraits<msg::NavState> {
  static constexpr MessageType kType = MessageType::kNavState;
};
template <>
struct MessageTraits<msg::Mission> {
  static constexpr MessageType kType = MessageType::kMission;
};
template <>
struct MessageTraits<msg::GuidanceConfig> {
  static constexpr MessageType kType = MessageType::kGuidanceConfig;
};
template <>
struct MessageTraits<msg::YawRateReference> {
  static constexpr MessageType kType = MessageType::kYawRateReference;
};
template <>
struct MessageTraits<msg::ActuatorCommand> {
  static constexpr MessageType kType = MessageType::kActuatorCommand;
};
template <>
struct MessageTraits<msg::Status> {
  static constexpr MessageType kType = MessageType::kStatus;
};

}  // namespace mpcg::dds
