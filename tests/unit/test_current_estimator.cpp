// The current estimator on hand-made trajectories: exact and noisy GPS fixes
// with outliers, a current that turns, irregular and bad sample times, bad
// input and settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <utility>

#include "mpcg/common/angles.hpp"
#include "mpcg/navigation/current_estimator.hpp"
#include "mpcg/navigation/random.hpp"
#include "support/field_of.hpp"

namespace mpcg::navigation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A vehicle at u = 0.5 m/s, heading 45 deg, in the current current(t),
// sampled every `dt` s: the true position is integrated over 100 steps a
// sample (exact for a current constant over each step), then `sigma` noise
// and the outliers are added to what the estimator gets.
struct Trajectory {
  std::function<Eigen::Vector2d(double)> current;
  double u = 0.5;
  double psi = deg_to_rad(45.0);
  double dt = 1.0;
  double sigma = 0.0;      ///< GPS noise per axis, m
  std::set<int> outliers;  ///< sample numbers displaced by 20 m
  std::uint64_t seed = 1;
};

struct RunResult {
  CurrentEstimate at_end;
  double sigma_1 = 0.0;       ///< m/s, larger of sigma_x, sigma_y at sample 1
  double sigma_10 = 0.0;      ///< at sample 10
  double error_at_end = 0.0;  ///< m/s, larger component error
};

double max_sigma(const CurrentEstimate& e) {
  return std::max(e.sigma_x, e.sigma_y);
}

Trajectory trajectory(std::function<Eigen::Vector2d(double)> current) {
  Trajectory traj;
  traj.current = std::move(current);
  return traj;
}

// Feeds `samples` samples of `trajectory`; `check(k, t, estimate, truth)`
// sees each step.
RunResult run(const Trajectory& traj, int samples, CurrentEstimator& estimator,
              const std::function<void(int, double, const CurrentEstimate&,
                                       const Eigen::Vector2d&)>& check = {}) {
  Random noise(traj.seed);
  double x = 0.0, y = 0.0, t = 0.0;
  RunResult result;
  for (int k = 0; k < samples; ++k) {
    if (k > 0) {
      for (int i = 0; i < 100; ++i) {
        const Eigen::Vector2d c = traj.current(t);
        const double h = traj.dt / 100.0;
        x += (traj.u * std::cos(traj.psi) + c.x()) * h;
        y += (traj.u * std::sin(traj.psi) + c.y()) * h;
        t += h;
      }
      t = k * traj.dt;
    }
    NavigationSample s{t, x + traj.sigma * noise.normal(), y + traj.sigma * noise.normal(),
                       traj.psi, traj.u};
    if (traj.outliers.count(k)) {
      s.x += 20.0 * std::cos(0.9 * k);
      s.y += 20.0 * std::sin(0.9 * k);
    }
    const CurrentEstimate& e = estimator.update(s);
    if (k == 1) result.sigma_1 = max_sigma(e);
    if (k == 10) result.sigma_10 = max_sigma(e);
    if (check) check(k, t, e, traj.current(t));
  }
  result.at_end = estimator.estimate();
  const Eigen::Vector2d truth = traj.current(t);
  result.error_at_end =
      std::max(std::abs(result.at_end.nu_x - truth.x()), std::abs(result.at_end.nu_y - truth.y()));
  return result;
}

Eigen::Vector2d diagonal_current(double) {
  return {0.1414, 0.1414};
}

TEST(CurrentEstimator, ExactFixesConvergeWithinTwoCmPerSecondIn60s) {
  CurrentEstimator estimator({});
  double last_sigma = 1.0;
  int grew = 0;
  const RunResult r = run(trajectory(diagonal_current), 61, estimator,
                          [&](int, double, const CurrentEstimate& e, const Eigen::Vector2d&) {
                            grew += max_sigma(e) > last_sigma + 1e-12 ? 1 : 0;
                            last_sigma = max_sigma(e);
                          });
  EXPECT_LT(r.error_at_end, 0.02);
  EXPECT_TRUE(r.at_end.valid);
  EXPECT_EQ(r.at_end.samples, 61);
  EXPECT_EQ(r.at_end.rejected, 0);
  // The covariance shrinks, sample by sample, from the prior (0.5 m/s).
  EXPECT_EQ(grew, 0);
  EXPECT_GT(r.sigma_1, 0.3);
  EXPECT_LT(r.sigma_10, 0.05);
  EXPECT_LT(max_sigma(r.at_end), 0.02);
}

// GPS at 1 Hz, sigma 0.3 m, and four fixes 20 m off: the gate throws out
// exactly those four and the estimate is within 5 cm/s after 120 s.
TEST(CurrentEstimator, NoisyGpsWithOutliersConvergesWithinFiveCmPerSecondIn120s) {
  Trajectory traj = trajectory(diagonal_current);
  traj.sigma = 0.3;
  traj.outliers = {20, 47, 75, 110};
  double worst_after_60 = 0.0;
  CurrentEstimator estimator({});
  const RunResult r = run(
      traj, 121, estimator,
      [&](int k, double, const CurrentEstimate& e, const Eigen::Vector2d& truth) {
        if (k >= 60)
          worst_after_60 = std::max(
              worst_after_60, std::max(std::abs(e.nu_x - truth.x()), std::abs(e.nu_y - truth.y())));
      });
  EXPECT_LT(r.error_at_end, 0.05);
  EXPECT_LT(worst_after_60, 0.05);
  EXPECT_EQ(r.at_end.rejected, 4);
  EXPECT_EQ(r.at_end.accepted, 117);
  EXPECT_EQ(r.at_end.resets, 0);
  EXPECT_TRUE(r.at_end.valid);
  EXPECT_LT(max_sigma(r.at_end), r.sigma_10);
}

// The same seeds for 20 runs: the error after 120 s stays within 5 cm/s on
// every one (3 sigma of the filter's 0.017 m/s).
TEST(CurrentEstimator, NoisyGpsConvergesForEverySeed) {
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Trajectory traj = trajectory(diagonal_current);
    traj.sigma = 0.3;
    traj.seed = seed;
    CurrentEstimator estimator({});
    worst = std::max(worst, run(traj, 121, estimator).error_at_end);
  }
  EXPECT_LT(worst, 0.05);
}

// The current turns from (0.2, 0) to (0, 0.2) at t = 200 s: the estimate
// follows it.
TEST(CurrentEstimator, FollowsACurrentThatSteps) {
  auto step = [](double t) {
    return t < 200.0 ? Eigen::Vector2d(0.2, 0.0) : Eigen::Vector2d(0.0, 0.2);
  };
  Trajectory traj = trajectory(step);
  traj.sigma = 0.3;
  CurrentEstimator estimator({});
  double before = 0.0;
  double settled = -1.0;  // first time after the step from which it stays within 0.05
  const RunResult r = run(
      traj, 401, estimator,
      [&](int k, double t, const CurrentEstimate& e, const Eigen::Vector2d& truth) {
        const double error = std::max(std::abs(e.nu_x - truth.x()), std::abs(e.nu_y - truth.y()));
        if (k == 199) before = error;
        if (t >= 200.0) {
          if (error < 0.05 && settled < 0.0) settled = t - 200.0;
          if (error >= 0.05) settled = -1.0;
        }
      });
  EXPECT_LT(before, 0.05);
  EXPECT_GE(settled, 0.0);
  EXPECT_LT(settled, 60.0);
  // The first fixes after the step fail the gate (they look like outliers);
  // after 5 in a row the filter starts again from the prior.
  EXPECT_EQ(r.at_end.resets, 1);
  EXPECT_LT(r.error_at_end, 0.05);
  EXPECT_TRUE(r.at_end.valid);
}

// Samples 0.2 to 2 s apart, on a vehicle that turns (psi and u change
// every sample, so the dead reckoning is what separates the current from the
// vehicle's own motion): within 2 cm/s after 120 s of exact fixes.
TEST(CurrentEstimator, IrregularSampleTimesAndATurningVehicle) {
  const Eigen::Vector2d current(-0.1, 0.15);
  Random random(5);
  CurrentEstimator estimator({});
  double x = 0.0, y = 0.0, t = 0.0, psi = 0.0, u = 0.5;
  int n = 0;
  while (t < 120.0) {
    estimator.update({t, x, y, psi, u});
    ++n;
    const double dt = random.uniform(0.2, 2.0);
    const double r = 0.05, du = random.uniform(-0.1, 0.1) / dt;  // rad/s, m/s^2
    for (int i = 0; i < 200; ++i) {  // u and psi linear over the interval, as the filter assumes
      const double h = dt / 200.0;
      const double psi_mid = psi + r * (i + 0.5) * h, u_mid = u + du * (i + 0.5) * h;
      x += (u_mid * std::cos(psi_mid) + current.x()) * h;
      y += (u_mid * std::sin(psi_mid) + current.y()) * h;
    }
    t += dt;
    psi += r * dt;
    u += du * dt;
  }
  const CurrentEstimate& e = estimator.estimate();
  EXPECT_NEAR(e.nu_x, current.x(), 0.02);
  EXPECT_NEAR(e.nu_y, current.y(), 0.02);
  EXPECT_EQ(e.rejected, 0);
  EXPECT_EQ(e.accepted, n);
  EXPECT_TRUE(e.valid);
}

// A sample whose time is not after the previous one is skipped: counted,
// and the estimate is as it was.
TEST(CurrentEstimator, SkipsSamplesThatGoBackInTime) {
  CurrentEstimator estimator({});
  run(trajectory(diagonal_current), 61, estimator);  // t = 0 ... 60
  const CurrentEstimate before = estimator.estimate();
  estimator.update({59.5, 1000.0, 1000.0, 0.0, 0.5});  // back in time
  estimator.update({60.0, -1000.0, 0.0, 0.0, 0.5});    // the same time again
  const CurrentEstimate& after = estimator.estimate();
  EXPECT_EQ(after.out_of_order, 2);
  EXPECT_EQ(after.nu_x, before.nu_x);
  EXPECT_EQ(after.nu_y, before.nu_y);
  EXPECT_EQ(after.accepted, before.accepted);
  EXPECT_EQ(after.rejected, 0);
  EXPECT_TRUE(after.valid);
}

// A gap longer than max_gap (10 s) resets: the prior again, not valid, and
// it converges anew from the samples after the gap.
TEST(CurrentEstimator, ResetsAfterALongGap) {
  CurrentEstimator estimator({});
  const Eigen::Vector2d c(0.1414, 0.1414);
  const double vx = 0.5 * std::cos(deg_to_rad(45.0)) + c.x(),
               vy = 0.5 * std::sin(deg_to_rad(45.0)) + c.y();
  const double psi = deg_to_rad(45.0);
  for (int k = 0; k <= 60; ++k) estimator.update({k * 1.0, vx * k, vy * k, psi, 0.5});
  ASSERT_TRUE(estimator.estimate().valid);
  // 30 s without a sample; the vehicle meanwhile went somewhere else.
  const CurrentEstimate& e = estimator.update({90.0, 500.0, -200.0, psi, 0.5});
  EXPECT_EQ(e.resets, 1);
  EXPECT_EQ(e.samples, 1);
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.nu_x, 0.0);
  EXPECT_DOUBLE_EQ(e.sigma_x, 0.5);  // the prior
  for (int k = 1; k <= 60; ++k)
    estimator.update({90.0 + k, 500.0 + vx * k, -200.0 + vy * k, psi, 0.5});
  EXPECT_NEAR(estimator.estimate().nu_x, c.x(), 0.02);
  EXPECT_NEAR(estimator.estimate().nu_y, c.y(), 0.02);
  EXPECT_TRUE(estimator.estimate().valid);
  EXPECT_EQ(estimator.estimate().rejected, 0);
}

// A restarted guidance_server's estimator resumed from its predecessor's
// estimate (60 exact fixes, valid) 3 s later: from its first sample on it has
// that current, valid, with the covariance grown by the random walk over the
// 3 s (current_noise^2 x 3 on each variance; the first fix initialises the
// position only);
// a fresh one has the prior and no current. Not used after more than max_gap,
// and a covariance that is none is refused naming it.
TEST(CurrentEstimator, ResumesFromAnEarlierEstimate) {
  const Eigen::Vector2d c(0.1414, 0.1414);
  const double psi = deg_to_rad(45.0);
  const double vx = 0.5 * std::cos(psi) + c.x(), vy = 0.5 * std::sin(psi) + c.y();
  CurrentEstimator before({});
  for (int k = 0; k <= 60; ++k) before.update({k * 1.0, vx * k, vy * k, psi, 0.5});
  const CurrentEstimate earlier = before.estimate();
  ASSERT_TRUE(earlier.valid);
  ASSERT_NEAR(earlier.nu_x, c.x(), 0.02);

  CurrentEstimator resumed({}), fresh({});
  resumed.resume(earlier, 60.0);
  const NavigationSample first{63.0, vx * 63.0, vy * 63.0, psi, 0.5};
  const CurrentEstimate& e = resumed.update(first);
  EXPECT_NEAR(e.nu_x, earlier.nu_x, 1e-9);  // a first fix carries no news on the current
  EXPECT_NEAR(e.nu_y, earlier.nu_y, 1e-9);
  const double q = resumed.settings().filter.current_noise;
  const double grown = earlier.covariance(0, 0) + q * q * 3.0;
  EXPECT_NEAR(e.covariance(0, 0), grown, 1e-12);
  EXPECT_TRUE(e.valid);
  EXPECT_EQ(e.samples, earlier.samples + 1);
  const CurrentEstimate& f = fresh.update(first);
  EXPECT_EQ(f.nu_x, 0.0);
  EXPECT_DOUBLE_EQ(f.sigma_x, 0.5);  // the prior
  EXPECT_FALSE(f.valid);
  // It goes on converging from there.
  for (int k = 64; k <= 70; ++k) resumed.update({k * 1.0, vx * k, vy * k, psi, 0.5});
  EXPECT_NEAR(resumed.estimate().nu_x, c.x(), 0.02);
  EXPECT_TRUE(resumed.estimate().valid);

  CurrentEstimator late({});
  late.resume(earlier, 60.0);
  const CurrentEstimate& l = late.update({60.0 + 10.5, 0.0, 0.0, psi, 0.5});  // max_gap 10 s
  EXPECT_EQ(l.nu_x, 0.0);
  EXPECT_EQ(l.samples, 1);

  CurrentEstimate bad = earlier;
  bad.covariance(0, 1) = 1.0;  // not symmetric, not positive definite
  EXPECT_EQ(test::field_of([&] { CurrentEstimator({}).resume(bad, 60.0); }), "resume.covariance");
  EXPECT_EQ(test::field_of([&] { CurrentEstimator({}).resume(earlier, kNaN); }), "resume.t");
}

// Not valid before min_samples, however small the covariance.
TEST(CurrentEstimator, NotValidBeforeMinSamples) {
  CurrentEstimatorSettings settings;
  settings.min_samples = 50;
  CurrentEstimator early(settings), enough(settings);
  const RunResult r49 = run(trajectory(diagonal_current), 49, early);
  EXPECT_FALSE(r49.at_end.valid);
  EXPECT_LT(max_sigma(r49.at_end), settings.valid_sigma);
  EXPECT_TRUE(run(trajectory(diagonal_current), 50, enough).at_end.valid);
}

TEST(CurrentEstimator, NonFiniteInputIsRefusedNamingTheField) {
  CurrentEstimator estimator({});
  estimator.update({0.0, 0.0, 0.0, 0.0, 0.5});
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(test::field_of([&] { estimator.update({kNaN, 0.0, 0.0, 0.0, 0.5}); }), "sample.t");
  EXPECT_EQ(test::field_of([&] { estimator.update({1.0, inf, 0.0, 0.0, 0.5}); }), "sample.x");
  EXPECT_EQ(test::field_of([&] { estimator.update({1.0, 0.0, kNaN, 0.0, 0.5}); }), "sample.y");
  EXPECT_EQ(test::field_of([&] { estimator.update({1.0, 0.0, 0.0, -inf, 0.5}); }), "sample.psi");
  EXPECT_EQ(test::field_of([&] { estimator.update({1.0, 0.0, 0.0, 0.0, kNaN}); }), "sample.u");
  // None of them changed anything.
  EXPECT_EQ(estimator.estimate().accepted, 1);
  EXPECT_EQ(estimator.estimate().out_of_order, 0);
}

TEST(CurrentEstimator, BadSettingsAreRefusedNamingTheField) {
  auto field = [](const std::function<void(CurrentEstimatorSettings&)>& edit) {
    CurrentEstimatorSettings s;
    edit(s);
    return test::field_of([&] { CurrentEstimator estimator(s); });
  };
  EXPECT_EQ(field([](auto& s) { s.fix_sigma = 0.0; }), "current-estimator-fix-sigma");
  EXPECT_EQ(field([](auto& s) { s.fix_sigma = 500.0; }), "current-estimator-fix-sigma");
  EXPECT_EQ(field([](auto& s) { s.max_gap = -1.0; }), "current-estimator-max-gap");
  EXPECT_EQ(field([](auto& s) { s.max_gap = 1e5; }), "current-estimator-max-gap");
  EXPECT_EQ(field([](auto& s) { s.min_samples = 1; }), "current-estimator-min-samples");
  EXPECT_EQ(field([](auto& s) { s.valid_sigma = kNaN; }), "current-estimator-valid-sigma");
  EXPECT_EQ(field([](auto& s) { s.valid_sigma = 1.0; }), "current-estimator-valid-sigma");
  EXPECT_EQ(field([](auto& s) { s.filter.gate = 0.0; }), "current-estimator-gate");
  EXPECT_EQ(field([](auto& s) { s.filter.current_noise = 2.0; }),
            "current-estimator-current-noise");
  EXPECT_EQ(field([](auto& s) { s.filter.position_noise = -0.1; }),
            "current-estimator-position-noise");
  EXPECT_EQ(field([](auto& s) { s.filter.initial_current_sigma = 10.0; }),
            "current-estimator-initial-current-sigma");
  EXPECT_EQ(field([](auto& s) { s.filter.max_consecutive_rejections = 0; }),
            "current-estimator-max-consecutive-rejections");
  EXPECT_EQ(field([](auto&) {}), "<no InputError>");
}

}  // namespace
}  // namespace mpcg::navigation
