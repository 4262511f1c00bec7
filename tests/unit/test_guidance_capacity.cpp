// GuidanceService capacity and session lifetime without any middleware
// (issue 17): a new vehicle beyond --max-vehicles is refused and counted,
// a session without NavState for session_timeout closes and frees its room.
#include <gtest/gtest.h>

#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"
#include "support/missions.hpp"

namespace mpcg::guidance_service {
namespace {

using test::nav_sample;

using test::line_mission;

GuidanceServiceOptions fleet(std::size_t max_vehicles, double session_timeout) {
  GuidanceServiceOptions options;
  options.max_vehicles = max_vehicles;
  options.session_timeout = session_timeout;
  return options;
}

msg::GuidanceConfig config_of(const std::string& id) {
  msg::GuidanceConfig config;
  config.vehicle_id = id;
  config.config_id = 1;
  return config;
}

TEST(GuidanceCapacity, ANewVehicleBeyondTheFleetIsRefusedAndCounted) {
  GuidanceService service(fleet(2, 60.0));
  EXPECT_TRUE(service.on_mission(line_mission("a")));
  EXPECT_TRUE(service.on_mission(line_mission("b")));
  EXPECT_FALSE(service.on_mission(line_mission("c")));
  EXPECT_FALSE(service.on_config(config_of("d")));
  EXPECT_EQ(service.capacity().refused, 2u);
  EXPECT_EQ(service.capacity().sessions, 2u);
  EXPECT_EQ(service.counters().rejected, 2u);
  EXPECT_NE(service.counters().last_problem.find("max-vehicles"), std::string::npos)
      << service.counters().last_problem;
  EXPECT_EQ(service.vehicle_ids(), (std::vector<std::string>{"a", "b"}));
  // The vehicles served keep being served: a new mission, a configuration.
  msg::Mission second = line_mission("a", {{0, 0}, {0, 40}});
  second.mission_id = 2;
  EXPECT_TRUE(service.on_mission(second));
  EXPECT_TRUE(service.on_config(config_of("b")));
  // The refused one has no session: its NavState is refused, not answered.
  EXPECT_FALSE(service.on_nav_state(nav_sample("c", 0), 1.0).has_value());
  EXPECT_TRUE(service.on_nav_state(nav_sample("a", 0), 1.0).has_value());
  EXPECT_EQ(service.capacity().refused, 2u);
  EXPECT_EQ(service.counters().rejected, 3u);
}

TEST(GuidanceCapacity, ASilentSessionClosesAndFreesItsRoom) {
  GuidanceService service(fleet(2, 30.0));
  service.on_mission(line_mission("a"));
  ASSERT_TRUE(service.on_nav_state(nav_sample("a", 0), 10.0).has_value());
  service.on_mission(line_mission("b"));  // never sends a NavState
  // b's silence counts from the first pass after it opened (20 s).
  EXPECT_TRUE(service.close_idle_sessions(20.0).empty());
  EXPECT_TRUE(service.close_idle_sessions(40.0).empty());  // a: 30 s, not more
  EXPECT_EQ(service.close_idle_sessions(40.5), (std::vector<std::string>{"a"}));
  EXPECT_EQ(service.capacity().sessions, 1u);
  EXPECT_TRUE(service.close_idle_sessions(50.0).empty());
  EXPECT_EQ(service.close_idle_sessions(50.5), (std::vector<std::string>{"b"}));
  EXPECT_EQ(service.capacity().expired, 2u);
  EXPECT_EQ(service.capacity().sessions, 0u);
  EXPECT_TRUE(service.vehicle_ids().empty());
  EXPECT_EQ(service.closed_vehicle_ids(), (std::vector<std::string>{"a", "b"}));
  // The room is free again: two new vehicles fly.
  EXPECT_TRUE(service.on_mission(line_mission("c")));
  EXPECT_TRUE(service.on_mission(line_mission("d")));
  EXPECT_EQ(service.capacity().refused, 0u);
  // A closed vehicle coming back now finds no room: refused and counted.
  EXPECT_FALSE(service.on_nav_state(nav_sample("a", 1), 51.0).has_value());
  EXPECT_EQ(service.capacity().refused, 1u);
  EXPECT_EQ(service.capacity().sessions, 2u);
}

msg::NavState nav_at(const std::string& id, std::uint64_t seq, double x, double y, double psi) {
  msg::NavState n = nav_sample(id, seq);
  n.x = x;
  n.y = y;
  n.psi = psi;
  return n;
}

// Out along y = 0, up to x = 50, y = 4, back along y = 4 (line 2). A
// vehicle on the way back at y = 1.5 is nearest to line 0.
const std::vector<msg::Point2> kOutAndBack = {{0, 0}, {50, 0}, {50, 4}, {0, 4}};

// Flies `id` out and onto the way back (seq 0..); returns the next seq.
std::uint64_t fly_to_the_way_back(GuidanceService& service, const std::string& id, double now) {
  std::uint64_t seq = 0;
  for (double x = 0.0; x <= 50.0; x += 2.5) service.on_nav_state(nav_at(id, seq++, x, 0, 0), now);
  for (double y = 0.5; y <= 4.0; y += 0.5)
    service.on_nav_state(nav_at(id, seq++, 50.5, y, 1.5707963), now);
  for (double x = 48.0; x >= 30.0; x -= 2.0)
    service.on_nav_state(nav_at(id, seq++, x, 2.5, 3.1415926), now);
  return seq;
}

TEST(GuidanceCapacity, AClosedVehicleComesBackOnItsLegWithoutSendingItsMissionAgain) {
  GuidanceService service(fleet(2, 5.0));
  ASSERT_TRUE(service.on_mission(line_mission("a", kOutAndBack)));
  std::uint64_t seq = fly_to_the_way_back(service, "a", 10.0);
  const auto on_the_way_back = service.on_nav_state(nav_at("a", seq++, 30.0, 2.5, 3.14), 10.0);
  ASSERT_TRUE(on_the_way_back.has_value());
  ASSERT_EQ(on_the_way_back->active_line, 2);

  EXPECT_EQ(service.close_idle_sessions(15.5), (std::vector<std::string>{"a"}));
  EXPECT_TRUE(service.vehicle_ids().empty());
  // Still in the progress (the state file keeps it while it is away).
  ASSERT_EQ(service.progress().size(), 1u);
  EXPECT_TRUE(service.progress()[0].same_leg(VehicleProgress{"a", 1, 2, false}));

  // Back after 20 s at y = 1.5: the leg it was on, not the nearest line (a
  // fresh session takes line 0).
  const msg::NavState back = nav_at("a", seq + 160, 28.0, 1.5, 3.14);
  const auto answer = service.on_nav_state(back, 30.0);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->active_line, 2);
  EXPECT_EQ(service.vehicle_ids(), (std::vector<std::string>{"a"}));
  EXPECT_TRUE(service.closed_vehicle_ids().empty());

  GuidanceService fresh(fleet(2, 5.0));
  fresh.on_mission(line_mission("a", kOutAndBack));
  EXPECT_EQ(fresh.on_nav_state(back, 30.0)->active_line, 0);
}

TEST(GuidanceCapacity, AClosedVehicleKeepsItsConfigurationAndANewMissionReplacesTheOld) {
  GuidanceService service(fleet(2, 5.0));
  msg::GuidanceConfig config = config_of("a");
  config.Kd = 3.0;
  ASSERT_TRUE(service.on_config(config));
  ASSERT_TRUE(service.on_mission(line_mission("a", kOutAndBack)));
  ASSERT_TRUE(service.on_nav_state(nav_at("a", 0, 1, 0.5, 0), 10.0).has_value());
  ASSERT_EQ(service.close_idle_sessions(16.0).size(), 1u);
  ASSERT_TRUE(service.on_nav_state(nav_at("a", 100, 1, 0.5, 0), 20.0).has_value());
  ASSERT_TRUE(service.config_settings("a").has_value());
  EXPECT_EQ(service.config_settings("a")->Kd, 3.0);

  // Closed again; this time the vehicle sends a different mission: line 0 of it.
  ASSERT_EQ(service.close_idle_sessions(26.0).size(), 1u);
  msg::Mission other = line_mission("a", {{0, 10}, {50, 10}, {50, 20}});
  other.mission_id = 2;
  ASSERT_TRUE(service.on_mission(other));
  const auto answer = service.on_nav_state(nav_at("a", 200, 40, 12, 0), 27.0);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->active_line, 0);
  EXPECT_NEAR(answer->d, 2.0, 1e-9);  // 2 m left of y = 10, heading east
  EXPECT_EQ(service.config_settings("a")->Kd, 3.0);
  EXPECT_TRUE(service.closed_vehicle_ids().empty());
}

TEST(GuidanceCapacity, ClosedSessionsAreKeptForTheFleetSizeAtMost) {
  GuidanceService service(fleet(2, 5.0));
  double now = 0.0;
  for (const char* id : {"a", "b", "c"}) {
    ASSERT_TRUE(service.on_mission(line_mission(id)));
    ASSERT_TRUE(service.on_nav_state(nav_sample(id, 0), now).has_value());
    now += 10.0;
    ASSERT_EQ(service.close_idle_sessions(now), (std::vector<std::string>{id}));
  }
  // a closed first and is forgotten: its NavState is an unknown vehicle's.
  EXPECT_EQ(service.closed_vehicle_ids(), (std::vector<std::string>{"b", "c"}));
  EXPECT_FALSE(service.on_nav_state(nav_sample("a", 1), now).has_value());
  EXPECT_NE(service.counters().last_problem.find("unknown vehicle"), std::string::npos);
  EXPECT_TRUE(service.on_nav_state(nav_sample("b", 1), now).has_value());
  EXPECT_EQ(service.capacity().expired, 3u);
}

TEST(GuidanceCapacity, AConfigurationGetsTheServersSolveBudgetAtMost) {
  GuidanceServiceOptions options = fleet(2, 5.0);
  options.mpc_defaults.ipopt.max_solve_time = 0.1;
  GuidanceService service(options);
  msg::GuidanceConfig config = config_of("a");
  config.max_solve_time = 5.0;  // in range, but every other vehicle would wait for it
  ASSERT_TRUE(service.on_config(config));
  EXPECT_EQ(service.config_settings("a")->ipopt.max_solve_time, 0.1);
  config.config_id = 2;
  config.max_solve_time = 0.05;  // less is the vehicle's own choice
  ASSERT_TRUE(service.on_config(config));
  EXPECT_EQ(service.config_settings("a")->ipopt.max_solve_time, 0.05);
}

TEST(GuidanceCapacity, AClosedSessionGetsNoMoreStaleReferences) {
  GuidanceServiceOptions options = fleet(4, 5.0);
  options.stale_after = 0.5;
  GuidanceService service(options);
  for (const char* id : {"a", "b", "c"}) {
    service.on_mission(line_mission(id));
    service.on_nav_state(nav_sample(id, 0), 10.0);
  }
  EXPECT_EQ(service.stale_references(11.0).size(), 3u);
  service.on_nav_state(nav_sample("a", 1), 14.0);           // a comes back
  EXPECT_EQ(service.close_idle_sessions(15.5).size(), 2u);  // b and c: 5.5 s
  const std::vector<msg::YawRateReference> stale = service.stale_references(15.5);
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].vehicle_id, "a");
  EXPECT_EQ(service.capacity().expired, 2u);
}

TEST(GuidanceCapacity, ALiveVehicleNeverCloses) {
  GuidanceService service(fleet(1, 1.0));
  service.on_mission(line_mission("a"));
  for (std::uint64_t seq = 0; seq < 80; ++seq) {
    const double now = 0.125 * static_cast<double>(seq);
    ASSERT_TRUE(service.on_nav_state(nav_sample("a", seq), now).has_value());
    EXPECT_TRUE(service.close_idle_sessions(now + 0.9).empty()) << seq;
  }
  EXPECT_EQ(service.capacity().expired, 0u);
}

TEST(GuidanceCapacity, TimeoutZeroKeepsEverySession) {
  GuidanceService service(fleet(2, 0.0));
  service.on_mission(line_mission("a"));
  service.on_nav_state(nav_sample("a", 0), 0.0);
  EXPECT_TRUE(service.close_idle_sessions(0.0).empty());
  EXPECT_TRUE(service.close_idle_sessions(1e6).empty());
  EXPECT_EQ(service.capacity().sessions, 1u);
}

TEST(GuidanceCapacity, BadCapacitySettingsAreNamed) {
  try {
    GuidanceService service(fleet(0, 30.0));
    FAIL() << "max_vehicles 0 accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "max-vehicles");
  }
  try {
    GuidanceService service(fleet(4, -1.0));
    FAIL() << "session_timeout -1 accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "session-timeout");
  }
}

}  // namespace
}  // namespace mpcg::guidance_service
