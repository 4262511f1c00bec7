#include "mpcg/guidance_service/resume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpcg::guidance_service {

double distance_to_segment(const path::Line& line, path::Point position) {
  const path::LineFrame frame = line.frame(position, 0.0);
  const double s = std::clamp(frame.s, 0.0, line.length());
  const path::Point nearest = line.point_at(s, 0.0);
  return std::hypot(position.x - nearest.x, position.y - nearest.y);
}

std::size_t nearest_line(const std::vector<path::Line>& lines, path::Point position,
                         std::size_t first) {
  constexpr double kTie = 1e-3;  // m
  std::size_t best = std::min(first, lines.empty() ? 0 : lines.size() - 1);
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = best; i < lines.size(); ++i) {
    const double distance = distance_to_segment(lines[i], position);
    if (distance < best_distance - kTie) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace mpcg::guidance_service
