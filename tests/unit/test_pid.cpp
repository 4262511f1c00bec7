#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/control/pid.hpp"
#include "support/field_of.hpp"

namespace mpcg::control {
namespace {

using mpcg::test::field_of;

TEST(Pid, ProportionalIntegralAndDerivativeTermsByHand) {
  Pid pid(PidGains{2.0, 0.5, 0.1});
  // P = 2 * 1, I = 0.5 * (1 * 0.1), D = 0 (no previous error yet)
  EXPECT_NEAR(pid.update(1.0, 0.1), 2.05, 1e-12);
  EXPECT_NEAR(pid.integral(), 0.1, 1e-15);
  // P = 2 * 0.5, I = 0.5 * (0.1 + 0.05), D = 0.1 * (0.5 - 1) / 0.1
  EXPECT_NEAR(pid.update(0.5, 0.1), 1.0 + 0.075 - 0.5, 1e-12);
  // P = 0, I = 0.5 * 0.15, D = 0.1 * (0 - 0.5) / 0.1
  EXPECT_NEAR(pid.update(0.0, 0.1), 0.075 - 0.5, 1e-12);
}

TEST(Pid, FeedforwardIsAdded) {
  Pid pid(PidGains{0.4, 0.0, 0.0});
  EXPECT_NEAR(pid.update(0.25, 0.125, 0.6), 0.4 * 0.25 + 0.6, 1e-15);
}

TEST(Pid, DerivativeOnMeasurementIgnoresSetPointSteps) {
  Pid on_error(PidGains{1.0, 0.0, 0.5});
  Pid on_measurement(PidGains{1.0, 0.0, 0.5});
  const double rate = 0.2;  // measurement rising at 0.2 /s
  EXPECT_NEAR(on_error.update(0.0, 0.1), 0.0, 1e-15);
  EXPECT_NEAR(on_measurement.update(0.0, 0.1, 0.0, &rate), -0.1, 1e-15);  // -kd * rate
  // A set-point step of 1: on the error it kicks by kd * 1 / dt = 5.
  EXPECT_NEAR(on_error.update(1.0, 0.1), 1.0 + 5.0, 1e-12);
  EXPECT_NEAR(on_measurement.update(1.0, 0.1, 0.0, &rate), 1.0 - 0.1, 1e-12);
}

TEST(Pid, SaturatesTheOutputIncludingFeedforward) {
  Pid pid(PidGains{1.0, 0.0, 0.0, -3.0, 3.0});
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.1, 5.0), 3.0);
  EXPECT_DOUBLE_EQ(pid.update(-10.0, 0.1), -3.0);
  EXPECT_DOUBLE_EQ(pid.update(2.0, 0.1), 2.0);
}

TEST(Pid, IntegratorIsFrozenInSaturationSoThereIsNoWindup) {
  Pid pid(PidGains{1.0, 1.0, 0.0, -1.0, 1.0});
  for (int i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(pid.update(2.0, 0.1), 1.0);
  // P alone (2) saturates: the integral never grew.
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  // The error reverses: the output leaves saturation at once,
  // -0.5 + 1 * (0 - 0.05). A wound-up integral (2.0) would give +1 (saturated).
  EXPECT_NEAR(pid.update(-0.5, 0.1), -0.55, 1e-12);
  EXPECT_NEAR(pid.integral(), -0.05, 1e-15);
}

TEST(Pid, IntegratesWhenTheErrorLeadsOutOfSaturation) {
  Pid pid(PidGains{0.0, 1.0, 0.0, -1.0, 1.0});
  for (int i = 0; i < 20; ++i) pid.update(1.0, 0.1);  // integral reaches 1, output 1
  EXPECT_NEAR(pid.integral(), 1.0, 1e-12);
  // Saturated high but a negative error pulls out: integrate.
  EXPECT_NEAR(pid.update(-1.0, 0.1), 0.9, 1e-12);
  EXPECT_NEAR(pid.integral(), 0.9, 1e-12);
}

TEST(Pid, IntegralConvergesOnAConstantError) {
  Pid pid(PidGains{0.0, 2.0, 0.0});
  double out = 0.0;
  for (int i = 0; i < 40; ++i) out = pid.update(0.5, 0.05);
  EXPECT_NEAR(out, 2.0 * 0.5 * 40 * 0.05, 1e-12);  // ki * e * t = 2
}

TEST(Pid, ResetClearsIntegralAndDerivativeMemory) {
  Pid pid(PidGains{1.0, 1.0, 1.0});
  pid.update(1.0, 0.1);
  pid.update(3.0, 0.1);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  // First call after reset: no derivative term, integral from zero.
  EXPECT_NEAR(pid.update(1.0, 0.1), 1.0 + 0.1, 1e-12);
}

TEST(Pid, RejectsBadGainsNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of([] { Pid(PidGains{-1.0, 0.0, 0.0}); }), "kp");
  EXPECT_EQ(field_of([&] { Pid(PidGains{0.0, nan, 0.0}); }), "ki");
  EXPECT_EQ(field_of([] { Pid(PidGains{0.0, 0.0, -0.1}); }), "kd");
  EXPECT_EQ(field_of([&] { Pid(PidGains{1.0, 0.0, 0.0, nan, 1.0}); }), "output_min");
  EXPECT_EQ(field_of([&] { Pid(PidGains{1.0, 0.0, 0.0, -1.0, nan}); }), "output_max");
  EXPECT_EQ(field_of([] { Pid(PidGains{1.0, 0.0, 0.0, 1.0, 1.0}); }), "output_max");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(Pid(PidGains{1.0, 0.0, 0.0, -inf, inf}));
}

TEST(Pid, RejectsBadUpdateInputWithoutChangingState) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Pid pid(PidGains{1.0, 1.0, 0.0});
  pid.update(1.0, 0.1);
  EXPECT_EQ(field_of([&] { pid.update(nan, 0.1); }), "error");
  EXPECT_EQ(field_of([&] { pid.update(1.0, 0.0); }), "dt");
  EXPECT_EQ(field_of([&] { pid.update(1.0, 0.1, nan); }), "feedforward");
  EXPECT_EQ(field_of([&] { pid.update(1.0, 0.1, 0.0, &nan); }), "measurement_rate");
  EXPECT_NEAR(pid.integral(), 0.1, 1e-15);
}

}  // namespace
}  // namespace mpcg::control
