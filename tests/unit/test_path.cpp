#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/path/path_follower.hpp"
#include "support/field_of.hpp"

namespace mpcg::path {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using mpcg::test::field_of;

// ------------------------------------------------------------------ Line

// The paper's scenario: a line through the origin along the earth y axis.
TEST(Line, PaperLineFrameByHand) {
  const Line line({0.0, 0.0}, {0.0, 100.0});
  EXPECT_DOUBLE_EQ(line.heading(), kPi / 2.0);
  EXPECT_DOUBLE_EQ(line.length(), 100.0);
  // t = (0, 1), n = (-1, 0): a point at x = -5 is 5 m to the left.
  const LineFrame f = line.frame({-5.0, 2.0}, kPi / 2.0);
  EXPECT_NEAR(f.s, 2.0, 1e-12);
  EXPECT_NEAR(f.d, 5.0, 1e-12);
  EXPECT_NEAR(f.beta, 0.0, 1e-15);
  const LineFrame right = line.frame({3.0, -4.0}, kPi / 2.0 + 0.25);
  EXPECT_NEAR(right.s, -4.0, 1e-12);
  EXPECT_NEAR(right.d, -3.0, 1e-12);
  EXPECT_NEAR(right.beta, 0.25, 1e-12);
}

TEST(Line, ReversedHeadingOnThePaperLineIsPlusPiExactly) {
  const Line line({0.0, 0.0}, {0.0, 100.0});
  EXPECT_EQ(line.frame({0.0, 0.0}, 3.0 * kPi / 2.0).beta, kPi);
  EXPECT_EQ(line.frame({0.0, 0.0}, -kPi / 2.0).beta, kPi);
  // Two more turns: rounding moves it off pi, but it stays on the + side.
  const double turned = line.frame({0.0, 0.0}, 3.0 * kPi / 2.0 + 4.0 * kPi).beta;
  EXPECT_NEAR(turned, kPi, 1e-12);
  EXPECT_GT(turned, 0.0);
  // Just past the boundary the sign flips.
  EXPECT_NEAR(line.frame({0.0, 0.0}, 3.0 * kPi / 2.0 + 1e-3).beta, -kPi + 1e-3, 1e-12);
  EXPECT_NEAR(line.frame({0.0, 0.0}, 3.0 * kPi / 2.0 - 1e-3).beta, kPi - 1e-3, 1e-12);
}

TEST(Line, DiagonalLineFrameByHand) {
  // Heading atan2(4, 3): t = (0.6, 0.8), n = (-0.8, 0.6), length 5.
  const Line line({1.0, 1.0}, {4.0, 5.0});
  EXPECT_NEAR(line.heading(), std::atan2(4.0, 3.0), 1e-15);
  EXPECT_NEAR(line.length(), 5.0, 1e-14);
  // (1, 1) + 2 t + 3 n = (-0.2, 4.4).
  const LineFrame f = line.frame({-0.2, 4.4}, line.heading() + 0.3);
  EXPECT_NEAR(f.s, 2.0, 1e-12);
  EXPECT_NEAR(f.d, 3.0, 1e-12);
  EXPECT_NEAR(f.beta, 0.3, 1e-12);
  EXPECT_NEAR(line.frame({-0.2, 4.4}, line.heading() - 0.3 + 2.0 * kPi).beta, -0.3, 1e-12);
  // The end point: s = length, d = 0.
  const LineFrame end = line.frame({4.0, 5.0}, 0.0);
  EXPECT_NEAR(end.s, 5.0, 1e-12);
  EXPECT_NEAR(end.d, 0.0, 1e-12);
}

TEST(Line, PointAtIsTheInverseOfFrame) {
  const Line line({-3.0, 7.0}, {12.0, -1.0});
  for (double s : {-4.0, 0.0, 2.5, 17.0}) {
    for (double d : {-6.0, 0.0, 0.1, 9.0}) {
      const Point p = line.point_at(s, d);
      const LineFrame f = line.frame(p, 0.0);
      EXPECT_NEAR(f.s, s, 1e-12);
      EXPECT_NEAR(f.d, d, 1e-12);
    }
  }
  const Point start = line.point_at(0.0, 0.0);
  EXPECT_NEAR(start.x, -3.0, 1e-12);
  EXPECT_NEAR(start.y, 7.0, 1e-12);
  const Point end = line.point_at(line.length(), 0.0);
  EXPECT_NEAR(end.x, 12.0, 1e-12);
  EXPECT_NEAR(end.y, -1.0, 1e-12);
  const Line paper({0.0, 0.0}, {0.0, 100.0});
  const Point left = paper.point_at(2.0, 5.0);
  EXPECT_NEAR(left.x, -5.0, 1e-12);
  EXPECT_NEAR(left.y, 2.0, 1e-12);
}

TEST(Line, NormalComponentOfAVelocity) {
  // The paper's current (0.2, 0) across the line of heading pi/2 pushes the
  // vehicle to the right: d' gets -0.2 m/s.
  const Line paper({0.0, 0.0}, {0.0, 100.0});
  EXPECT_NEAR(paper.normal_component(0.2, 0.0), -0.2, 1e-15);
  EXPECT_NEAR(paper.normal_component(0.0, 0.7), 0.0, 1e-15);
  const Line diagonal({1.0, 1.0}, {4.0, 5.0});  // n = (-0.8, 0.6)
  EXPECT_NEAR(diagonal.normal_component(1.0, 2.0), -0.8 + 1.2, 1e-15);
}

TEST(Line, RefusesCoincidentOrNonFinitePoints) {
  EXPECT_EQ(field_of([] { Line({1.0, 1.0}, {1.0, 1.0}); }), "line");
  EXPECT_EQ(field_of([] { Line({kNaN, 0.0}, {1.0, 1.0}); }), "line.start.x");
  EXPECT_EQ(field_of([] { Line({0.0, 0.0}, {1.0, kNaN}); }), "line.end.y");
}

// Found by fuzz_message_checks: finite ends whose distance overflows gave a
// line of infinite length.
TEST(Line, RefusesEndsWhoseDistanceOverflows) {
  constexpr double kHuge = 1e308;
  EXPECT_EQ(field_of([] { Line({-kHuge, 0.0}, {kHuge, 0.0}); }), "line");
  EXPECT_EQ(field_of([] { Line({0.0, -kHuge}, {0.0, kHuge}); }), "line");
  const Line far({-1e307, 0.0}, {1e307, 0.0});  // still finite
  EXPECT_DOUBLE_EQ(far.length(), 2e307);
}

// ----------------------------------------------------- lines_from_waypoints

TEST(LinesFromWaypoints, SkipsRepeatedWaypoints) {
  const std::vector<Line> lines = lines_from_waypoints(
      {{0.0, 0.0}, {0.0, 0.0}, {10.0, 0.0}, {10.0, 0.0}, {10.0, 1e-9}, {10.0, 5.0}, {10.0, 5.0}});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_DOUBLE_EQ(lines[0].start().x, 0.0);
  EXPECT_DOUBLE_EQ(lines[0].end().x, 10.0);
  EXPECT_DOUBLE_EQ(lines[0].length(), 10.0);
  EXPECT_DOUBLE_EQ(lines[0].heading(), 0.0);
  EXPECT_DOUBLE_EQ(lines[1].start().x, 10.0);
  EXPECT_DOUBLE_EQ(lines[1].start().y, 0.0);
  EXPECT_DOUBLE_EQ(lines[1].end().y, 5.0);
  EXPECT_NEAR(lines[1].heading(), kPi / 2.0, 1e-15);
}

TEST(LinesFromWaypoints, ConsecutiveWaypointsMakeConsecutiveLines) {
  const std::vector<Line> lines = lines_from_waypoints({{0.0, 0.0}, {3.0, 4.0}, {3.0, -1.0}});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NEAR(lines[0].length(), 5.0, 1e-14);
  EXPECT_NEAR(lines[1].length(), 5.0, 1e-14);
  EXPECT_NEAR(lines[1].heading(), -kPi / 2.0, 1e-15);
}

TEST(LinesFromWaypoints, FewerThanTwoDistinctWaypointsAreRefused) {
  EXPECT_EQ(field_of([] { lines_from_waypoints({}); }), "waypoints");
  EXPECT_EQ(field_of([] { lines_from_waypoints({{1.0, 2.0}}); }), "waypoints");
  EXPECT_EQ(field_of([] {
              lines_from_waypoints({{1.0, 2.0}, {1.0, 2.0}, {1.0, 2.0}});
            }),
            "waypoints");
  EXPECT_EQ(field_of([] { lines_from_waypoints({{1.0, 2.0}, {1.0, 2.0 + 1e-9}}); }), "waypoints");
  EXPECT_THROW(lines_from_waypoints({{1.0, 2.0}}), InputError);
}

TEST(LinesFromWaypoints, NonFiniteWaypointIsRefusedByIndex) {
  EXPECT_EQ(field_of([] { lines_from_waypoints({{0.0, 0.0}, {kNaN, 1.0}}); }), "waypoints[1].x");
  EXPECT_EQ(field_of([] {
              lines_from_waypoints({{0.0, 0.0}, {1.0, 1.0}, {2.0, kNaN}});
            }),
            "waypoints[2].y");
}

TEST(LinesFromWaypoints, WaypointsTooFarApartAreRefusedByIndex) {
  EXPECT_EQ(field_of([] {
              lines_from_waypoints({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1e308}, {1.0, -1e308}});
            }),
            "waypoints[3]");
}

// ---------------------------------------------------------------- lawnmower

TEST(Lawnmower, FourLegsOfTwentyMetresFiveApart) {
  const std::vector<Point> w = lawnmower_waypoints({0.0, 0.0}, 0.0, 20.0, 5.0, 4);
  const std::vector<Point> expected = {{0.0, 0.0},  {20.0, 0.0},  {20.0, 5.0},  {0.0, 5.0},
                                       {0.0, 10.0}, {20.0, 10.0}, {20.0, 15.0}, {0.0, 15.0}};
  ASSERT_EQ(w.size(), expected.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(w[i].x, expected[i].x, 1e-12) << i;
    EXPECT_NEAR(w[i].y, expected[i].y, 1e-12) << i;
  }
  // As lines: legs of 20 m alternating direction, joined by 5 m cross segments.
  const std::vector<Line> lines = lines_from_waypoints(w);
  ASSERT_EQ(lines.size(), 7u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i % 2 == 0) {
      EXPECT_NEAR(lines[i].length(), 20.0, 1e-12) << i;
      EXPECT_NEAR(std::cos(lines[i].heading()), i % 4 == 0 ? 1.0 : -1.0, 1e-12) << i;
    } else {
      EXPECT_NEAR(lines[i].length(), 5.0, 1e-12) << i;
      EXPECT_NEAR(lines[i].heading(), kPi / 2.0, 1e-12) << i;
    }
  }
}

TEST(Lawnmower, RotatedOffsetAndToTheRight) {
  // Heading pi/2 from (1, 2): legs along +y, stepping right (spacing < 0)
  // means towards +x.
  const std::vector<Point> w = lawnmower_waypoints({1.0, 2.0}, kPi / 2.0, 20.0, -5.0, 2);
  ASSERT_EQ(w.size(), 4u);
  const std::vector<Point> expected = {{1.0, 2.0}, {1.0, 22.0}, {6.0, 22.0}, {6.0, 2.0}};
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(w[i].x, expected[i].x, 1e-12) << i;
    EXPECT_NEAR(w[i].y, expected[i].y, 1e-12) << i;
  }
  const std::vector<Point> one = lawnmower_waypoints({0.0, 0.0}, 0.0, 7.0, 1.0, 1);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_NEAR(one[1].x, 7.0, 1e-12);
}

TEST(Lawnmower, BadParametersAreRefused) {
  EXPECT_EQ(field_of([] {
              lawnmower_waypoints({0.0, 0.0}, 0.0, 0.0, 5.0, 4);
            }),
            "lawnmower.leg_length");
  EXPECT_EQ(field_of([] {
              lawnmower_waypoints({0.0, 0.0}, 0.0, -20.0, 5.0, 4);
            }),
            "lawnmower.leg_length");
  EXPECT_EQ(field_of([] {
              lawnmower_waypoints({0.0, 0.0}, 0.0, 20.0, 0.0, 4);
            }),
            "lawnmower.spacing");
  EXPECT_EQ(field_of([] {
              lawnmower_waypoints({0.0, 0.0}, 0.0, 20.0, kNaN, 4);
            }),
            "lawnmower.spacing");
  EXPECT_EQ(field_of([] { lawnmower_waypoints({0.0, 0.0}, 0.0, 20.0, 5.0, 0); }), "lawnmower.legs");
  EXPECT_EQ(field_of([] {
              lawnmower_waypoints({0.0, 0.0}, kNaN, 20.0, 5.0, 4);
            }),
            "lawnmower.heading");
  EXPECT_EQ(field_of([] {
              lawnmower_waypoints({kNaN, 0.0}, 0.0, 20.0, 5.0, 4);
            }),
            "lawnmower.origin.x");
}

// ------------------------------------------------------------ PathFollower

TEST(PathFollower, SwitchesAtTheEndOfALeg) {
  PathFollower follower(lines_from_waypoints(lawnmower_waypoints({0.0, 0.0}, 0.0, 20.0, 5.0, 4)));
  EXPECT_EQ(follower.segment_count(), 7u);
  EXPECT_EQ(follower.active_index(), 0u);
  EXPECT_FALSE(follower.update({0.0, 0.0}));
  EXPECT_FALSE(follower.update({19.99, 0.3}));
  EXPECT_EQ(follower.active_index(), 0u);
  EXPECT_TRUE(follower.update({20.0, 0.3}));  // s = 20 = length
  EXPECT_EQ(follower.active_index(), 1u);
  EXPECT_NEAR(follower.active_segment().start_heading(), kPi / 2.0, 1e-12);
  EXPECT_FALSE(follower.update({20.0, 0.4}));  // no further switch
  EXPECT_EQ(follower.active_index(), 1u);
  EXPECT_FALSE(follower.complete());
  // An overshoot beyond the end of a leg switches too.
  EXPECT_TRUE(follower.update({20.5, 5.6}));
  EXPECT_EQ(follower.active_index(), 2u);
}

TEST(PathFollower, SwitchDistanceSwitchesEarlier) {
  PathFollower follower(lines_from_waypoints({{0.0, 0.0}, {20.0, 0.0}, {20.0, 20.0}}), 2.0);
  EXPECT_FALSE(follower.update({17.9, 0.0}));
  EXPECT_EQ(follower.active_index(), 0u);
  EXPECT_TRUE(follower.update({18.0, -1.0}));  // s = 18 = 20 - 2
  EXPECT_EQ(follower.active_index(), 1u);
  // The last line: within the switch distance of its end, but not past it.
  EXPECT_FALSE(follower.update({20.0, 18.5}));
  EXPECT_EQ(follower.active_index(), 1u);
  EXPECT_FALSE(follower.complete());
  EXPECT_FALSE(follower.update({20.0, 20.5}));
  EXPECT_TRUE(follower.complete());
}

TEST(PathFollower, PassesSeveralShortLegsInOneUpdate) {
  PathFollower follower(
      lines_from_waypoints({{0.0, 0.0}, {10.0, 0.0}, {11.0, 0.0}, {12.0, 0.0}, {30.0, 0.0}}));
  ASSERT_EQ(follower.segment_count(), 4u);
  EXPECT_TRUE(follower.update({12.5, 0.2}));
  EXPECT_EQ(follower.active_index(), 3u);
  EXPECT_FALSE(follower.complete());
  EXPECT_NEAR(follower.active_segment().start().x, 12.0, 1e-12);
}

TEST(PathFollower, MarksCompleteOnTheLastLineAndStaysOnIt) {
  PathFollower follower(lines_from_waypoints({{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}}));
  EXPECT_TRUE(follower.update({10.0, 0.0}));
  EXPECT_FALSE(follower.complete());
  EXPECT_FALSE(follower.update({10.0, 9.0}));
  EXPECT_FALSE(follower.complete());
  EXPECT_FALSE(follower.update({10.0, 10.0}));
  EXPECT_TRUE(follower.complete());
  EXPECT_EQ(follower.active_index(), 1u);
  // Followed beyond its end; complete stays set even if the vehicle falls back.
  EXPECT_FALSE(follower.update({10.0, 14.0}));
  EXPECT_FALSE(follower.update({10.0, 5.0}));
  EXPECT_TRUE(follower.complete());
  EXPECT_EQ(follower.active_index(), 1u);
}

TEST(PathFollower, JumpingPastEveryLineCompletesTheMission) {
  PathFollower follower(lines_from_waypoints({{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}}));
  EXPECT_TRUE(follower.update({5.0, 0.0}));
  EXPECT_EQ(follower.active_index(), 2u);
  EXPECT_TRUE(follower.complete());
}

TEST(PathFollower, RefusesNoLinesAndANegativeSwitchDistance) {
  EXPECT_EQ(field_of([] { PathFollower follower(std::vector<Line>{}); }), "waypoints");
  EXPECT_EQ(field_of([] {
              PathFollower follower(lines_from_waypoints({{0.0, 0.0}, {1.0, 0.0}}), -1.0);
            }),
            "switch_distance");
  EXPECT_EQ(field_of([] {
              PathFollower follower(lines_from_waypoints({{0.0, 0.0}, {1.0, 0.0}}), kNaN);
            }),
            "switch_distance");
}

}  // namespace
}  // namespace mpcg::path
