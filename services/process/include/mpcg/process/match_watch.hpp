// Recovery from the secure cross-vendor stall (docs/security.md, "The
// cross-vendor stall"): an endpoint that discovery shows a counterpart for,
// but that stays unmatched, is due to be recreated. Plain logic on counts;
// the process feeds it what its participant reports and recreates what it
// returns (process::EndpointRecovery).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mpcg::process {

/// One endpoint (or the participant itself) as discovery shows it now.
struct EndpointSeen {
  std::string name;              ///< e.g. "reader mpcg/yaw_rate_reference"
  std::uint32_t discovered = 0;  ///< remote counterparts discovery knows
  std::uint32_t matched = 0;     ///< of them, matched
};

/// A peer participant as discovery shows it (dds::DiscoveredPeer's fields).
struct PeerSeen {
  std::string key;   ///< GUID prefix
  std::string name;  ///< participant name
  std::uint32_t endpoints = 0;
};

/// The mpcg participants a stall is looked for in: the processes of a
/// guidance loop (mission, guidance_server, low_level_controller,
/// vehicle_sim, the recorder).
bool is_loop_participant(const std::string& name);

/// The peers as MatchWatch takes them (discovered 1, matched 1 or 0): a peer
/// counts as unmatched only if it has no endpoints, its name is a loop
/// participant's other than `own_name` (a peer of this process's own name is
/// never one it needs; after a recreation Cyclone may list its old self for
/// a while), and no other peer of that name has endpoints. Cyclone
/// lists peers that failed authentication too (another system's processes
/// on the domain, an intruder): with those rules, one of them beside ours
/// or under another name is no reason to recreate anything. Others are
/// left out.
std::vector<EndpointSeen> unmatched_peers(const std::vector<PeerSeen>& peers,
                                          const std::string& own_name);

/// Times how long each endpoint has had fewer matches than discovered
/// counterparts. After `bound` seconds of it the endpoint is due; then it
/// gets twice as long before it is due again (up to 8 x bound), so a peer
/// that never matches costs one recreation per 8 bounds, not a storm.
/// Matching everything it discovered resets an endpoint.
class MatchWatch {
 public:
  explicit MatchWatch(double bound_seconds);

  /// The names of the endpoints due at `now` (monotonic seconds), in the
  /// order given. An endpoint missing from `endpoints` is forgotten.
  std::vector<std::string> due(double now, const std::vector<EndpointSeen>& endpoints);
  /// How many endpoints were due so far (each recreation).
  std::uint64_t recoveries() const { return recoveries_; }
  double bound() const { return bound_; }

 private:
  struct Timer {
    double since = 0.0;  ///< unmatched since
    double wait = 0.0;   ///< before it is due
  };
  double bound_;
  std::map<std::string, Timer> unmatched_;
  std::map<std::string, double> backoff_;  ///< the next wait, per endpoint
  std::uint64_t recoveries_ = 0;
};

}  // namespace mpcg::process
