// A mission's path and the switching from one segment to the next.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "mpcg/path/line.hpp"
#include "mpcg/path/path.hpp"

namespace mpcg::path {

/// Keeps track of the active segment (a line, or an arc between two lines).
/// The vehicle switches to the next segment when its along-track position
/// reaches the end of the active one less `switch_distance` (m). The last
/// segment is followed beyond its end; the mission counts as complete once
/// the vehicle passes that end.
class PathFollower {
 public:
  /// Throws mpcg::InputError for a negative switch distance.
  PathFollower(Path path, double switch_distance = 0.0);
  /// The lines alone (a path without arcs). Throws mpcg::InputError
  /// ("waypoints") for an empty list.
  explicit PathFollower(const std::vector<Line>& lines, double switch_distance = 0.0);

  /// Updates the active segment for the vehicle at `position`; returns true
  /// if it switched to a new segment during this call.
  bool update(Point position);
  /// Whether the last switch went on smoothly: onto or off an arc tangent to
  /// the segment before (a line-to-line corner is not smooth).
  bool last_switch_smooth() const { return last_switch_smooth_; }

  const Segment& active_segment() const { return path_.segments()[active_].geometry; }
  std::size_t active_index() const { return active_; }
  std::size_t segment_count() const { return path_.segments().size(); }
  bool complete() const { return complete_; }
  const Path& path() const { return path_; }

  /// The curvature of the path ahead of local arc length `s` on the active
  /// segment, up to `distance` m: (distance ahead, curvature) from which each
  /// piece starts, the first at 0.
  std::vector<std::pair<double, double>> curvature_ahead(double s, double distance) const;

 private:
  Path path_;
  double switch_distance_;
  std::size_t active_ = 0;
  bool complete_ = false;
  bool last_switch_smooth_ = false;
};

}  // namespace mpcg::path
