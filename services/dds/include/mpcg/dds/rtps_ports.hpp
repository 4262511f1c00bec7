// The RTPS well-known UDP ports (DDSI-RTPS 2.x, "default port numbers"):
// every domain owns 250 ports from 7400 + 250 * domain; within them the
// multicast discovery and user ports are offsets 0 and 1, and participant
// `index` listens for unicast discovery at 10 + 2 * index and user data at
// 11 + 2 * index. Both vendors use this mapping unchanged.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace mpcg::dds {

/// Participant indices counted as in use on every domain: the ones loopback
/// and peer discovery probe (kMaxLocalParticipants in participant.hpp,
/// which a static_assert keeps equal), more than either vendor's default.
inline constexpr int kProbedParticipantIndices = 32;

std::uint32_t discovery_multicast_port(int domain);
std::uint32_t user_multicast_port(int domain);
std::uint32_t discovery_unicast_port(int domain, int index);
std::uint32_t user_unicast_port(int domain, int index);

/// Whose well-known port a port is.
struct WellKnownPort {
  int domain = 0;
  int participant_index = -1;  ///< -1: a multicast port of the domain
  bool discovery = true;       ///< discovery (metatraffic), else user data
  bool operator==(const WellKnownPort& o) const {
    return domain == o.domain && participant_index == o.participant_index &&
           discovery == o.discovery;
  }
};

/// The domain (0..kMaxDomainId) and participant (index below
/// kProbedParticipantIndices) that `port` is the well-known port of, if any.
std::optional<WellKnownPort> well_known_port_owner(std::uint32_t port);

/// "the unicast discovery port of participant 0 on domain 179".
std::string describe(const WellKnownPort& owner);

}  // namespace mpcg::dds
