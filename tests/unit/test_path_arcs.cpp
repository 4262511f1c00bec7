// Paths of lines joined by tangent arcs: the geometry by hand (a square
// corner, a lawnmower's semicircles), the Serret-Frenet frame, refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/path/path.hpp"
#include "support/field_of.hpp"

namespace mpcg::path {
namespace {

constexpr double kTol = 1e-12;

void expect_point(Point actual, double x, double y, double tol = kTol) {
  EXPECT_NEAR(actual.x, x, tol);
  EXPECT_NEAR(actual.y, y, tol);
}

std::string field_of_path(const std::vector<Point>& waypoints, double radius) {
  return test::field_of([&] { Path::from_waypoints(waypoints, radius); });
}

TEST(PathArcs, SquareCornerIsCutByAQuarterCircle) {
  // (0,0) -> (10,0) -> (10,10) with R = 2: the left turn starts 2 m before
  // the corner, at (8, 0), and ends 2 m after it, at (10, 2).
  const Path path = Path::from_waypoints({{0, 0}, {10, 0}, {10, 10}}, 2.0);
  ASSERT_EQ(path.segments().size(), 3u);
  const Segment& arc = path.segments()[1].geometry;
  EXPECT_TRUE(arc.is_arc());
  EXPECT_TRUE(path.segments()[1].turn);
  EXPECT_DOUBLE_EQ(arc.curvature(), 0.5);
  EXPECT_NEAR(arc.length(), kPi, kTol);
  expect_point(arc.start(), 8.0, 0.0);
  expect_point(arc.end(), 10.0, 2.0);
  expect_point(arc.point_at(0.5 * arc.length()), 8.0 + 2.0 * std::sin(kPi / 4),
               2.0 - 2.0 * std::cos(kPi / 4));
  EXPECT_NEAR(arc.heading_at(arc.length()), kPi / 2, kTol);
  EXPECT_NEAR(path.length(), 8.0 + kPi + 8.0, kTol);
  EXPECT_EQ(path.segments()[2].s_start, 8.0 + arc.length());
  EXPECT_EQ(path.segments()[2].leg, 1u);
}

TEST(PathArcs, LawnmowerTurnsOnSemicircles) {
  // 4 legs of 50 m, 10 m apart, R = 5: each 10 m cross leg is two quarter
  // circles that meet (no line left between them).
  const Path path = Path::from_waypoints(lawnmower_waypoints({0, 0}, 0.0, 50.0, 10.0, 4), 5.0);
  ASSERT_EQ(path.segments().size(), 10u);
  int arcs = 0;
  for (std::size_t i = 0; i < path.segments().size(); ++i) {
    const PathSegment& segment = path.segments()[i];
    arcs += segment.geometry.is_arc() ? 1 : 0;
    if (i == 0) continue;
    // Continuous in position and heading.
    const PathSegment& previous = path.segments()[i - 1];
    const Point end = previous.geometry.end();
    expect_point(segment.geometry.start(), end.x, end.y, 1e-9);
    EXPECT_NEAR(wrap_to_pi(segment.geometry.start_heading() -
                           previous.geometry.heading_at(previous.geometry.length())),
                0.0, 1e-12);
    EXPECT_NEAR(segment.s_start, previous.s_start + previous.geometry.length(), 1e-9);
  }
  EXPECT_EQ(arcs, 6);
  EXPECT_NEAR(path.length(), 45.0 + 40.0 + 40.0 + 45.0 + 6 * (5.0 * kPi / 2), 1e-9);
  // The first turn: a semicircle from (45, 0) to (45, 10), centre (45, 5).
  expect_point(path.point_at(45.0 + 5.0 * kPi / 2), 50.0, 5.0, 1e-9);
  expect_point(path.point_at(45.0 + 5.0 * kPi), 45.0, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(path.curvature_at(20.0), 0.0);
  EXPECT_DOUBLE_EQ(path.curvature_at(46.0), 0.2);
  // The second turn is to the right.
  EXPECT_DOUBLE_EQ(path.curvature_at(45.0 + 5.0 * kPi + 40.0 + 1.0), -0.2);
  EXPECT_NEAR(path.heading_at(45.0 + 5.0 * kPi + 20.0), kPi, 1e-12);
}

TEST(PathArcs, FrameOnAnArcInvertsPointAt) {
  for (double curvature : {0.2, -0.2}) {
    const Segment arc = Segment::arc({3.0, -1.0}, 0.7, curvature, 5.0 * kPi / 2);
    for (double s : {0.0, 1.0, 4.0, 7.5}) {
      for (double d : {-2.0, 0.0, 1.5}) {
        const double heading = arc.heading_at(s) + 0.3;
        const LineFrame frame = arc.frame(arc.point_at(s, d), heading);
        EXPECT_NEAR(frame.s, s, 1e-9) << "kappa " << curvature << " s " << s << " d " << d;
        EXPECT_NEAR(frame.d, d, 1e-9);
        EXPECT_NEAR(frame.beta, 0.3, 1e-12);
      }
    }
  }
}

TEST(PathArcs, VehicleInsideALeftTurnIsLeftOfThePath) {
  // Centre of the corner arc of the square corner path: (8, 2); a point 0.5 m
  // nearer the centre than the arc is 0.5 m to the left (d > 0).
  const Path path = Path::from_waypoints({{0, 0}, {10, 0}, {10, 10}}, 2.0);
  const Point inside{8.0 + 1.5 * std::sin(kPi / 4), 2.0 - 1.5 * std::cos(kPi / 4)};
  const LineFrame frame = path.frame_on(1, inside, kPi / 4);
  EXPECT_NEAR(frame.d, 0.5, 1e-12);
  EXPECT_NEAR(frame.s, 8.0 + kPi / 2, 1e-12);
  EXPECT_NEAR(frame.beta, 0.0, 1e-12);
}

TEST(PathArcs, NoRadiusKeepsTheCornersAndThePapersLineFrame) {
  const std::vector<Point> waypoints{{0, 0}, {0, 100}, {20, 100}};
  const Path path = Path::from_waypoints(waypoints, 0.0);
  const std::vector<Line> lines = lines_from_waypoints(waypoints);
  ASSERT_EQ(path.segments().size(), lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_FALSE(path.segments()[i].geometry.is_arc());
    const LineFrame a = path.segments()[i].geometry.frame({3.3, 47.1}, 1.234);
    const LineFrame b = lines[i].frame({3.3, 47.1}, 1.234);
    EXPECT_EQ(a.s, b.s);  // bit for bit: the paper's preset must not move
    EXPECT_EQ(a.d, b.d);
    EXPECT_EQ(a.beta, b.beta);
  }
}

TEST(PathArcs, AReversalKeepsItsCorner) {
  const Path path = Path::from_waypoints({{0, 0}, {10, 0}, {0, 0}}, 3.0);
  ASSERT_EQ(path.segments().size(), 2u);
  EXPECT_FALSE(path.segments()[0].geometry.is_arc());
  EXPECT_NEAR(path.length(), 20.0, kTol);
}

TEST(PathArcs, RefusesARadiusTheLegsCannotHold) {
  // The 10 m cross leg needs 2 x 6 m for its two turns.
  EXPECT_EQ(field_of_path(lawnmower_waypoints({0, 0}, 0.0, 50.0, 10.0, 4), 6.0), "turn-radius");
  EXPECT_EQ(field_of_path({{0, 0}, {10, 0}, {10, 10}}, -1.0), "turn-radius");
  EXPECT_EQ(field_of_path({{0, 0}, {10, 0}, {10, 10}}, std::nan("")), "turn-radius");
  EXPECT_EQ(field_of_path({{0, 0}, {0, 0}}, 1.0), "waypoints");
  EXPECT_EQ(field_of_path({{0, 0}, {10, 0}, {10, 10}}, 10.0), "<no InputError>");  // exactly fits
}

}  // namespace
}  // namespace mpcg::path
