#include "mpcg/path/path_follower.hpp"

#include <algorithm>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::path {

namespace {
// Heading difference (rad) below which two segments join without a corner.
constexpr double kSmoothHeading = 1e-6;
}  // namespace

PathFollower::PathFollower(Path path, double switch_distance)
    : path_(std::move(path)), switch_distance_(switch_distance) {
  require_non_negative("switch_distance", switch_distance);
}

PathFollower::PathFollower(const std::vector<Line>& lines, double switch_distance)
    : PathFollower(Path::from_lines(lines), switch_distance) {}

bool PathFollower::update(Point position) {
  bool switched = false;
  bool smooth = true;
  // A loop, not an if: a short segment may be passed within one sample.
  while (true) {
    const Segment& segment = active_segment();
    const double s = segment.frame(position, 0.0).s;
    if (s < segment.length() - switch_distance_) break;
    if (active_ + 1 == segment_count()) {
      complete_ = complete_ || s >= segment.length();
      break;
    }
    const Segment& next = path_.segments()[active_ + 1].geometry;
    smooth = smooth && (segment.is_arc() || next.is_arc()) &&
             std::abs(wrap_to_pi(next.start_heading() - segment.heading_at(segment.length()))) <
                 kSmoothHeading;
    ++active_;
    switched = true;
  }
  if (switched) last_switch_smooth_ = smooth;
  return switched;
}

std::vector<std::pair<double, double>> PathFollower::curvature_ahead(double s,
                                                                     double distance) const {
  std::vector<std::pair<double, double>> pieces{{0.0, active_segment().curvature()}};
  const std::vector<PathSegment>& segments = path_.segments();
  double ahead = active_segment().length() - s;
  for (std::size_t i = active_ + 1; i < segments.size() && ahead < distance; ++i) {
    pieces.emplace_back(std::max(ahead, 0.0), segments[i].geometry.curvature());
    ahead += segments[i].geometry.length();
  }
  // Beyond the last segment the path goes on straight (it is followed past its end).
  if (ahead < distance && pieces.back().second != 0.0)
    pieces.emplace_back(std::max(ahead, 0.0), 0.0);
  return pieces;
}

}  // namespace mpcg::path
