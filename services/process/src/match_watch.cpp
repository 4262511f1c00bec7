#include "mpcg/process/match_watch.hpp"

#include <algorithm>
#include <set>

namespace mpcg::process {

bool is_loop_participant(const std::string& name) {
  static const std::set<std::string> kLoop = {"mpcg-mission", "guidance_server",
                                              "low_level_controller", "vehicle_sim", "mpcg-record"};
  return kLoop.count(name) > 0;
}

std::vector<EndpointSeen> unmatched_peers(const std::vector<PeerSeen>& peers,
                                          const std::string& own_name) {
  std::set<std::string> names_with_endpoints;
  for (const PeerSeen& p : peers) {
    if (p.endpoints > 0) names_with_endpoints.insert(p.name);
  }
  std::vector<EndpointSeen> out;
  for (const PeerSeen& p : peers) {
    if (!is_loop_participant(p.name) || p.name == own_name) continue;
    const bool matched = p.endpoints > 0 || names_with_endpoints.count(p.name) > 0;
    out.push_back({p.key, 1, matched ? 1u : 0u});
  }
  return out;
}

MatchWatch::MatchWatch(double bound_seconds) : bound_(bound_seconds) {}

std::vector<std::string> MatchWatch::due(double now, const std::vector<EndpointSeen>& endpoints) {
  std::vector<std::string> out;
  std::set<std::string> present;
  for (const EndpointSeen& e : endpoints) {
    present.insert(e.name);
    if (e.matched >= e.discovered) {
      unmatched_.erase(e.name);
      backoff_.erase(e.name);
      continue;
    }
    double& next = backoff_.try_emplace(e.name, bound_).first->second;
    const auto [it, fresh] = unmatched_.try_emplace(e.name, Timer{now, next});
    if (fresh || now - it->second.since < it->second.wait) continue;
    out.push_back(e.name);
    ++recoveries_;
    // Timed afresh from the recreation, and longer each time while it lasts.
    next = std::min(2.0 * next, 8.0 * bound_);
    it->second = Timer{now, next};
  }
  for (auto it = unmatched_.begin(); it != unmatched_.end();) {
    it = present.count(it->first) > 0 ? std::next(it) : unmatched_.erase(it);
  }
  for (auto it = backoff_.begin(); it != backoff_.end();) {
    it = present.count(it->first) > 0 ? std::next(it) : backoff_.erase(it);
  }
  return out;
}

}  // namespace mpcg::process
