// Internal: plain mpcg::msg types <-> the C++ types fastddsgen generates.
#pragma once

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/ros2_messages.hpp"
#include "mpcg/dds/topics.hpp"
#include "mpcg_idl/fastdds/mpcg.h"
#include "mpcg_idl/fastdds/mpcgPubSubTypes.h"
#include "mpcg_idl/fastdds/ros2.h"
#include "mpcg_idl/fastdds/ros2PubSubTypes.h"

namespace mpcg::dds::detail {

template <class Msg>
struct FastDdsType;

// to_fast: `in` must have passed validate_bounds() (the generated bounded
// strings truncate silently).
#define MPCG_FASTDDS_TYPE(Struct, Enumerator, topic)        \
  template <>                                               \
  struct FastDdsType<msg::Struct> {                         \
    using Generated = ::mpcg::Struct;                       \
    using PubSub = ::mpcg::Struct##PubSubType;              \
  };                                                        \
  void to_fast(const msg::Struct& in, ::mpcg::Struct& out); \
  void from_fast(const ::mpcg::Struct& in, msg::Struct& out);
MPCG_DDS_MESSAGE_TYPES(MPCG_FASTDDS_TYPE)
#undef MPCG_FASTDDS_TYPE

// The ROS 2 profile's types (MPCG_DDS_ROS2_MESSAGE_TYPES), in the rosidl
// modules of idl/ros2.idl.
#define MPCG_FASTDDS_ROS2_TYPE(Plain, Package)                                   \
  template <>                                                                    \
  struct FastDdsType<msg::ros2::Plain> {                                         \
    using Generated = ::Package::msg::dds_::Plain##_;                            \
    using PubSub = ::Package::msg::dds_::Plain##_PubSubType;                     \
  };                                                                             \
  void to_fast(const msg::ros2::Plain& in, ::Package::msg::dds_::Plain##_& out); \
  void from_fast(const ::Package::msg::dds_::Plain##_& in, msg::ros2::Plain& out);
MPCG_FASTDDS_ROS2_TYPE(Odometry, nav_msgs)
MPCG_FASTDDS_ROS2_TYPE(Path, nav_msgs)
MPCG_FASTDDS_ROS2_TYPE(Twist, geometry_msgs)
MPCG_FASTDDS_ROS2_TYPE(Wrench, geometry_msgs)
MPCG_FASTDDS_ROS2_TYPE(DiagnosticArray, diagnostic_msgs)
#undef MPCG_FASTDDS_ROS2_TYPE

/// Why a received sample is refused before conversion, or nullptr: the ROS 2
/// messages' unbounded sequences beyond their limits.
template <class Generated>
const char* oversized(const Generated& /*sample*/) {
  return nullptr;
}
const char* oversized(const ::nav_msgs::msg::dds_::Path_& sample);
const char* oversized(const ::diagnostic_msgs::msg::dds_::DiagnosticArray_& sample);

}  // namespace mpcg::dds::detail
