// VehicleSimulator without DDS: the safe command when commands go stale,
// save and resume, and the measured NavState (noise drawn once per seq,
// the same for the same seed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mpcg/common/input_error.hpp"
#include "mpcg/vehicle_service/vehicle_simulator.hpp"

namespace mpcg::vehicle_service {
namespace {

scenarios::Scenario scenario() {
  scenarios::Scenario s;
  s.waypoints = {{0, 0}, {100, 0}};
  s.beta0 = 0.0;
  s.current = {0.0, 0.0};
  return s;
}

msg::ActuatorCommand turn(std::uint64_t seq, double yaw_rate = 0.1) {
  msg::ActuatorCommand c;
  c.vehicle_id = "v";
  c.seq = seq;
  c.surge_speed = 0.4;
  c.yaw_rate = yaw_rate;
  return c;
}

TEST(VehicleSimulator, LockstepGoesOnWithTheSafeCommandAfterTheTimeout) {
  VehicleSimulator sim(scenario(), "v", true, 0.2);
  sim.published(0.0);
  EXPECT_FALSE(sim.command_stale(100.0));  // no command yet: start-up, wait
  ASSERT_TRUE(sim.apply(turn(0), 0.01));
  sim.step(0.01);
  EXPECT_NEAR(sim.state().r, 0.1, 1e-15);
  sim.published(1.0);
  EXPECT_FALSE(sim.command_stale(1.15));
  EXPECT_TRUE(sim.command_stale(1.25));
  sim.step(1.25);
  EXPECT_EQ(sim.state().r, 0.0);  // no turn
  EXPECT_EQ(sim.state().u, 0.4);  // the surge held
  EXPECT_EQ(sim.safe_steps(), 1u);
  EXPECT_EQ(sim.counters().deadline_misses, 1u);
  EXPECT_TRUE(sim.holding());
  sim.published(2.0);
  sim.step(2.5);  // a second sample of the same episode
  EXPECT_EQ(sim.safe_steps(), 2u);
  EXPECT_EQ(sim.counters().deadline_misses, 1u);
  EXPECT_FALSE(sim.apply(turn(1), 2.6));  // a late answer to an older seq
  ASSERT_TRUE(sim.apply(turn(3, -0.05), 2.6));
  EXPECT_FALSE(sim.holding());
  sim.step(2.6);
  EXPECT_NEAR(sim.state().r, -0.05, 1e-15);
  EXPECT_EQ(sim.safe_steps(), 2u);
}

TEST(VehicleSimulator, RealTimeHoldsOnceTheLastCommandIsOld) {
  VehicleSimulator sim(scenario(), "v", false, 0.5);
  ASSERT_TRUE(sim.apply(turn(7), 10.0));
  sim.step(10.4);
  EXPECT_NEAR(sim.state().r, 0.1, 1e-15);
  sim.step(10.6);
  EXPECT_EQ(sim.state().r, 0.0);
  EXPECT_EQ(sim.safe_steps(), 1u);
}

TEST(VehicleSimulator, ResumesWhereItWasSaved) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("mpcg-vehicle-state-" + std::to_string(::getpid()));
  VehicleSimulator a(scenario(), "v", true);
  for (std::uint64_t k = 0; k < 5; ++k) {
    ASSERT_TRUE(a.apply(turn(k), 0.0));
    a.step(0.0);
  }
  a.save(file);
  VehicleSimulator b(scenario(), "v", true);
  EXPECT_TRUE(b.resume(file));
  EXPECT_EQ(b.seq(), 5u);
  EXPECT_EQ(b.state().x, a.state().x);
  EXPECT_EQ(b.state().psi, a.state().psi);
  EXPECT_EQ(b.nav_state(b.simulation_stamp()), a.nav_state(a.simulation_stamp()));
  std::ofstream(file) << "garbage\n";
  EXPECT_THROW(b.resume(file), InputError);
  std::filesystem::remove(file);
  EXPECT_FALSE(b.resume(file));  // none: start afresh
}

TEST(VehicleSimulator, NoiseIsDrawnOncePerSampleAndRepeatsWithTheSeed) {
  scenarios::Scenario noisy = scenario();
  noisy.navigation.position_sigma = 0.1;
  noisy.navigation.heading_sigma = 0.02;
  noisy.navigation.yaw_rate_sigma = 0.01;
  noisy.navigation.surge_sigma = 0.01;
  noisy.navigation.seed = 3;
  VehicleSimulator a(noisy, "v", true), b(noisy, "v", true);
  noisy.navigation.seed = 4;
  VehicleSimulator c(noisy, "v", true);
  const msg::NavState first = a.nav_state(a.simulation_stamp());
  EXPECT_EQ(a.nav_state(a.simulation_stamp()), first);  // a repeat: the same numbers
  EXPECT_NE(first.x, a.state().x);
  EXPECT_NE(first.psi, a.state().psi);
  EXPECT_NE(first.u, a.state().u);
  for (std::uint64_t k = 0; k < 3; ++k) {
    for (VehicleSimulator* sim : {&a, &b, &c}) {
      sim->apply(turn(k), 0.0);
      sim->step(0.0);
    }
  }
  EXPECT_EQ(a.nav_state(a.simulation_stamp()), b.nav_state(b.simulation_stamp()));
  EXPECT_NE(a.nav_state(a.simulation_stamp()).x, c.nav_state(c.simulation_stamp()).x);
  EXPECT_EQ(a.state().x, c.state().x);  // the truth does not depend on the noise
}

TEST(VehicleSimulator, RejectsABadCommandTimeout) {
  EXPECT_THROW(VehicleSimulator(scenario(), "v", true, 0.0), InputError);
}

}  // namespace
}  // namespace mpcg::vehicle_service
