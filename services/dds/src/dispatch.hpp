// Internal: calls a generic function with the plain message type of a
// MessageType, so that each vendor writes its typed entities once.
#pragma once

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/topics.hpp"

namespace mpcg::dds::detail {

template <class T>
struct TypeTag {
  using type = T;
};

template <class F>
auto visit_message_type(MessageType type, F&& f) {
  switch (type) {
    case MessageType::kNavState:
      return f(TypeTag<msg::NavState>{});
    case MessageType::kMission:
      return f(TypeTag<msg::Mission>{});
    case MessageType::kGuidanceConfig:
      return f(TypeTag<msg::GuidanceConfig>{});
    case MessageType::kYawRateReference:
      return f(TypeTag<msg::YawRateReference>{});
    case MessageType::kActuatorCommand:
      return f(TypeTag<msg::ActuatorCommand>{});
    case MessageType::kStatus:
      break;
  }
  return f(TypeTag<msg::Status>{});
}

/// Equality of two C strings at compile time (for the static_asserts that tie
/// the generated code to messages.hpp and topics.hpp).
constexpr bool same_text(const char* a, const char* b) {
  for (; *a != '\0' || *b != '\0'; ++a, ++b) {
    if (*a != *b) return false;
  }
  return true;
}

}  // namespace mpcg::dds::detail
