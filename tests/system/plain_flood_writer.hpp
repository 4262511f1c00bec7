// A flood of vehicle ids from a participant the project did not write: a
// plain Cyclone DDS C participant on the generated mpcg types with the
// project's QoS (reliable; Missions transient-local), not mpcg_dds's
// publish/subscribe layer. One writer per topic registers every id, and keeps
// them registered for as long as it lives, as issue 17's attacker did. The
// participant's set-up: plain_cyclone.hpp.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "mpcg_idl/cyclone/mpcg.h"
#include "plain_cyclone.hpp"

namespace mpcg::system_test {

class PlainCycloneFlood {
 public:
  // The project's profiles (docs/dds.md): a reader matches only a writer
  // offering at least its reliability, durability, deadline and lease.
  explicit PlainCycloneFlood(int domain)
      : participant_(domain),
        missions_(participant_.create_writer(
            &mpcg_Mission_desc, "mpcg/mission",
            {DDS_RELIABILITY_RELIABLE, DDS_MSECS(100), DDS_DURABILITY_TRANSIENT_LOCAL, std::nullopt,
             std::nullopt})),
        navs_(participant_.create_writer(&mpcg_NavState_desc, "mpcg/nav_state",
                                         {DDS_RELIABILITY_RELIABLE, DDS_MSECS(100),
                                          DDS_DURABILITY_VOLATILE, DDS_MSECS(500), DDS_SECS(1)})) {}

  /// A valid two-waypoint mission of `vehicle`, far from the real one's.
  void write_mission(const std::string& vehicle) {
    mpcg_Mission mission{};
    copy_vehicle_id(vehicle, mission.vehicle_id);
    mission.mission_id = 1;
    mission.kind = mpcg_MISSION_KIND_WAYPOINTS;
    mpcg_Point2 points[2] = {{1000.0, 1000.0}, {1000.0, 1100.0}};
    mission.waypoints._length = 2;
    mission.waypoints._maximum = 2;
    mission.waypoints._buffer = points;
    mission.waypoints._release = false;
    mission.surge_speed = 0.5;
    mission.guidance_law = mpcg_GUIDANCE_LAW_MPC;
    cyclone_check(dds_write(missions_, &mission), "write Mission");
  }

  /// A valid NavState of `vehicle` at the start of its mission.
  void write_nav(const std::string& vehicle, std::uint64_t seq, double stamp) {
    mpcg_NavState nav{};
    copy_vehicle_id(vehicle, nav.vehicle_id);
    nav.seq = seq;
    nav.stamp.sec = static_cast<std::int32_t>(stamp);
    nav.stamp.nanosec =
        static_cast<std::uint32_t>((stamp - static_cast<double>(nav.stamp.sec)) * 1e9);
    nav.x = 1000.0;
    nav.y = 1000.0;
    nav.psi = 1.5707963267948966;
    nav.u = 0.5;
    nav.quality = 1.0;
    cyclone_check(dds_write(navs_, &nav), "write NavState");
  }

  /// Readers matched by the NavState writer (the server, the controller...).
  std::uint32_t nav_readers() const {
    dds_publication_matched_status_t status{};
    cyclone_check(dds_get_publication_matched_status(navs_, &status), "matched status");
    return status.current_count;
  }

 private:
  PlainCycloneParticipant participant_;
  dds_entity_t missions_;
  dds_entity_t navs_;
};

}  // namespace mpcg::system_test
