// The two replacements of solver internals (services/mpc/src/quiet_cpu_timers.hpp
// and mumps_save_estimate.hpp): the solver's calls reach them, and they change
// no solution.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <cstddef>
#include <thread>
#include <vector>

#include "mpcg/mpc/mpc_solver.hpp"
#include "mumps_save_estimate.hpp"
#include "quiet_cpu_timers.hpp"
#include "support/mpc_fixtures.hpp"

namespace mpcg::mpc {
namespace {

using mpcg::test::exact_linear;
using mpcg::test::stage1;

double user_cpu_seconds() {
  rusage usage{};
  EXPECT_EQ(getrusage(RUSAGE_SELF, &usage), 0);
  return static_cast<double>(usage.ru_utime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec);
}

// getrusage is interposed: zeros inside a solver scope on its thread, the
// kernel's figures everywhere else.
TEST(QuietCpuTimers, ZeroOnlyInsideTheScopeAndOnlyOnItsThread) {
  volatile double sink = 0.0;
  for (int i = 0; i < 20'000'000; ++i) sink = sink + std::sqrt(static_cast<double>(i));
  const double before = user_cpu_seconds();
  EXPECT_GT(before, 0.0);
  {
    const detail::QuietCpuTimers quiet;
    EXPECT_EQ(user_cpu_seconds(), 0.0);
    double elsewhere = 0.0;
    std::thread([&] { elsewhere = user_cpu_seconds(); }).join();
    EXPECT_GE(elsewhere, before);
    rusage thread_usage{};
    EXPECT_EQ(getrusage(RUSAGE_THREAD, &thread_usage), 0);
    EXPECT_GT(thread_usage.ru_utime.tv_sec * 1'000'000 + thread_usage.ru_utime.tv_usec, 0);
  }
  EXPECT_GE(user_cpu_seconds(), before);
}

// Ipopt's own timer calls arrive at the replacement and are answered with
// zeros (it times every phase of every iteration), and the solves still
// succeed; nothing else is counted as quieted meanwhile.
TEST(QuietCpuTimers, IpoptsCallsArriveAndSolvesStillSucceed) {
  MpcSolver solver(stage1());
  constexpr int kSolves = 3;
  const detail::GetrusageCalls before = detail::getrusage_calls();
  for (int step = 0; step < kSolves; ++step) {
    const MpcSolution solution = solver.solve({2.0, 0.3, 0.0});
    EXPECT_TRUE(succeeded(solution.status));
    EXPECT_GT(solution.solve_ms, 0.0);
  }
  const detail::GetrusageCalls after = detail::getrusage_calls();
  EXPECT_GT(after.quieted, before.quieted + 10 * kSolves) << "Ipopt did not call the replacement";
  EXPECT_FALSE(detail::QuietCpuTimers::active());

  user_cpu_seconds();  // outside a solve: passed on to the kernel
  EXPECT_EQ(detail::getrusage_calls().quieted, after.quieted);
  EXPECT_GT(detail::getrusage_calls().forwarded, after.forwarded);
}

// What the solver returns over a short closed loop of warm solves (r_ref,
// cost, iterations and the predicted d at every horizon point).
std::vector<double> closed_loop_figures() {
  MpcSolver solver(stage1());
  ModelState state{3.0, 0.4, 0.0};
  std::vector<double> figures;
  for (int step = 0; step < 40; ++step) {
    const MpcSolution solution = solver.solve(state);
    figures.insert(figures.end(),
                   {solution.r_ref, solution.cost, static_cast<double>(solution.iterations)});
    for (const PredictedPoint& p : solver.predicted_horizon(1.0)) figures.push_back(p.state.d);
    state = exact_linear(state, solution.r_ref, 0.125, 0.5, 0.0);
  }
  return figures;
}

// MUMPS's save-size estimate is skipped by default: the calls land in mpcg's
// replacement, and every figure of every solve is bit for bit what MUMPS's
// own routine gives.
TEST(MumpsSaveEstimate, SkippingChangesNoSolution) {
  ASSERT_FALSE(detail::mumps_save_estimate()) << "MPCG_MUMPS_SAVE_ESTIMATE=1 in the environment";
  const detail::MumpsSaveEstimateCalls before = detail::mumps_save_estimate_calls();
  const std::vector<double> skipped = closed_loop_figures();
  const detail::MumpsSaveEstimateCalls middle = detail::mumps_save_estimate_calls();
  EXPECT_GT(middle.skipped, before.skipped + 40) << "MUMPS did not call the replacement";
  EXPECT_EQ(middle.forwarded, before.forwarded);

  detail::set_mumps_save_estimate(true);
  const std::vector<double> computed = closed_loop_figures();
  detail::set_mumps_save_estimate(false);
  const detail::MumpsSaveEstimateCalls after = detail::mumps_save_estimate_calls();
  EXPECT_GT(after.forwarded, middle.forwarded + 40) << "the real routine was not reached";
  EXPECT_EQ(after.skipped, middle.skipped);

  ASSERT_EQ(skipped.size(), computed.size());
  for (std::size_t i = 0; i < skipped.size(); ++i) {
    ASSERT_EQ(skipped[i], computed[i]) << "figure " << i;
  }
}

}  // namespace
}  // namespace mpcg::mpc
