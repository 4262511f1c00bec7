#include "mpcg/guidance_service/resume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpcg::guidance_service {

namespace {

/// The index in first..count-1 with the least distance(i); ties (within
/// 1 mm) to the earlier one.
template <class Distance>
std::size_t nearest_of(std::size_t count, std::size_t first, Distance&& distance) {
  constexpr double kTie = 1e-3;  // m
  std::size_t best = std::min(first, count == 0 ? 0 : count - 1);
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = best; i < count; ++i) {
    const double d = distance(i);
    if (d < best_distance - kTie) {
      best = i;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace

double distance_to_segment(const path::Line& line, path::Point position) {
  return distance_to_segment(path::Segment(line), position);
}

double distance_to_segment(const path::Segment& segment, path::Point position) {
  const path::LineFrame frame = segment.frame(position, 0.0);
  const double s = std::clamp(frame.s, 0.0, segment.length());
  const path::Point nearest = segment.point_at(s, 0.0);
  return std::hypot(position.x - nearest.x, position.y - nearest.y);
}

std::size_t nearest_line(const std::vector<path::Line>& lines, path::Point position,
                         std::size_t first) {
  return nearest_of(lines.size(), first,
                    [&](std::size_t i) { return distance_to_segment(lines[i], position); });
}

std::size_t nearest_segment(const path::Path& path, path::Point position) {
  const std::vector<path::PathSegment>& segments = path.segments();
  return nearest_of(segments.size(), 0, [&](std::size_t i) {
    return distance_to_segment(segments[i].geometry, position);
  });
}

path::PathFollower follower_from(const path::Path& path, double switch_distance,
                                 std::size_t segment) {
  path::PathFollower follower(path, switch_distance);
  // PathFollower starts on the first segment and moves on as the vehicle
  // passes a segment's end: shown a point just past each end in turn, it
  // arrives at `segment` by its own switching rule.
  constexpr double kPast = 1e-3;  // m beyond the end, clear of rounding
  while (follower.active_index() < segment && !follower.complete()) {
    const path::Segment& active = follower.active_segment();
    if (!follower.update(active.point_at(active.length() + kPast))) break;
  }
  return follower;
}

}  // namespace mpcg::guidance_service
