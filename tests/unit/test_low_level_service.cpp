// LowLevelService without any middleware: tracking, safe hold when the
// references stop, lock-step answers, refused references.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "mpcg/low_level/low_level_service.hpp"

namespace mpcg::low_level {
namespace {

msg::YawRateReference reference(std::uint64_t seq, double r_ref) {
  msg::YawRateReference ref;
  ref.vehicle_id = "a";
  ref.seq = seq;
  ref.r_ref = r_ref;
  ref.u_ref = 0.5;
  ref.solver_status = msg::SolverStatus::kOk;
  return ref;
}

msg::NavState nav(std::uint64_t seq) {
  msg::NavState n;
  n.vehicle_id = "a";
  n.seq = seq;
  n.u = 0.5;
  return n;
}

TEST(LowLevelService, HoldsSafelyWhenReferencesStop) {
  LowLevelServiceOptions options;
  options.stale_after = 0.5;
  LowLevelService service(options);
  service.on_nav_state(nav(0), 0.0);
  const auto tracked = service.on_reference(reference(0, 0.2), 0.0);
  ASSERT_TRUE(tracked.has_value());
  EXPECT_EQ(tracked->yaw_rate, 0.2);
  EXPECT_EQ(tracked->mode, msg::ActuatorMode::kTracking);
  EXPECT_TRUE(service.poll(0.4).empty());
  const auto held = service.poll(0.6);
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].mode, msg::ActuatorMode::kSafeHold);
  EXPECT_EQ(held[0].yaw_rate, 0.0);
  EXPECT_EQ(held[0].surge_speed, 0.5);
  EXPECT_EQ(service.counters().deadline_misses, 1u);
}

// Real time: two references for one seq (a hot-standby handover, both
// servers' samples delivered) give one command, also when the second comes
// after the next seq's; a seq far below (the vehicle restarted) is tracked.
TEST(LowLevelService, OneCommandPerSampleWhenTwoServersAnswerIt) {
  LowLevelService service(LowLevelServiceOptions{});
  service.on_nav_state(nav(7), 0.0);
  const auto first = service.on_reference(reference(7, 0.2), 0.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->seq, 7u);
  EXPECT_FALSE(service.on_reference(reference(7, 0.21), 0.01).has_value());
  const auto next = service.on_reference(reference(8, 0.1), 0.125);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->seq, 8u);
  EXPECT_FALSE(service.on_reference(reference(7, 0.21), 0.13).has_value());  // late
  EXPECT_EQ(service.counters().published, 2u);
  service.on_nav_state(nav(8 + LowLevelService::kLateSeqs + 100), 0.2);
  const auto far = service.on_reference(reference(8 + LowLevelService::kLateSeqs + 100, 0.1), 0.25);
  ASSERT_TRUE(far.has_value());
  const auto restarted = service.on_reference(reference(0, 0.1), 0.375);
  ASSERT_TRUE(restarted.has_value()) << "a seq far below the last: the vehicle restarted";
  EXPECT_EQ(restarted->seq, 0u);
}

TEST(LowLevelService, LockstepAnswersEachSeqOnceItsNavStateIsThere) {
  LowLevelServiceOptions options;
  options.lockstep = true;
  options.reference_timeout = 0.1;
  LowLevelService service(options);
  EXPECT_FALSE(service.on_reference(reference(0, 0.1), 0.0));  // waits for NavState 0
  const auto command = service.on_nav_state(nav(0), 0.0);
  ASSERT_TRUE(command.has_value());
  EXPECT_EQ(command->seq, 0u);
  EXPECT_EQ(*service.on_nav_state(nav(0), 0.01), *command);  // a repeat: the same answer
  service.on_nav_state(nav(1), 0.02);
  EXPECT_TRUE(service.poll(0.05).empty());
  const auto held = service.poll(0.2);  // no reference for seq 1: hold
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].seq, 1u);
  EXPECT_EQ(held[0].mode, msg::ActuatorMode::kSafeHold);
}

TEST(LowLevelService, RejectsReferencesOutsideTheBound) {
  LowLevelServiceOptions options;
  options.r_max = 0.35;
  LowLevelService service(options);
  EXPECT_FALSE(service.on_reference(reference(0, 0.5), 0.0));
  EXPECT_FALSE(service.on_reference(reference(0, std::nan("")), 0.0));
  EXPECT_EQ(service.counters().rejected, 2u);
}

// Found by fuzz_low_level_service: a finite but absurd u_ref made the dynamic
// vehicle's damping feed-forward overflow; the controller's InputError
// escaped on_reference (and poll's hold), which ends the process.
TEST(LowLevelService, RefusesAReferenceTheControllerCannotTrackAndStillHolds) {
  LowLevelServiceOptions options;
  options.actuation = vehicle::ActuationKind::kForceAndTorque;
  options.stale_after = 0.5;
  LowLevelService service(options);
  service.on_nav_state(nav(0), 0.0);
  msg::YawRateReference absurd = reference(0, 0.1);
  absurd.u_ref = 1e200;
  std::optional<msg::ActuatorCommand> command;
  ASSERT_NO_THROW(command = service.on_reference(absurd, 0.0));
  EXPECT_FALSE(command.has_value());
  EXPECT_EQ(service.counters().rejected, 1u);
  EXPECT_EQ(service.counters().received, 1u);  // the NavState only
  EXPECT_NE(service.counters().last_problem.find("feedforward"), std::string::npos);

  // The refused reference is not the one a later hold keeps the surge of.
  ASSERT_TRUE(service.on_reference(reference(1, 0.1), 0.1).has_value());
  std::vector<msg::ActuatorCommand> held;
  ASSERT_NO_THROW(held = service.poll(1.0));
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].mode, msg::ActuatorMode::kSafeHold);
  EXPECT_TRUE(std::isfinite(held[0].surge_force));
}

TEST(LowLevelService, LockstepHoldsAfterARefusedReference) {
  LowLevelServiceOptions options;
  options.actuation = vehicle::ActuationKind::kForceAndTorque;
  options.lockstep = true;
  options.reference_timeout = 0.1;
  LowLevelService service(options);
  msg::YawRateReference absurd = reference(0, 0.1);
  absurd.u_ref = 1e200;
  EXPECT_FALSE(service.on_reference(absurd, 0.0));  // stored: waits for NavState 0
  std::optional<msg::ActuatorCommand> command;
  ASSERT_NO_THROW(command = service.on_nav_state(nav(0), 0.0));
  EXPECT_FALSE(command.has_value());  // refused by the controller
  EXPECT_EQ(service.counters().rejected, 1u);
  const auto held = service.poll(0.2);
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].seq, 0u);
  EXPECT_EQ(held[0].mode, msg::ActuatorMode::kSafeHold);
  EXPECT_TRUE(std::isfinite(held[0].surge_force));
  EXPECT_TRUE(std::isfinite(held[0].yaw_torque));
}

}  // namespace
}  // namespace mpcg::low_level
