// Which line a vehicle follows when guidance (re)starts mid-mission.
#pragma once

#include <cstddef>
#include <vector>

#include "mpcg/path/line.hpp"

namespace mpcg::guidance_service {

/// The line, among lines[first..], whose segment is nearest to `position`;
/// ties (within 1 mm) go to the earlier line, so a vehicle at a corner takes
/// the line it has not finished yet and the leg-switching rule moves it on if
/// it has. A vehicle at the start of a fresh mission is nearest to line 0.
std::size_t nearest_line(const std::vector<path::Line>& lines, path::Point position,
                         std::size_t first = 0);

/// Distance from `position` to the segment of `line`.
double distance_to_segment(const path::Line& line, path::Point position);

}  // namespace mpcg::guidance_service
