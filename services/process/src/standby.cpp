#include "mpcg/process/standby.hpp"

#include <algorithm>

namespace mpcg::process {

StandbyPeers standby_peers(const std::vector<dds::DiscoveredWriter>& writers, long own_strength) {
  StandbyPeers peers;
  peers.own_strength = own_strength;
  bool any = false;
  for (const dds::DiscoveredWriter& w : writers) {
    if (!w.exclusive) continue;
    if (w.strength == own_strength) ++peers.equal;
    if (w.strength > own_strength) ++peers.stronger;
    if (w.strength < own_strength) ++peers.weaker;
    peers.strongest = any ? std::max(peers.strongest, w.strength) : w.strength;
    any = true;
  }
  return peers;
}

std::string describe_standby(const std::string& process, const StandbyPeers& p) {
  const std::string own = std::to_string(p.own_strength);
  if (p.equal > 0) {
    return process + ": " + std::to_string(p.equal) +
           " other guidance server(s) publish references at the same strength " + own +
           ": the controllers take one of them (DDS's tie rule), there is no standby; give "
           "the standby a lower --strength";
  }
  if (p.stronger > 0) {
    return process + ": standby (strength " + own + "), primary at strength " +
           std::to_string(p.strongest) + ": its references are used until it stops";
  }
  if (p.weaker > 0) {
    return process + ": primary (strength " + own + "), " + std::to_string(p.weaker) +
           " standby(s)";
  }
  return process + ": no other guidance server on this domain";
}

std::optional<OwnershipTie> tied_strongest(const std::vector<dds::DiscoveredWriter>& writers) {
  std::optional<long> strongest;
  std::size_t holders = 0;
  for (const dds::DiscoveredWriter& w : writers) {
    if (!w.exclusive) continue;
    if (!strongest || w.strength > *strongest) {
      strongest = w.strength;
      holders = 1;
    } else if (w.strength == *strongest) {
      ++holders;
    }
  }
  if (holders < 2) return std::nullopt;
  return OwnershipTie{*strongest, holders};
}

}  // namespace mpcg::process
