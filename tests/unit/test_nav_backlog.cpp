// NavBacklog: the order a loaded guidance_server answers the NavStates it
// has taken in. A vehicle under way is answered before a flood of new ids,
// a vehicle's newer sample replaces its pending one, the rest keep their
// arrival order.
#include <gtest/gtest.h>

#include <vector>

#include "mpcg/guidance_service/guidance_service.hpp"
#include "mpcg/guidance_service/nav_backlog.hpp"
#include "support/missions.hpp"

namespace mpcg::guidance_service {
namespace {

using test::nav_sample;

std::vector<std::string> drain(NavBacklog& backlog) {
  std::vector<std::string> order;
  while (const auto nav = backlog.next()) {
    order.push_back(nav->vehicle_id + "#" + std::to_string(nav->seq));
  }
  return order;
}

TEST(NavBacklog, VehiclesUnderWayGoFirstTheRestInArrivalOrder) {
  NavBacklog backlog;
  backlog.add(nav_sample("fake-0", 0), false);
  backlog.add(nav_sample("fake-1", 0), false);
  backlog.add(nav_sample("real", 7), true);
  backlog.add(nav_sample("fake-2", 0), false);
  backlog.add(nav_sample("other", 3), true);
  EXPECT_EQ(backlog.size(), 5u);
  EXPECT_EQ(drain(backlog),
            (std::vector<std::string>{"real#7", "other#3", "fake-0#0", "fake-1#0", "fake-2#0"}));
  EXPECT_TRUE(backlog.empty());
  EXPECT_FALSE(backlog.next().has_value());
}

TEST(NavBacklog, ANewerSampleReplacesTheVehiclesPendingOneInItsPlace) {
  NavBacklog backlog;
  backlog.add(nav_sample("a", 1), true);
  backlog.add(nav_sample("b", 1), true);
  backlog.add(nav_sample("a", 2), true);
  backlog.add(nav_sample("a", 3), true);
  EXPECT_EQ(backlog.size(), 2u);
  EXPECT_EQ(backlog.superseded(), 2u);
  EXPECT_EQ(drain(backlog), (std::vector<std::string>{"a#3", "b#1"}));
}

TEST(NavBacklog, ASampleTakenBetweenAnswersOvertakesTheFloodLeft) {
  // The server's round: take, answer one, take again, ...
  NavBacklog backlog;
  for (int i = 0; i < 100; ++i) backlog.add(nav_sample("fake-" + std::to_string(i), 0), false);
  std::vector<std::string> answered;
  answered.push_back(backlog.next()->vehicle_id);  // fake-0
  backlog.add(nav_sample("real", 8), true);
  answered.push_back(backlog.next()->vehicle_id);
  answered.push_back(backlog.next()->vehicle_id);
  EXPECT_EQ(answered, (std::vector<std::string>{"fake-0", "real", "fake-1"}));
  EXPECT_EQ(backlog.size(), 98u);
}

TEST(NavBacklog, UnderWayIsAnOpenSessionWithAMissionThatHasAnswered) {
  GuidanceService service;
  EXPECT_FALSE(service.under_way("v"));
  ASSERT_TRUE(service.on_mission(test::line_mission("v", {{0, 0}, {20, 0}})));
  EXPECT_FALSE(service.under_way("v"));  // no NavState answered yet
  ASSERT_TRUE(service.on_nav_state(nav_sample("v", 0), 0.0).has_value());
  EXPECT_TRUE(service.under_way("v"));
  EXPECT_FALSE(service.under_way("w"));
}

}  // namespace
}  // namespace mpcg::guidance_service
