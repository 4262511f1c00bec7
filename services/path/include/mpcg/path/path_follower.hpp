// A mission's lines and the switching from one leg to the next.
#pragma once

#include <cstddef>
#include <vector>

#include "mpcg/path/line.hpp"

namespace mpcg::path {

/// Keeps track of the active line. The vehicle switches to the next line
/// when its along-track position reaches the end of the active line less
/// `switch_distance` (m). The last line is followed beyond its end; the
/// mission counts as complete once the vehicle passes that end.
class PathFollower {
 public:
  /// Throws mpcg::InputError for an empty list or a negative switch distance.
  explicit PathFollower(std::vector<Line> lines, double switch_distance = 0.0);

  /// Updates the active line for the vehicle at `position`; returns true if
  /// it switched to a new line during this call.
  bool update(Point position);

  const Line& active_line() const { return lines_[active_]; }
  std::size_t active_index() const { return active_; }
  std::size_t line_count() const { return lines_.size(); }
  bool complete() const { return complete_; }
  const std::vector<Line>& lines() const { return lines_; }

 private:
  std::vector<Line> lines_;
  double switch_distance_;
  std::size_t active_ = 0;
  bool complete_ = false;
};

}  // namespace mpcg::path
