// The NavStates a server has taken but not yet answered, and the order it
// answers them in. One round of a loaded server can hold a flood: hundreds
// of ids to refuse and the first (cold) solves of new sessions. Answering
// in arrival order would make a vehicle already under way wait behind all
// of them, while its next NavStates replace each other in a keep-last-1
// reader. So the vehicles already answered go first, the server takes new
// samples again between two answers (a vehicle's newer sample replaces its
// pending one), and everything else goes in arrival order.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>

#include "mpcg/dds/messages.hpp"

namespace mpcg::guidance_service {

class NavBacklog {
 public:
  /// `under_way`: the vehicle's session has answered a NavState already.
  /// An older pending sample of the same vehicle is dropped (the vehicle's
  /// newest is the one worth answering; the session would reject the older
  /// one as late anyway).
  void add(msg::NavState nav, bool under_way);

  /// The next sample to answer: the oldest of the vehicles under way, else
  /// the oldest of the rest; nothing when empty.
  std::optional<msg::NavState> next();

  bool empty() const { return pending_.empty(); }
  std::size_t size() const { return pending_.size(); }
  /// Samples dropped by add() for a newer one of the same vehicle.
  std::uint64_t superseded() const { return superseded_; }

 private:
  std::optional<msg::NavState> pop(std::deque<std::string>& queue);

  std::unordered_map<std::string, msg::NavState> pending_;  // by vehicle id
  std::deque<std::string> under_way_;                       // ids, in arrival order
  std::deque<std::string> others_;
  std::uint64_t superseded_ = 0;
};

}  // namespace mpcg::guidance_service
