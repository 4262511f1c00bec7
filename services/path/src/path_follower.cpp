#include "mpcg/path/path_follower.hpp"

#include "mpcg/common/input_error.hpp"

namespace mpcg::path {

PathFollower::PathFollower(std::vector<Line> lines, double switch_distance)
    : lines_(std::move(lines)), switch_distance_(switch_distance) {
  if (lines_.empty()) throw InputError("waypoints", "need at least two distinct waypoints");
  require_non_negative("switch_distance", switch_distance);
}

bool PathFollower::update(Point position) {
  bool switched = false;
  // A loop, not an if: a short leg may be passed within one sample.
  while (true) {
    const Line& line = lines_[active_];
    const double s = line.frame(position, 0.0).s;
    if (s < line.length() - switch_distance_) break;
    if (active_ + 1 == lines_.size()) {
      complete_ = complete_ || s >= line.length();
      break;
    }
    ++active_;
    switched = true;
  }
  return switched;
}

}  // namespace mpcg::path
