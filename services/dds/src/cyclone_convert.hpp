// Internal: plain mpcg::msg types <-> the C types idlc generates.
#pragma once

#include <vector>

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/topics.hpp"
#include "mpcg_idl/cyclone/mpcg.h"

namespace mpcg::dds::detail {

/// Buffers a C sample's sequences point into while it is written.
struct CycloneScratch {
  std::vector<mpcg_Point2> points;
  std::vector<mpcg_HorizonPoint> horizon;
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

}  // namespace mpcg::dds::detail
