#include "mpcg/guidance_service/nav_backlog.hpp"

#include <utility>

namespace mpcg::guidance_service {

void NavBacklog::add(msg::NavState nav, bool under_way) {
  const auto found = pending_.find(nav.vehicle_id);
  if (found != pending_.end()) {
    // Keeps its place in the queue: it has waited already.
    ++superseded_;
    found->second = std::move(nav);
    return;
  }
  std::string id = nav.vehicle_id;
  pending_.emplace(id, std::move(nav));
  (under_way ? under_way_ : others_).push_back(std::move(id));
}

std::optional<msg::NavState> NavBacklog::next() {
  if (!under_way_.empty()) return pop(under_way_);
  if (!others_.empty()) return pop(others_);
  return std::nullopt;
}

std::optional<msg::NavState> NavBacklog::pop(std::deque<std::string>& queue) {
  const auto found = pending_.find(queue.front());
  queue.pop_front();
  msg::NavState nav = std::move(found->second);
  pending_.erase(found);
  return nav;
}

}  // namespace mpcg::guidance_service
