#include "mpcg/dds/qos.hpp"

#include <algorithm>
#include <cmath>

#include "mpcg/common/input_error.hpp"

namespace mpcg::dds {

const char* default_topic(MessageType type) {
  switch (type) {
#define MPCG_DDS_TOPIC_CASE(Struct, Enumerator, topic) \
  case MessageType::Enumerator:                        \
    return topic;
    MPCG_DDS_ALL_MESSAGE_TYPES(MPCG_DDS_TOPIC_CASE)
#undef MPCG_DDS_TOPIC_CASE
  }
  return "";
}

const char* type_name(MessageType type) {
  switch (type) {
#define MPCG_DDS_TYPE_NAME_CASE(Struct, Enumerator, topic) \
  case MessageType::Enumerator:                            \
    return "mpcg::" #Struct;
    MPCG_DDS_MESSAGE_TYPES(MPCG_DDS_TYPE_NAME_CASE)
#undef MPCG_DDS_TYPE_NAME_CASE
    case MessageType::kRos2Odometry:
      return "nav_msgs::msg::dds_::Odometry_";
    case MessageType::kRos2Path:
      return "nav_msgs::msg::dds_::Path_";
    case MessageType::kRos2Twist:
      return "geometry_msgs::msg::dds_::Twist_";
    case MessageType::kRos2Wrench:
      return "geometry_msgs::msg::dds_::Wrench_";
    case MessageType::kRos2DiagnosticArray:
      return "diagnostic_msgs::msg::dds_::DiagnosticArray_";
  }
  return "";
}

bool is_ros2_type(MessageType type) {
  switch (type) {
#define MPCG_DDS_ROS2_CASE(Struct, Enumerator, topic) case MessageType::Enumerator:
    MPCG_DDS_ROS2_MESSAGE_TYPES(MPCG_DDS_ROS2_CASE)
#undef MPCG_DDS_ROS2_CASE
    return true;
    default:
      return false;
  }
}

void validate(const QosTiming& timing) {
  require_positive("qos.ts", timing.ts);
  require_non_negative("qos.deadline_periods", timing.deadline_periods);
  require_non_negative("qos.liveliness_lease", timing.liveliness_lease);
  require_non_negative("qos.status_deadline", timing.status_deadline);
  require_non_negative("qos.reference_deadline_periods", timing.reference_deadline_periods);
  require_non_negative("qos.reference_lease", timing.reference_lease);
  require_positive("qos.heartbeat_period", timing.heartbeat_period);
}

void validate_partition(const std::string& name, const std::string& field) {
  if (name.empty()) {
    throw InputError(field, "empty (the default partition is an empty list, not an empty name)");
  }
  if (name.size() > kMaxPartitionLength) {
    throw InputError(field, "longer than " + std::to_string(kMaxPartitionLength) + " characters");
  }
  for (const char c : name) {
    // Printable ASCII: the permissions XML and both vendors' fnmatch take it
    // as it is; '\\' would escape a wildcard on one vendor and not the other.
    if (c <= ' ' || c > '~' || c == '\\') {
      throw InputError(field, "'" + name + "': only printable ASCII without spaces or '\\'");
    }
  }
}

void validate(const QosProfile& qos) {
  if (qos.history_depth < 1) {
    throw InputError("qos.history_depth", "must be >= 1, got " + std::to_string(qos.history_depth));
  }
  if (qos.max_instances < 0) {
    throw InputError("qos.max_instances",
                     "must be >= 0 (0: unlimited), got " + std::to_string(qos.max_instances));
  }
  require_non_negative("qos.deadline", qos.deadline);
  require_non_negative("qos.liveliness_lease", qos.liveliness_lease);
  require_non_negative("qos.max_blocking_time", qos.max_blocking_time);
  if (qos.ownership_strength < 0 || qos.ownership_strength > kMaxOwnershipStrength) {
    throw InputError("qos.ownership_strength",
                     "must be in [0, " + std::to_string(kMaxOwnershipStrength) + "], got " +
                         std::to_string(qos.ownership_strength));
  }
  for (std::size_t i = 0; i < qos.partitions.size(); ++i) {
    const std::string field = "qos.partitions[" + std::to_string(i) + "]";
    validate_partition(qos.partitions[i], field);
    for (std::size_t j = 0; j < i; ++j) {
      if (qos.partitions[j] == qos.partitions[i]) {
        throw InputError(field, "'" + qos.partitions[i] + "' given twice");
      }
    }
  }
  // Both vendors keep durations as 32-bit seconds.
  constexpr double kMaxSeconds = 2.0e9;
  if (qos.deadline > kMaxSeconds) throw InputError("qos.deadline", "too large");
  if (qos.liveliness_lease > kMaxSeconds) throw InputError("qos.liveliness_lease", "too large");
  if (qos.max_blocking_time > kMaxSeconds) throw InputError("qos.max_blocking_time", "too large");
}

namespace {

/// s: what hands a Fast DDS reader over to a standby (it does not notice a
/// killed writer's lease, only its participant's: 4 s for Cyclone, 20 s for Fast DDS).
double reference_deadline(const QosTiming& timing) {
  return std::min(timing.deadline_periods, timing.reference_deadline_periods) * timing.ts;
}

}  // namespace

QosProfile default_qos(MessageType type, const QosTiming& timing) {
  validate(timing);
  QosProfile qos;
  qos.reliability = Reliability::kReliable;
  qos.history_depth = 1;
  switch (type) {
    case MessageType::kNavState:
    case MessageType::kActuatorCommand:
      qos.durability = Durability::kVolatile;
      qos.deadline = timing.deadline_periods * timing.ts;
      qos.liveliness_lease = timing.liveliness_lease;
      break;
    case MessageType::kYawRateReference:
      // Hot standby: the strongest live guidance_server's stream only.
      qos.durability = Durability::kVolatile;
      qos.deadline = reference_deadline(timing);
      qos.liveliness_lease = timing.reference_lease;
      qos.ownership = Ownership::kExclusive;
      break;
    case MessageType::kMission:
    case MessageType::kGuidanceConfig:
      qos.durability = Durability::kTransientLocal;
      qos.deadline = 0.0;
      qos.liveliness_lease = 0.0;
      break;
    case MessageType::kStatus:
      qos.durability = Durability::kVolatile;
      qos.deadline = timing.status_deadline;
      qos.liveliness_lease = timing.liveliness_lease;
      break;
    case MessageType::kCurrentEstimate:
      // Only while estimation is on: a deadline would count a vehicle that
      // stopped estimating, so there is none. Without it a Fast DDS reader
      // (recorder, monitor) takes the standby's estimates only when the
      // dead primary's participant lease ends (docs/reliability.md, section 11).
      qos.durability = Durability::kVolatile;
      qos.deadline = 0.0;
      qos.liveliness_lease = timing.reference_lease;
      qos.ownership = Ownership::kExclusive;
      break;
    case MessageType::kRos2Odometry:
    case MessageType::kRos2Path:
    case MessageType::kRos2Twist:
    case MessageType::kRos2Wrench:
    case MessageType::kRos2DiagnosticArray:
      // ROS 2's default profile; the ROS 2 profile's processes set their
      // own per topic (mpcg::ros2::qos_for).
      qos.durability = Durability::kVolatile;
      qos.history_depth = 10;
      qos.deadline = 0.0;
      qos.liveliness_lease = 0.0;
      break;
  }
  return qos;
}

}  // namespace mpcg::dds
