// Which line (or segment of a path with arcs) a vehicle follows when guidance
// (re)starts mid-mission.
#pragma once

#include <cstddef>
#include <vector>

#include "mpcg/path/line.hpp"
#include "mpcg/path/path.hpp"
#include "mpcg/path/path_follower.hpp"

namespace mpcg::guidance_service {

/// The line, among lines[first..], whose segment is nearest to `position`;
/// ties (within 1 mm) go to the earlier line, so a vehicle at a corner takes
/// the line it has not finished yet and the leg-switching rule moves it on if
/// it has. A vehicle at the start of a fresh mission is nearest to line 0.
std::size_t nearest_line(const std::vector<path::Line>& lines, path::Point position,
                         std::size_t first = 0);

/// The same over a path's segments, lines and arcs (the same tie rule).
std::size_t nearest_segment(const path::Path& path, path::Point position);

/// Distance from `position` to the segment of `line`.
double distance_to_segment(const path::Line& line, path::Point position);
/// Distance from `position` to a path segment (a line's piece or an arc).
double distance_to_segment(const path::Segment& segment, path::Point position);

/// A follower of `path` whose active segment is `segment` (or the last one):
/// guidance resumed mid-mission follows the whole path from there, so the
/// segment indices it reports are the mission's.
path::PathFollower follower_from(const path::Path& path, double switch_distance,
                                 std::size_t segment);

}  // namespace mpcg::guidance_service
