// Straight lines between waypoints and the line-following frame of the paper.
//
// For a line from A to B with heading psi_L = atan2(B - A):
//   t = (cos psi_L, sin psi_L), n = (-sin psi_L, cos psi_L),
//   s = (p - A).t  (along-track), d = (p - A).n  (cross-track, > 0 to the left),
//   beta = wrap_to_pi(psi - psi_L)  in (-pi, pi],
// so that d' = U sin(beta) + nu.n, the paper's model (1).
#pragma once

#include <vector>

namespace mpcg::path {

struct Point {
  double x = 0.0;  ///< m, earth frame
  double y = 0.0;  ///< m, earth frame
};

/// Where a vehicle is relative to a line.
struct LineFrame {
  double s = 0.0;     ///< m, along-track from the line's start
  double d = 0.0;     ///< m, cross-track (left of the line is positive)
  double beta = 0.0;  ///< rad, heading error in (-pi, pi]
};

class Line {
 public:
  /// Throws mpcg::InputError if the points are not finite or coincide.
  Line(Point start, Point end);

  LineFrame frame(Point position, double heading) const;
  /// The point at along-track s and cross-track d.
  Point point_at(double s, double d) const;
  /// Component of an earth-frame velocity along the line normal n.
  double normal_component(double vx, double vy) const;

  const Point& start() const { return start_; }
  const Point& end() const { return end_; }
  double heading() const { return heading_; }
  double length() const { return length_; }

 private:
  Point start_;
  Point end_;
  double heading_;
  double length_;
  double cos_;
  double sin_;
};

/// Consecutive waypoints as lines; repeated waypoints are skipped. Throws
/// mpcg::InputError (field "waypoints") unless there are two distinct ones.
std::vector<Line> lines_from_waypoints(const std::vector<Point>& waypoints);

/// A lawnmower: `legs` parallel legs of `leg_length` m, `spacing` m apart,
/// the first starting at `origin` with heading `heading`, successive legs
/// alternating direction and stepping to the left (spacing > 0) or right.
/// Returns the waypoints (2 per leg; consecutive legs joined by the cross
/// segment between them).
std::vector<Point> lawnmower_waypoints(Point origin, double heading, double leg_length,
                                       double spacing, int legs);

}  // namespace mpcg::path
