// A mission path of straight lines joined by circular arcs, parametrised by
// arc length, and the Serret-Frenet frame of a vehicle on it.
//
// Every segment has a start point, a start heading psi0, a curvature kappa
// (0 on a line, +1/R turning left, -1/R turning right) and a length. At arc
// length s along a segment the path heading is psi(s) = psi0 + kappa s, the
// left normal n(s) = (-sin psi(s), cos psi(s)), and the point at cross-track
// d is P(s) + d n(s). With d > 0 to the left and beta = wrap(psi - psi(s)),
// a vehicle at surge U in a current nu moves as
//   s' = (U cos beta + nu.t) / (1 - kappa d),  d' = U sin beta + nu.n,
//   beta' = r - kappa s',
// which is the paper's line model (1) when kappa = 0.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/path/line.hpp"

namespace mpcg::path {

/// One line or circular arc of a path.
class Segment {
 public:
  /// The segment along `line`, with its geometry bit for bit.
  explicit Segment(const Line& line);
  /// The line from `start` to `end`. Throws mpcg::InputError if they coincide.
  static Segment line(Point start, Point end);
  /// The arc leaving `start` with heading `heading`, of curvature `curvature`
  /// (1/m, != 0) and `length` (m, > 0).
  static Segment arc(Point start, double heading, double curvature, double length);

  double length() const { return length_; }
  double curvature() const { return curvature_; }
  bool is_arc() const { return curvature_ != 0.0; }
  const Point& start() const { return start_; }
  double start_heading() const { return heading_; }

  /// The path heading at local arc length s (beyond the ends, the segment's
  /// line or circle continued).
  double heading_at(double s) const;
  /// The point at local arc length s and cross-track d.
  Point point_at(double s, double d = 0.0) const;
  Point end() const { return point_at(length_); }
  /// The vehicle's frame on this segment: s local, from the nearest point of
  /// the line, or of the circle within half a turn of the arc's middle.
  LineFrame frame(Point position, double heading) const;

 private:
  Segment(Point start, double heading, double curvature, double length);

  std::optional<Line> line_;  ///< a line segment's geometry (the frame of the paper)
  Point start_;
  double heading_;
  double curvature_;
  double length_;
};

/// A segment and where it lies in its mission.
struct PathSegment {
  Segment geometry;
  double s_start = 0.0;  ///< m, arc length of the path at the segment's start
  std::size_t leg = 0;   ///< the waypoint leg (line i from waypoint i to i+1) it belongs to
  bool turn = false;     ///< an arc joining leg `leg` to leg `leg + 1`
};

/// Waypoints as lines joined by tangent arcs of one turn radius.
class Path {
 public:
  /// The lines between consecutive distinct waypoints, each corner cut by
  /// the arc of radius `turn_radius` (m) tangent to both lines; 0 keeps the
  /// corners (the lines alone, as lines_from_waypoints). Throws
  /// mpcg::InputError naming "turn-radius" when it is negative, not finite,
  /// or too large for a leg to hold its corners' arcs, and "waypoints" as
  /// lines_from_waypoints does. A reversal (a 180 degree corner) keeps its
  /// corner.
  static Path from_waypoints(const std::vector<Point>& waypoints, double turn_radius);
  /// The lines as they are, segment i = line i. Throws mpcg::InputError
  /// ("waypoints") for an empty list.
  static Path from_lines(const std::vector<Line>& lines);

  const std::vector<PathSegment>& segments() const { return segments_; }
  double length() const;
  double turn_radius() const { return turn_radius_; }

  /// The segment holding path arc length s (the first for s < 0, the last
  /// beyond the end).
  std::size_t segment_at(double s) const;
  /// Curvature and heading of the path at arc length s.
  double curvature_at(double s) const;
  double heading_at(double s) const;
  Point point_at(double s, double d = 0.0) const;
  /// The vehicle's frame on segment `index`, with s measured along the whole
  /// path.
  LineFrame frame_on(std::size_t index, Point position, double heading) const;

 private:
  Path() = default;

  std::vector<PathSegment> segments_;
  double turn_radius_ = 0.0;
};

/// Throws mpcg::InputError(field) if arcs of `turn_radius` (m; 0: none) need
/// more than `r_max` (rad/s) at `speed` (m/s over ground: the surge plus the
/// current at worst), i.e. turn_radius < speed / r_max: a tighter arc would
/// have the guidance saturate on every turn.
void require_flyable_turns(const std::string& field, double turn_radius, double speed,
                           double r_max);

/// The path for drawing: one polyline per segment, in order (a line's two
/// ends; an arc's points at most `arc_step` rad of turn apart, both ends
/// included).
std::vector<std::vector<Point>> polylines(const Path& path, double arc_step);

}  // namespace mpcg::path
