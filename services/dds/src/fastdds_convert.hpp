// Internal: plain mpcg::msg types <-> the C++ types fastddsgen generates.
#pragma once

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/topics.hpp"
#include "mpcg_idl/fastdds/mpcg.h"
#include "mpcg_idl/fastdds/mpcgPubSubTypes.h"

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

}  // namespace mpcg::dds::detail
