// Internal: plain mpcg::msg types <-> the C types idlc generates.
#pragma once

#include <vector>

#include "mpcg/dds/messages.hpp"
#include "mpcg_idl/cyclone/mpcg.h"

namespace mpcg::dds::detail {

/// Buffers a C sample's sequences point into while it is written.
struct CycloneScratch {
  std::vector<mpcg_Point2> points;
  std::vector<mpcg_HorizonPoint> horizon;
};

template <class Msg>
struct CycloneType;

template <>
struct CycloneType<msg::NavState> {
  using C = mpcg_NavState;
  static const dds_topic_descriptor_t* descriptor() { return &mpcg_NavState_desc; }
};
template <>
struct CycloneType<msg::Mission> {
  using C = mpcg_Mission;
  static const dds_topic_descriptor_t* descriptor() { return &mpcg_Mission_desc; }
};
template <>
struct CycloneType<msg::GuidanceConfig> {
  using C = mpcg_GuidanceConfig;
  static const dds_topic_descriptor_t* descriptor() { return &mpcg_GuidanceConfig_desc; }
};
template <>
struct CycloneType<msg::YawRateReference> {
  using C = mpcg_YawRateReference;
  static const dds_topic_descriptor_t* descriptor() { return &mpcg_YawRateReference_desc; }
};
template <>
struct CycloneType<msg::ActuatorCommand> {
  using C = mpcg_ActuatorCommand;
  static const dds_topic_descriptor_t* descriptor() { return &mpcg_ActuatorCommand_desc; }
};
template <>
struct CycloneType<msg::Status> {
  using C = mpcg_Status;
  static const dds_topic_descriptor_t* descriptor() { return &mpcg_Status_desc; }
};

// to_c: `in` must have passed validate_bounds(); the C sample's sequences
// point into `scratch` (not owned: _release = false).
void to_c(const msg::NavState& in, mpcg_NavState& out, CycloneScratch& scratch);
void to_c(const msg::Mission& in, mpcg_Mission& out, CycloneScratch& scratch);
void to_c(const msg::GuidanceConfig& in, mpcg_GuidanceConfig& out, CycloneScratch& scratch);
void to_c(const msg::YawRateReference& in, mpcg_YawRateReference& out, CycloneScratch& scratch);
void to_c(const msg::ActuatorCommand& in, mpcg_ActuatorCommand& out, CycloneScratch& scratch);
void to_c(const msg::Status& in, mpcg_Status& out, CycloneScratch& scratch);

void from_c(const mpcg_NavState& in, msg::NavState& out);
void from_c(const mpcg_Mission& in, msg::Mission& out);
void from_c(const mpcg_GuidanceConfig& in, msg::GuidanceConfig& out);
void from_c(const mpcg_YawRateReference& in, msg::YawRateReference& out);
void from_c(const mpcg_ActuatorCommand& in, msg::ActuatorCommand& out);
void from_c(const mpcg_Status& in, msg::Status& out);

}  // namespace mpcg::dds::detail
