// Internal: plain mpcg::msg types <-> the C++ types fastddsgen generates.
#pragma once

#include "mpcg/dds/messages.hpp"
#include "mpcg_idl/fastdds/mpcg.h"
#include "mpcg_idl/fastdds/mpcgPubSubTypes.h"

namespace mpcg::dds::detail {

template <class Msg>
struct FastDdsType;

template <>
struct FastDdsType<msg::NavState> {
  using Generated = ::mpcg::NavState;
  using PubSub = ::mpcg::NavStatePubSubType;
};
template <>
struct FastDdsType<msg::Mission> {
  using Generated = ::mpcg::Mission;
  using PubSub = ::mpcg::MissionPubSubType;
};
template <>
struct FastDdsType<msg::GuidanceConfig> {
  using Generated = ::mpcg::GuidanceConfig;
  using PubSub = ::mpcg::GuidanceConfigPubSubType;
};
template <>
struct FastDdsType<msg::YawRateReference> {
  using Generated = ::mpcg::YawRateReference;
  using PubSub = ::mpcg::YawRateReferencePubSubType;
};
template <>
struct FastDdsType<msg::ActuatorCommand> {
  using Generated = ::mpcg::ActuatorCommand;
  using PubSub = ::mpcg::ActuatorCommandPubSubType;
};
template <>
struct FastDdsType<msg::Status> {
  using Generated = ::mpcg::Status;
  using PubSub = ::mpcg::StatusPubSubType;
};

// to_fast: `in` must have passed validate_bounds() (the generated bounded
// strings truncate silently).
void to_fast(const msg::NavState& in, ::mpcg::NavState& out);
void to_fast(const msg::Mission& in, ::mpcg::Mission& out);
void to_fast(const msg::GuidanceConfig& in, ::mpcg::GuidanceConfig& out);
void to_fast(const msg::YawRateReference& in, ::mpcg::YawRateReference& out);
void to_fast(const msg::ActuatorCommand& in, ::mpcg::ActuatorCommand& out);
void to_fast(const msg::Status& in, ::mpcg::Status& out);

void from_fast(const ::mpcg::NavState& in, msg::NavState& out);
void from_fast(const ::mpcg::Mission& in, msg::Mission& out);
void from_fast(const ::mpcg::GuidanceConfig& in, msg::GuidanceConfig& out);
void from_fast(const ::mpcg::YawRateReference& in, msg::YawRateReference& out);
void from_fast(const ::mpcg::ActuatorCommand& in, msg::ActuatorCommand& out);
void from_fast(const ::mpcg::Status& in, msg::Status& out);

}  // namespace mpcg::dds::detail
