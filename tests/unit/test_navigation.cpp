// Position sensors (GPS, USBL) and the navigation filter with its outlier gate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/navigation/navigation_filter.hpp"
#include "mpcg/navigation/position_sensor.hpp"
#include "support/field_of.hpp"

namespace mpcg::navigation {
namespace {

// Every fix of `sensor` over `duration` s sampled every 0.125 s at the origin.
std::vector<Fix> fixes(PositionSensor& sensor, double duration) {
  std::vector<Fix> out;
  for (int k = 0; k * 0.125 <= duration; ++k) {
    if (auto fix = sensor.sample(k * 0.125, 0.0, 0.0)) out.push_back(*fix);
  }
  return out;
}

TEST(Random, SameSeedSameNumbersOtherSeedOthers) {
  Random a(7), b(7), c(8);
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    EXPECT_NE(x, c.normal());
  }
}

TEST(Random, NormalHasUnitVariance) {
  Random random(3);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = random.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(PositionSensor, GpsGivesOneFixPerSecondWithItsSigma) {
  PositionSensor gps(sensor_model(SensorKind::kGps), 1);
  const std::vector<Fix> all = fixes(gps, 4000.0);
  ASSERT_EQ(all.size(), 4001u);  // t = 0, 1, ..., 4000
  EXPECT_DOUBLE_EQ(all[1].t, 1.0);
  double sum2 = 0.0;
  for (const Fix& fix : all) {
    EXPECT_FALSE(fix.outlier);
    sum2 += fix.x * fix.x + fix.y * fix.y;
  }
  EXPECT_NEAR(std::sqrt(sum2 / (2.0 * static_cast<double>(all.size()))), 0.3, 0.01);
}

TEST(PositionSensor, UsblHasTwoPercentOutliersOfThreeToTenMetres) {
  PositionSensor usbl(sensor_model(SensorKind::kUsbl), 5);
  const std::vector<Fix> all = fixes(usbl, 40000.0);
  ASSERT_EQ(all.size(), 20001u);  // one per 2 s
  int outliers = 0;
  for (const Fix& fix : all) {
    const double distance = std::hypot(fix.x, fix.y);
    if (fix.outlier) {
      ++outliers;
      EXPECT_GE(distance, 3.0);
      EXPECT_LE(distance, 10.0);
    } else {
      EXPECT_LT(distance, 0.7);  // 7 sigma
    }
  }
  EXPECT_NEAR(outliers / static_cast<double>(all.size()), 0.02, 0.003);
}

TEST(PositionSensor, SameSeedSameFixes) {
  PositionSensor a(sensor_model(SensorKind::kUsbl), 11), b(sensor_model(SensorKind::kUsbl), 11);
  const std::vector<Fix> fa = fixes(a, 500.0), fb = fixes(b, 500.0);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i].x, fb[i].x);
    EXPECT_EQ(fa[i].y, fb[i].y);
  }
}

TEST(PositionSensor, BadModelIsRefusedNamingTheField) {
  SensorModel model = sensor_model(SensorKind::kUsbl);
  model.outlier_fraction = 1.5;
  EXPECT_EQ(test::field_of([&] { PositionSensor(model, 1); }), "sensor.outlier_fraction");
  EXPECT_EQ(test::field_of([] { parse_sensor("sonar"); }), "navigation");
}

// A vehicle on a straight run at 0.2 m/s, heading 30 deg, with USBL fixes
// every 2 s; `outlier_distance` > 0 displaces every 10th fix by that much
// in a direction that turns with the fix number.
struct GateRun {
  int accepted_good = 0, rejected_good = 0, accepted_outliers = 0, rejected_outliers = 0;
  double max_error = 0.0;
};

GateRun run_filter(double outlier_distance, int fixes_total) {
  const SensorModel model = sensor_model(SensorKind::kUsbl);
  NavigationFilter filter({}, model.sigma);
  Random noise(42);
  const double u = 0.2, psi = deg_to_rad(30.0);
  GateRun run;
  for (int k = 0; k < fixes_total; ++k) {
    const double t = 2.0 * k;
    const double x = u * std::cos(psi) * t, y = u * std::sin(psi) * t;
    Fix fix{t, x + model.sigma * noise.normal(), y + model.sigma * noise.normal(), false};
    if (outlier_distance > 0.0 && k > 0 && k % 10 == 0) {
      const double direction = 0.7 * k;
      fix.x = x + outlier_distance * std::cos(direction);
      fix.y = y + outlier_distance * std::sin(direction);
      fix.outlier = true;
    }
    const FixOutcome outcome = filter.update(fix);
    const bool rejected = outcome == FixOutcome::kRejected;
    (fix.outlier ? (rejected ? run.rejected_outliers : run.accepted_outliers)
                 : (rejected ? run.rejected_good : run.accepted_good))++;
    run.max_error = std::max(run.max_error, std::hypot(filter.x() - x, filter.y() - y));
    for (int i = 0; i < 16; ++i) filter.predict(0.125, u * std::cos(psi), u * std::sin(psi));
  }
  return run;
}

class OutlierGate : public ::testing::TestWithParam<double> {};

// Every injected outlier of 3-10 m is thrown out, no good fix is lost, and
// the estimate stays within 0.25 m of the truth throughout.
TEST_P(OutlierGate, RejectsInjectedUsblOutliers) {
  const GateRun run = run_filter(GetParam(), 500);
  EXPECT_EQ(run.rejected_outliers, 49);
  EXPECT_EQ(run.accepted_outliers, 0);
  EXPECT_EQ(run.rejected_good, 0);
  EXPECT_EQ(run.accepted_good, 451);
  EXPECT_LT(run.max_error, 0.25);
}

INSTANTIATE_TEST_SUITE_P(ThreeToTenMetres, OutlierGate, ::testing::Values(3.0, 5.0, 7.5, 10.0));

// Without the gate (a threshold nothing exceeds) a 5 m outlier drags the
// estimate metres off: the gate is what keeps guidance on the line.
TEST(OutlierGateOff, AnOutlierDragsTheEstimate) {
  const SensorModel model = sensor_model(SensorKind::kUsbl);
  FilterSettings no_gate;
  no_gate.gate = 1e12;
  NavigationFilter filter(no_gate, model.sigma);
  for (int k = 0; k < 50; ++k) {
    filter.update({2.0 * k, 0.0, 0.0, false});
    for (int i = 0; i < 16; ++i) filter.predict(0.125, 0.0, 0.0);
  }
  filter.update({100.0, 5.0, 0.0, true});
  EXPECT_GT(filter.x(), 1.0);
}

// Started from an outlier, the filter rejects the good fixes that follow
// only max_consecutive_rejections times, then starts again from a good one.
TEST(NavigationFilter, RecoversWhenItStartedFromAnOutlier) {
  NavigationFilter filter({}, 0.1);
  EXPECT_EQ(filter.update({0.0, 6.0, 0.0, true}), FixOutcome::kInitialised);
  for (int k = 1; k <= 5; ++k) {
    filter.predict(2.0, 0.0, 0.0);
    EXPECT_EQ(filter.update({2.0 * k, 0.0, 0.0, false}), FixOutcome::kRejected) << k;
  }
  filter.predict(2.0, 0.0, 0.0);
  EXPECT_EQ(filter.update({12.0, 0.0, 0.0, false}), FixOutcome::kReinitialised);
  EXPECT_DOUBLE_EQ(filter.x(), 0.0);
}

// Dead reckoning estimates a constant current from the fixes.
TEST(NavigationFilter, LearnsTheCurrentFromTheFixes) {
  NavigationFilter filter({}, 0.1);
  const double current = 0.05;  // m/s along x, not in the speed log
  for (int k = 0; k < 300; ++k) {
    filter.update({2.0 * k, current * 2.0 * k, 0.0, false});
    for (int i = 0; i < 16; ++i) filter.predict(0.125, 0.0, 0.0);
  }
  EXPECT_NEAR(filter.current_x(), current, 0.002);
  EXPECT_NEAR(filter.current_y(), 0.0, 0.002);
}

}  // namespace
}  // namespace mpcg::navigation
