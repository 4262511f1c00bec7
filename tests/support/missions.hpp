// Test helper: the plain waypoint mission the service and system tests send.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mpcg/dds/messages.hpp"

namespace mpcg::test {

/// A waypoint mission (mission_id 1) for `vehicle` at the default scenarios'
/// 0.5 m/s.
inline msg::Mission line_mission(const std::string& vehicle,
                                 std::vector<msg::Point2> waypoints = {{0, 0}, {50, 0}}) {
  msg::Mission mission;
  mission.vehicle_id = vehicle;
  mission.mission_id = 1;
  mission.waypoints = std::move(waypoints);
  mission.surge_speed = 0.5;
  return mission;
}

/// A NavState of `vehicle` (sample `seq`, Ts = 0.125 s apart) at rest
/// beside the start of line_mission's first line, at its speed.
inline msg::NavState nav_sample(const std::string& vehicle, std::uint64_t seq) {
  msg::NavState nav;
  nav.vehicle_id = vehicle;
  nav.seq = seq;
  nav.stamp = msg::Time::from_seconds(0.125 * static_cast<double>(seq));
  nav.x = 1.0;
  nav.y = 0.5;
  nav.u = 0.5;
  return nav;
}

}  // namespace mpcg::test
