// Hot standby by DDS ownership (docs/reliability.md, "Standby"): what the
// other guidance servers' reference writers, as discovery shows them, mean
// for one server (guidance_server logs it) and for an observer (mpcg
// monitor warns of a tie). Plain logic on the discovered writers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/dds/status.hpp"

namespace mpcg::process {

/// The other participants' exclusive writers of a topic against a strength.
struct StandbyPeers {
  long own_strength = 0;
  std::size_t equal = 0;     ///< same strength: DDS's tie rule picks one, no standby
  std::size_t stronger = 0;  ///< this one is a standby
  std::size_t weaker = 0;    ///< standbys of this one
  long strongest = 0;        ///< of the others, when there are any
  bool operator==(const StandbyPeers& o) const {
    return own_strength == o.own_strength && equal == o.equal && stronger == o.stronger &&
           weaker == o.weaker && strongest == o.strongest;
  }
  bool operator!=(const StandbyPeers& o) const { return !(*this == o); }
};

/// Groups `writers` (another participant's each; shared ones, which do not
/// match an exclusive reader, are left out) against `own_strength`.
StandbyPeers standby_peers(const std::vector<dds::DiscoveredWriter>& writers, long own_strength);

/// The line `process` logs when its peers change: a warning for a tie
/// ("... of the same strength 10 ..."), else its role ("primary, 1
/// standby", "standby (strength 5), primary at strength 10"), or that it is alone.
std::string describe_standby(const std::string& process, const StandbyPeers& peers);

/// Two or more exclusive writers share the highest strength.
struct OwnershipTie {
  long strength = 0;
  std::size_t writers = 0;  ///< how many hold it
};
/// Seen from outside (mpcg monitor, every participant's writers): the tie
/// among the strongest exclusive writers, which leaves no standby; empty if
/// the strongest is alone.
std::optional<OwnershipTie> tied_strongest(const std::vector<dds::DiscoveredWriter>& writers);

}  // namespace mpcg::process
