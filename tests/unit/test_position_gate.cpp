// The position gate on hand-computed positions: reach = tolerance +
// max_speed * elapsed (10 m + 5 m/s by default).
#include <gtest/gtest.h>

#include "mpcg/navigation/position_gate.hpp"
#include "support/field_of.hpp"

namespace mpcg::navigation {
namespace {

using Verdict = PositionGate::Verdict;

TEST(PositionGate, AJumpBeyondReachIsRefusedAndTheTrackGoesOn) {
  PositionGate gate;
  EXPECT_EQ(gate.judge(0.0, 0.0, 0.0), Verdict::kAccepted);  // the first: nothing to judge by
  EXPECT_EQ(gate.judge(0.2, 0.0, 0.4), Verdict::kAccepted);
  // 890 m 0.4 s later: reach 10 + 5 * 0.4 = 12 m.
  EXPECT_EQ(gate.judge(890.2, 0.0, 0.4), Verdict::kRefused);
  EXPECT_NEAR(gate.last_distance(), 890.0, 1e-9);
  EXPECT_NEAR(gate.last_reach(), 12.0, 1e-9);
  // The next true sample, 0.8 s after the last accepted one: reach 14 m.
  EXPECT_EQ(gate.judge(0.6, 0.0, 0.4), Verdict::kAccepted);
  EXPECT_NEAR(gate.last_distance(), 0.4, 1e-9);
  EXPECT_NEAR(gate.last_reach(), 14.0, 1e-9);
  // At the edge: 11.99 m in 0.4 s is within reach, 12.02 m is not.
  EXPECT_EQ(gate.judge(12.59, 0.0, 0.4), Verdict::kAccepted);
  EXPECT_EQ(gate.judge(24.61, 0.0, 0.4), Verdict::kRefused);
}

TEST(PositionGate, AMoveConfirmedByConsecutiveSamplesIsTaken) {
  PositionGate gate;  // confirm_samples 8
  gate.judge(0.0, 0.0, 0.0);
  for (int k = 1; k < 8; ++k) {
    EXPECT_EQ(gate.judge(500.0 + 0.1 * k, 0.0, 0.125), Verdict::kRefused) << k;
  }
  EXPECT_EQ(gate.judge(500.8, 0.0, 0.125), Verdict::kMoved);
  // From there on the new place is the track.
  EXPECT_EQ(gate.judge(500.9, 0.0, 0.125), Verdict::kAccepted);
  EXPECT_NEAR(gate.last_distance(), 0.1, 1e-9);
}

TEST(PositionGate, ScatteredOutliersNeverConfirmAMove) {
  PositionGate gate;
  gate.judge(0.0, 0.0, 0.0);
  // Far away each time, but each far from the one before too.
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(gate.judge(k % 2 ? 900.0 : -900.0, 0.0, 0.125), Verdict::kRefused) << k;
  }
}

TEST(PositionGate, ResetAcceptsTheNextPosition) {
  PositionGate gate;
  gate.judge(0.0, 0.0, 0.0);
  EXPECT_EQ(gate.judge(1000.0, 0.0, 0.125), Verdict::kRefused);
  gate.reset();
  EXPECT_EQ(gate.judge(1000.0, 0.0, 0.125), Verdict::kAccepted);
}

TEST(PositionGate, BadSettingsAreNamed) {
  const auto field = [](PositionGateSettings s) {
    return test::field_of([&] { validate(s, "position_gate."); });
  };
  EXPECT_EQ(field({0.0, 10.0, 8}), "position_gate.max_speed");
  EXPECT_EQ(field({101.0, 10.0, 8}), "position_gate.max_speed");
  EXPECT_EQ(field({5.0, -1.0, 8}), "position_gate.tolerance");
  EXPECT_EQ(field({5.0, 10.0, 0}), "position_gate.confirm_samples");
  EXPECT_NO_THROW(validate(PositionGateSettings{}, "position_gate."));
}

}  // namespace
}  // namespace mpcg::navigation
