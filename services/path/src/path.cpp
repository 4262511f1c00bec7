#include "mpcg/path/path.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::path {

namespace {

// Corners flatter than this need no arc; sharper than pi minus this are
// reversals, whose tangent arc would be infinitely far away.
constexpr double kMinTurn = 1e-9;
constexpr double kMaxTurn = kPi - 1e-6;
// Line pieces shorter than this between two arcs are left out (a lawnmower's
// cross leg of exactly two turn radii: its two quarter circles meet).
constexpr double kMinPieceLength = 1e-9;

double corner_angle(const Line& in, const Line& out) {
  return wrap_to_pi(out.heading() - in.heading());
}

bool has_arc(double angle) {
  return std::abs(angle) > kMinTurn && std::abs(angle) < kMaxTurn;
}

}  // namespace

Segment::Segment(Point start, double heading, double curvature, double length)
    : start_(start), heading_(heading), curvature_(curvature), length_(length) {}

Segment Segment::line(Point start, Point end) {
  return Segment(Line(start, end));
}

Segment::Segment(const Line& line)
    : line_(line),
      start_(line.start()),
      heading_(line.heading()),
      curvature_(0.0),
      length_(line.length()) {}

Segment Segment::arc(Point start, double heading, double curvature, double length) {
  require_finite("arc.start.x", start.x);
  require_finite("arc.start.y", start.y);
  require_finite("arc.heading", heading);
  if (!std::isfinite(curvature) || curvature == 0.0)
    throw InputError("arc.curvature", "must be finite and non-zero");
  require_positive("arc.length", length);
  return Segment(start, heading, curvature, length);
}

double Segment::heading_at(double s) const {
  return line_ ? heading_ : heading_ + curvature_ * s;
}

Point Segment::point_at(double s, double d) const {
  if (line_) return line_->point_at(s, d);
  // The centre is 1/kappa along the start's left normal; the point at s is
  // 1/kappa - d from it, against the normal at s.
  const double radius = 1.0 / curvature_;
  const double psi = heading_at(s);
  const Point centre{start_.x - radius * std::sin(heading_),
                     start_.y + radius * std::cos(heading_)};
  const double along_normal = radius - d;
  return {centre.x + along_normal * std::sin(psi), centre.y - along_normal * std::cos(psi)};
}

LineFrame Segment::frame(Point position, double heading) const {
  if (line_) return line_->frame(position, heading);
  const double radius = 1.0 / curvature_;
  const double side = curvature_ > 0.0 ? 1.0 : -1.0;
  const double wx = position.x - (start_.x - radius * std::sin(heading_));
  const double wy = position.y - (start_.y + radius * std::cos(heading_));
  // The path heading at the nearest circle point: the normal there points
  // from the vehicle to the centre on a left turn, away from it on a right one.
  const double psi = std::atan2(side * wx, -side * wy);
  const double middle = heading_at(0.5 * length_);
  const double s = 0.5 * length_ + wrap_to_pi(psi - middle) / curvature_;
  const double d = radius - side * std::hypot(wx, wy);
  return {s, d, wrap_to_pi(heading - heading_at(s))};
}

Path Path::from_waypoints(const std::vector<Point>& waypoints, double turn_radius) {
  require_non_negative("turn-radius", turn_radius);
  const std::vector<Line> lines = lines_from_waypoints(waypoints);
  // Tangent lengths: how far before and after corner i its arc starts and ends.
  std::vector<double> tangent(lines.size(), 0.0);
  std::vector<double> angle(lines.size(), 0.0);
  for (std::size_t i = 0; turn_radius > 0.0 && i + 1 < lines.size(); ++i) {
    angle[i] = corner_angle(lines[i], lines[i + 1]);
    if (has_arc(angle[i])) tangent[i] = turn_radius * std::tan(0.5 * std::abs(angle[i]));
  }
  Path path;
  path.turn_radius_ = turn_radius;
  double s = 0.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const double before = i > 0 ? tangent[i - 1] : 0.0;
    const double piece = line.length() - before - tangent[i];
    if (piece < -kMinPieceLength) {
      throw InputError("turn-radius", "a radius of " + std::to_string(turn_radius) + " m needs " +
                                          std::to_string(before + tangent[i]) +
                                          " m of waypoint leg " + std::to_string(i) +
                                          " for its turns; the leg is " +
                                          std::to_string(line.length()) + " m");
    }
    if (piece > kMinPieceLength) {
      // An untrimmed line keeps its own geometry, bit for bit.
      const Segment geometry =
          before == 0.0 && tangent[i] == 0.0
              ? Segment(line)
              : Segment::line(line.point_at(before, 0.0), line.point_at(before + piece, 0.0));
      path.segments_.push_back({geometry, s, i, false});
      s += piece;
    }
    if (tangent[i] > 0.0) {
      const double curvature = (angle[i] > 0.0 ? 1.0 : -1.0) / turn_radius;
      const double length = turn_radius * std::abs(angle[i]);
      path.segments_.push_back({Segment::arc(line.point_at(line.length() - tangent[i], 0.0),
                                             line.heading(), curvature, length),
                                s, i, true});
      s += length;
    }
  }
  return path;
}

Path Path::from_lines(const std::vector<Line>& lines) {
  if (lines.empty()) throw InputError("waypoints", "need at least two distinct waypoints");
  Path path;
  double s = 0.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    path.segments_.push_back({Segment(lines[i]), s, i, false});
    s += lines[i].length();
  }
  return path;
}

double Path::length() const {
  const PathSegment& last = segments_.back();
  return last.s_start + last.geometry.length();
}

std::size_t Path::segment_at(double s) const {
  const auto after = std::upper_bound(
      segments_.begin(), segments_.end(), s,
      [](double value, const PathSegment& segment) { return value < segment.s_start; });
  return after == segments_.begin() ? 0 : static_cast<std::size_t>(after - segments_.begin()) - 1;
}

double Path::curvature_at(double s) const {
  return segments_[segment_at(s)].geometry.curvature();
}

double Path::heading_at(double s) const {
  const PathSegment& segment = segments_[segment_at(s)];
  return segment.geometry.heading_at(s - segment.s_start);
}

Point Path::point_at(double s, double d) const {
  const PathSegment& segment = segments_[segment_at(s)];
  return segment.geometry.point_at(s - segment.s_start, d);
}

LineFrame Path::frame_on(std::size_t index, Point position, double heading) const {
  const PathSegment& segment = segments_.at(index);
  LineFrame frame = segment.geometry.frame(position, heading);
  frame.s += segment.s_start;
  return frame;
}

void require_flyable_turns(const std::string& field, double turn_radius, double speed,
                           double r_max) {
  if (turn_radius <= 0.0 || turn_radius * r_max >= speed) return;
  throw InputError(field, "a radius of " + std::to_string(turn_radius) + " m needs a yaw rate of " +
                              std::to_string(rad_to_deg(speed / turn_radius)) + " deg/s at " +
                              std::to_string(speed) + " m/s over ground; the bound is " +
                              std::to_string(rad_to_deg(r_max)) + " deg/s");
}

std::vector<std::vector<Point>> polylines(const Path& path, double arc_step) {
  std::vector<std::vector<Point>> out;
  for (const PathSegment& segment : path.segments()) {
    const Segment& g = segment.geometry;
    const double turned = std::abs(g.curvature()) * g.length();
    const int steps = g.is_arc() ? std::max(2, static_cast<int>(std::ceil(turned / arc_step))) : 1;
    std::vector<Point> line;
    for (int i = 0; i <= steps; ++i) line.push_back(g.point_at(g.length() * i / steps));
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace mpcg::path
