// Internal: plain mpcg::msg types <-> the C types idlc generates.
#pragma once

#include <memory>
#include <vector>

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/ros2_messages.hpp"
#include "mpcg/dds/topics.hpp"
#include "mpcg_idl/cyclone/mpcg.h"
#include "mpcg_idl/cyclone/ros2.h"

namespace mpcg::dds::detail {

/// Buffers a C sample's sequences point into while it is written.
struct CycloneScratch {
  std::vector<mpcg_Point2> points;
  std::vector<mpcg_HorizonPoint> horizon;
  /// A fresh buffer for one of the ROS 2 messages' sequences, of which a
  /// sample can have many (a DiagnosticStatus's values per status).
  template <class CElement>
  std::vector<CElement>& buffer() {
    auto created = std::make_shared<std::vector<CElement>>();
    arena.push_back(created);
    return *created;
  }
  std::vector<std::shared_ptr<void>> arena;
};

template <class Msg>
struct CycloneType;

// to_c: `in` must have passed validate_bounds(); the C sample's sequences
// point into `scratch` (not owned: _release = false).
#define MPCG_CYCLONE_TYPE(Struct, Enumerator, topic)                                    \
  template <>                                                                           \
  struct CycloneType<msg::Struct> {                                                     \
    using C = mpcg_##Struct;                                                            \
    static const dds_topic_descriptor_t* descriptor() { return &mpcg_##Struct##_desc; } \
  };                                                                                    \
  void to_c(const msg::Struct& in, mpcg_##Struct& out, CycloneScratch& scratch);        \
  void from_c(const mpcg_##Struct& in, msg::Struct& out);
MPCG_DDS_MESSAGE_TYPES(MPCG_CYCLONE_TYPE)
#undef MPCG_CYCLONE_TYPE

// The ROS 2 profile's types (MPCG_DDS_ROS2_MESSAGE_TYPES), whose C names
// idlc derives from the rosidl modules. The C sample's strings point into
// the plain sample's.
#define MPCG_CYCLONE_ROS2_TYPE(Plain, CType)                                    \
  template <>                                                                   \
  struct CycloneType<msg::ros2::Plain> {                                        \
    using C = CType;                                                            \
    static const dds_topic_descriptor_t* descriptor() { return &CType##_desc; } \
  };                                                                            \
  void to_c(const msg::ros2::Plain& in, CType& out, CycloneScratch& scratch);   \
  void from_c(const CType& in, msg::ros2::Plain& out);
MPCG_CYCLONE_ROS2_TYPE(Odometry, nav_msgs_msg_dds__Odometry_)
MPCG_CYCLONE_ROS2_TYPE(Path, nav_msgs_msg_dds__Path_)
MPCG_CYCLONE_ROS2_TYPE(Twist, geometry_msgs_msg_dds__Twist_)
MPCG_CYCLONE_ROS2_TYPE(Wrench, geometry_msgs_msg_dds__Wrench_)
MPCG_CYCLONE_ROS2_TYPE(DiagnosticArray, diagnostic_msgs_msg_dds__DiagnosticArray_)
#undef MPCG_CYCLONE_ROS2_TYPE

/// Why a received C sample is refused before conversion, or nullptr: the
/// ROS 2 messages' unbounded sequences beyond their limits.
template <class C>
const char* oversized(const C& /*sample*/) {
  return nullptr;
}
const char* oversized(const nav_msgs_msg_dds__Path_& sample);
const char* oversized(const diagnostic_msgs_msg_dds__DiagnosticArray_& sample);

}  // namespace mpcg::dds::detail
