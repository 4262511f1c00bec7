#include <gtest/gtest.h>

#include "mpcg/common/angles.hpp"

namespace mpcg {
namespace {

TEST(WrapToPi, LeavesAnglesInsideTheRangeAlone) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_to_pi(1.0), 1.0);
  EXPECT_DOUBLE_EQ(wrap_to_pi(-3.0), -3.0);
}

TEST(WrapToPi, FoldsWholeTurns) {
  EXPECT_NEAR(wrap_to_pi(2.0 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_to_pi(-4.0 * kPi - 0.5), -0.5, 1e-12);
  EXPECT_NEAR(wrap_to_pi(7.0), 7.0 - 2.0 * kPi, 1e-12);
}

// The boundary belongs to +pi: a vehicle pointing exactly backwards has
// beta = +pi, whichever way the difference was formed.
TEST(WrapToPi, TheBoundaryIsPlusPi) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_to_pi(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_to_pi(3.0 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_to_pi(3.0 * kPi / 2.0 - kPi / 2.0), kPi);
  EXPECT_DOUBLE_EQ(wrap_to_pi(-kPi / 2.0 - kPi / 2.0), kPi);
  // Just inside the range, -pi + 1e-6 stays negative.
  EXPECT_NEAR(wrap_to_pi(-kPi + 1e-6), -kPi + 1e-6, 1e-15);
}

TEST(Degrees, RoundTrip) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(20.0)), 20.0, 1e-12);
}

}  // namespace
}  // namespace mpcg
