#include "mpcg/path/line.hpp"

#include <cmath>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::path {

namespace {
// Waypoints closer than this are one waypoint: a line needs a direction.
constexpr double kMinLineLength = 1e-6;

bool same_point(Point a, Point b) {
  return std::hypot(b.x - a.x, b.y - a.y) < kMinLineLength;
}
}  // namespace

Line::Line(Point start, Point end) : start_(start), end_(end) {
  require_finite("line.start.x", start.x);
  require_finite("line.start.y", start.y);
  require_finite("line.end.x", end.x);
  require_finite("line.end.y", end.y);
  if (same_point(start, end)) throw InputError("line", "start and end coincide");
  heading_ = std::atan2(end.y - start.y, end.x - start.x);
  length_ = std::hypot(end.x - start.x, end.y - start.y);
  // Finite points can still be an infinite distance apart (1e308 and
  // -1e308): guidance would measure d and s against an infinite line.
  if (!std::isfinite(length_)) throw InputError("line", "start and end too far apart");
  cos_ = std::cos(heading_);
  sin_ = std::sin(heading_);
}

LineFrame Line::frame(Point position, double heading) const {
  const double dx = position.x - start_.x;
  const double dy = position.y - start_.y;
  return {dx * cos_ + dy * sin_, -dx * sin_ + dy * cos_, wrap_to_pi(heading - heading_)};
}

Point Line::point_at(double s, double d) const {
  return {start_.x + s * cos_ - d * sin_, start_.y + s * sin_ + d * cos_};
}

double Line::normal_component(double vx, double vy) const {
  return -vx * sin_ + vy * cos_;
}

std::vector<Line> lines_from_waypoints(const std::vector<Point>& waypoints) {
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    require_finite("waypoints[" + std::to_string(i) + "].x", waypoints[i].x);
    require_finite("waypoints[" + std::to_string(i) + "].y", waypoints[i].y);
  }
  std::vector<Line> lines;
  for (std::size_t i = 1, from = 0; i < waypoints.size(); ++i) {
    if (same_point(waypoints[from], waypoints[i])) continue;
    const double dx = waypoints[i].x - waypoints[from].x, dy = waypoints[i].y - waypoints[from].y;
    if (!std::isfinite(std::hypot(dx, dy))) {
      throw InputError(
          "waypoints[" + std::to_string(i) + "]",
          "too far from waypoints[" + std::to_string(from) + "]: the distance overflows a double");
    }
    lines.emplace_back(waypoints[from], waypoints[i]);
    from = i;
  }
  if (lines.empty()) throw InputError("waypoints", "need at least two distinct waypoints");
  return lines;
}

std::vector<Point> lawnmower_waypoints(Point origin, double heading, double leg_length,
                                       double spacing, int legs) {
  require_finite("lawnmower.origin.x", origin.x);
  require_finite("lawnmower.origin.y", origin.y);
  require_finite("lawnmower.heading", heading);
  require_positive("lawnmower.leg_length", leg_length);
  require_finite("lawnmower.spacing", spacing);
  if (spacing == 0.0) throw InputError("lawnmower.spacing", "must not be 0");
  if (legs < 1) throw InputError("lawnmower.legs", "must be >= 1");
  const double tx = std::cos(heading), ty = std::sin(heading);
  const double nx = -ty, ny = tx;
  std::vector<Point> points;
  for (int leg = 0; leg < legs; ++leg) {
    const double offset = spacing * leg;
    const bool forward = leg % 2 == 0;
    const double s_begin = forward ? 0.0 : leg_length;
    const double s_end = forward ? leg_length : 0.0;
    points.push_back(
        {origin.x + s_begin * tx + offset * nx, origin.y + s_begin * ty + offset * ny});
    points.push_back({origin.x + s_end * tx + offset * nx, origin.y + s_end * ty + offset * ny});
  }
  return points;
}

}  // namespace mpcg::path
