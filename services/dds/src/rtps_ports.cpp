#include "mpcg/dds/rtps_ports.hpp"

#include "mpcg/dds/participant.hpp"

namespace mpcg::dds {
namespace {

constexpr std::uint32_t kPortBase = 7400;     // PB
constexpr std::uint32_t kDomainGain = 250;    // DG
constexpr std::uint32_t kIndexGain = 2;       // PG
constexpr std::uint32_t kUnicastOffset = 10;  // d1; d3 = d1 + 1

static_assert(kProbedParticipantIndices == kMaxLocalParticipants,
              "the indices treated as taken are the ones discovery probes");
static_assert(kUnicastOffset + kIndexGain * kProbedParticipantIndices <= kDomainGain,
              "the probed indices stay inside their domain's ports");

std::uint32_t domain_base(int domain) {
  return kPortBase + kDomainGain * static_cast<std::uint32_t>(domain);
}

}  // namespace

std::uint32_t discovery_multicast_port(int domain) {
  return domain_base(domain);
}
std::uint32_t user_multicast_port(int domain) {
  return domain_base(domain) + 1;
}
std::uint32_t discovery_unicast_port(int domain, int index) {
  return domain_base(domain) + kUnicastOffset + kIndexGain * static_cast<std::uint32_t>(index);
}
std::uint32_t user_unicast_port(int domain, int index) {
  return discovery_unicast_port(domain, index) + 1;
}

std::optional<WellKnownPort> well_known_port_owner(std::uint32_t port) {
  if (port < kPortBase) return std::nullopt;
  const std::uint32_t domain = (port - kPortBase) / kDomainGain;
  const std::uint32_t offset = (port - kPortBase) % kDomainGain;
  if (domain > static_cast<std::uint32_t>(kMaxDomainId)) return std::nullopt;
  WellKnownPort owner;
  owner.domain = static_cast<int>(domain);
  if (offset < 2) {
    owner.discovery = offset == 0;
    return owner;
  }
  if (offset < kUnicastOffset) return std::nullopt;
  const std::uint32_t index = (offset - kUnicastOffset) / kIndexGain;
  if (index >= static_cast<std::uint32_t>(kProbedParticipantIndices)) return std::nullopt;
  owner.participant_index = static_cast<int>(index);
  owner.discovery = (offset - kUnicastOffset) % kIndexGain == 0;
  return owner;
}

std::string describe(const WellKnownPort& owner) {
  const std::string kind = owner.discovery ? "discovery" : "user data";
  if (owner.participant_index < 0) {
    return "the multicast " + kind + " port of domain " + std::to_string(owner.domain);
  }
  return "the unicast " + kind + " port of participant " + std::to_string(owner.participant_index) +
         " on domain " + std::to_string(owner.domain);
}

}  // namespace mpcg::dds
