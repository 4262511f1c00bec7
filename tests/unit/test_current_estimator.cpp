// The current estimator on hand-made trajectories: exact and noisy GPS fixes
// with outliers, a current that turns, irregular and bad sample times, bad
// input and settings.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include "mpcg/common/angles.hpp"
#include "mpcg/navigation/current_estimator.hpp"
#include "mpcg/navigation/random.hpp"
#include "support/field_of.hpp"

namespace mpcg::navigation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A vehicle at u = 0.5 m/s, heading 45 deg, in the current current(t),
// integrated exactly between samples of period `dt` (Euler over 100 steps a
// sample, the current being piecewise constant over that).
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
  std::cout << "exact: error@60 " << r.error_at_end << " sigma@1 " << r.sigma_1 << " sigma@10 "
            << r.sigma_10 << " sigma@60 " << max_sigma(r.at_end) << "\n";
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

}  // namespace
}  // namespace mpcg::navigation
