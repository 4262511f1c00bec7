// Faults under load, in one process (label faults): the real-time services
// on a simulated clock with a FaultChannel on the guidance's NavState. Every
// reference must stay within the yaw-rate bound at every sample, and once
// the faults stop the vehicle must get back to its line and finish the
// mission. Each test prints its figures (docs/reliability.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fault_loop.hpp"
#include "fault_mix.hpp"
#include "mpcg/path/line.hpp"

namespace mpcg::faults {
namespace {

// A lawnmower of 2 legs of 60 m, 5 m apart, from mpcg simulate's defaults:
// start on the line pointing backwards, 0.2 m/s current across it, U = 0.5
// m/s, |r| <= 20 deg/s. The faults (0-30 s) fall on the hardest part, the
// turn onto the first line against the current; that leg lasts till about
// 125 s, so getting back to the line is seen before the next turn. The
// clean run is 0.94 m off at 30 s and within 0.5 m from 35 s on.
scenarios::Scenario lawnmower() {
  scenarios::Scenario s;
  s.waypoints = path::lawnmower_waypoints({0.0, 0.0}, 0.0, 60.0, 5.0, 2);
  s.duration = 600.0;
  return s;
}

// Faults on for [start, stop) of the run.
FaultSettings faults_between(double start, double stop, std::uint64_t seed) {
  FaultSettings f;
  f.start = start;
  f.stop = stop;
  f.seed = seed;
  return f;
}

FaultSettings in_the_first_30_s(FaultSettings f) {
  f.start = 0.0;
  f.stop = 30.0;
  return f;
}

FaultLoopResult run(const FaultSettings& faults, const char* name) {
  FaultLoopOptions options;
  options.scenario = lawnmower();
  options.faults = faults;
  const FaultLoopResult result = run_fault_loop(options);
  std::printf("[faults] %s: %s\n", name, summary_line(result).c_str());
  // MPCG_FAULTS_OUT=DIR keeps each run's samples (t, x, y, line, d, r_ref).
  if (const char* out = std::getenv("MPCG_FAULTS_OUT")) {
    write_samples_csv(std::string(out) + "/" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv",
                      result);
  }
  return result;
}

// The run without faults, once for every test (0-30 s is only the window
// the others' recovery is timed from).
const FaultLoopResult& clean() {
  static const FaultLoopResult result = run(faults_between(0.0, 30.0, 1), "clean");
  return result;
}

// What every faulty run must satisfy: the bound at every reference and
// command, the mission complete, and back within 0.5 m of the line (for
// 10 s) at most `within_s` later than the clean run.
void expect_bound_held_and_recovered(const FaultLoopResult& r, double within_s) {
  EXPECT_EQ(r.out_of_bound, 0u);
  EXPECT_LE(r.max_abs_r_ref, r.r_max * (1 + 1e-12));
  EXPECT_LE(r.max_abs_command, r.r_max * (1 + 1e-12));
  EXPECT_TRUE(r.mission_complete);
  EXPECT_TRUE(std::isfinite(r.recovery_time)) << "never back within 0.5 m for 10 s";
  EXPECT_LE(r.recovery_time, clean().recovery_time + within_s);
  EXPECT_NEAR(r.completed_at, clean().completed_at, 10.0);
}

TEST(FaultsInProcess, CleanRunIsTheReference) {
  const FaultLoopResult& r = clean();
  EXPECT_EQ(r.faults.dropped + r.faults.delayed + r.faults.duplicated + r.faults.held, 0u);
  EXPECT_EQ(r.stale_references, 0u);
  EXPECT_EQ(r.guidance.rejected, 0u);
  EXPECT_EQ(r.guidance.deadline_misses, 0u);
  EXPECT_EQ(r.low_level.deadline_misses, 0u);
  EXPECT_TRUE(r.mission_complete);
  EXPECT_GT(r.recovery_time, 0.0);  // 0.94 m off at 30 s
  EXPECT_LT(r.recovery_time, 10.0);
  EXPECT_LE(r.max_abs_r_ref, r.r_max * (1 + 1e-12));
  EXPECT_GT(r.completed_at, 200.0);
  EXPECT_LT(r.completed_at, 350.0);
}

TEST(FaultsInProcess, ThirtyPercentDropWithDelaysDuplicatesAndReorders) {
  FaultSettings f = faults_between(0.0, 30.0, 11);
  f.drop = 0.3;
  f.delay_probability = 0.3;
  f.delay_max = 0.3;  // more than 2 Ts: delayed samples overtake each other
  f.duplicate = 0.1;
  f.reorder_probability = 0.1;
  f.reorder_window = 3;
  const FaultLoopResult r = run(f, "drop 30% + delay + duplicate + reorder, 0-30 s");
  EXPECT_GT(r.faults.dropped, 50u);  // about 0.3 * 240
  EXPECT_GT(r.faults.delayed, 25u);
  EXPECT_GT(r.faults.duplicated, 10u);
  EXPECT_GT(r.faults.held, 10u);
  EXPECT_GT(r.faults.out_of_order, 20u);
  // What arrived overtaken was dropped, not answered (nor taken for a restart).
  EXPECT_GT(r.guidance.late, 10u);
  EXPECT_LE(r.guidance.late, r.faults.out_of_order);
  expect_bound_held_and_recovered(r, 15.0);
}

TEST(FaultsInProcess, DelaysPastTheStaleLimitGiveSafeReferences) {
  FaultSettings f = faults_between(0.0, 30.0, 5);
  f.drop = 0.3;
  f.delay_probability = 0.2;
  f.delay_min = 0.2;
  f.delay_max = 1.0;  // beyond stale_after = 0.5 s
  const FaultLoopResult r = run(f, "drop 30% + delays up to 1 s, 0-30 s");
  EXPECT_GT(r.faults.max_delay, 0.5);
  EXPECT_GT(r.stale_references, 0u);
  EXPECT_GT(r.guidance.deadline_misses, 0u);
  expect_bound_held_and_recovered(r, 15.0);
}

TEST(FaultsInProcess, ClockJumpsForwardAndBack) {
  FaultSettings f = faults_between(0.0, 30.0, 3);
  f.drop = 0.3;
  f.clock_jumps = {{10.0, 60.0}, {20.0, -90.0}};  // +60 s, then 90 s back (30 s behind)
  const FaultLoopResult r = run(f, "drop 30% + clock +60 s at 10 s, -90 s at 20 s");
  EXPECT_EQ(r.faults.clock_jumps, 2u);
  EXPECT_DOUBLE_EQ(r.faults.clock_offset, -30.0);
  EXPECT_EQ(r.guidance.clock_steps, 2u);
  // A jump is not time that passed: the cross-track integral must not take
  // 60 s worth of d at once, nor run backwards (measured before the fix:
  // the vehicle swung 3.5 m off the line after the backward jump).
  EXPECT_LT(r.max_abs_d_during_faults, clean().max_abs_d_during_faults + 0.5);
  expect_bound_held_and_recovered(r, 15.0);
}

TEST(FaultsInProcess, EverythingAtOnce) {
  FaultSettings f = in_the_first_30_s(test::lossy_mix(2024, 0.6, 0.2, 4));
  f.duplicate = 0.2;
  f.clock_jumps = {{8.0, 5.0}, {16.0, -12.0}, {24.0, 3600.0}};
  const FaultLoopResult r = run(f, "everything, 0-30 s");
  EXPECT_EQ(r.faults.clock_jumps, 3u);
  expect_bound_held_and_recovered(r, 15.0);
}

TEST(FaultsInProcess, TheSameSeedRepeatsTheRun) {
  const FaultSettings f = in_the_first_30_s(test::lossy_mix(77, 0.3, 0.1, 2));
  FaultLoopOptions options;
  options.scenario = lawnmower();
  options.scenario.duration = 50.0;
  options.faults = f;
  const FaultLoopResult a = run_fault_loop(options), b = run_fault_loop(options);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].x, b.samples[i].x) << "sample " << i;
    ASSERT_EQ(a.samples[i].r_ref, b.samples[i].r_ref) << "sample " << i;
  }
  EXPECT_EQ(a.faults.dropped, b.faults.dropped);
}

}  // namespace
}  // namespace mpcg::faults
