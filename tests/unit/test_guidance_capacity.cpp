// GuidanceService capacity and session lifetime without any middleware
// (issue 17): a new vehicle beyond --max-vehicles is refused and counted,
// a session without NavState for session_timeout closes and frees its room.
#include <gtest/gtest.h>

#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"
#include "support/missions.hpp"

namespace mpcg::guidance_service {
namespace {

using test::line_mission;

msg::NavState nav_of(const std::string& id, std::uint64_t seq) {
  msg::NavState n;
  n.vehicle_id = id;
  n.seq = seq;
  n.stamp = msg::Time::from_seconds(0.125 * static_cast<double>(seq));
  n.x = 1.0;
  n.y = 0.5;
  n.u = 0.5;
  return n;
}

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
  EXPECT_FALSE(service.on_nav_state(nav_of("c", 0), 1.0).has_value());
  EXPECT_TRUE(service.on_nav_state(nav_of("a", 0), 1.0).has_value());
  EXPECT_EQ(service.capacity().refused, 2u);
  EXPECT_EQ(service.counters().rejected, 3u);
}

TEST(GuidanceCapacity, ASilentSessionClosesAndFreesItsRoom) {
  GuidanceService service(fleet(2, 30.0));
  service.on_mission(line_mission("a"));
  ASSERT_TRUE(service.on_nav_state(nav_of("a", 0), 10.0).has_value());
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
  // Gone: a's NavState is an unknown vehicle's now; the room is free again.
  EXPECT_FALSE(service.on_nav_state(nav_of("a", 1), 51.0).has_value());
  EXPECT_TRUE(service.on_mission(line_mission("c")));
  EXPECT_TRUE(service.on_mission(line_mission("d")));
  EXPECT_EQ(service.capacity().refused, 0u);
}

TEST(GuidanceCapacity, AClosedSessionGetsNoMoreStaleReferences) {
  GuidanceServiceOptions options = fleet(4, 5.0);
  options.stale_after = 0.5;
  GuidanceService service(options);
  for (const char* id : {"a", "b", "c"}) {
    service.on_mission(line_mission(id));
    service.on_nav_state(nav_of(id, 0), 10.0);
  }
  EXPECT_EQ(service.stale_references(11.0).size(), 3u);
  service.on_nav_state(nav_of("a", 1), 14.0);               // a comes back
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
    ASSERT_TRUE(service.on_nav_state(nav_of("a", seq), now).has_value());
    EXPECT_TRUE(service.close_idle_sessions(now + 0.9).empty()) << seq;
  }
  EXPECT_EQ(service.capacity().expired, 0u);
}

TEST(GuidanceCapacity, TimeoutZeroKeepsEverySession) {
  GuidanceService service(fleet(2, 0.0));
  service.on_mission(line_mission("a"));
  service.on_nav_state(nav_of("a", 0), 0.0);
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
