// A flood of vehicle ids from a participant the project did not write: a
// plain Cyclone DDS C participant on the generated mpcg types with the
// project's QoS (reliable; Missions transient-local), not mpcg_dds's
// publish/subscribe layer. One writer per topic registers every id, and keeps
// them registered for as long as it lives, as issue 17's attacker did. Only
// the loopback configuration text is shared with the project.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "mpcg/dds/participant.hpp"  // cyclone_loopback_config() only
#include "mpcg_idl/cyclone/mpcg.h"

namespace mpcg::system_test {

class PlainCycloneFlood {
 public:
  explicit PlainCycloneFlood(int domain) {
    // One domain per id and process: share it if this process has one.
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain),
                                dds::cyclone_loopback_config().c_str());
    if (domain_ == DDS_RETCODE_PRECONDITION_NOT_MET) domain_ = 0;
    check(domain_, "create domain");
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    check(participant_, "create participant");
    missions_ = writer(&mpcg_Mission_desc, "mpcg/mission", true);
    navs_ = writer(&mpcg_NavState_desc, "mpcg/nav_state", false);
  }
  ~PlainCycloneFlood() { dds_delete(domain_ > 0 ? domain_ : participant_); }
  PlainCycloneFlood(const PlainCycloneFlood&) = delete;
  PlainCycloneFlood& operator=(const PlainCycloneFlood&) = delete;

  /// A valid two-waypoint mission of `vehicle`, far from the real one's.
  void write_mission(const std::string& vehicle) {
    mpcg_Mission mission{};
    copy_id(vehicle, mission.vehicle_id, sizeof mission.vehicle_id);
    mission.mission_id = 1;
    mission.kind = mpcg_MISSION_KIND_WAYPOINTS;
    mpcg_Point2 points[2] = {{1000.0, 1000.0}, {1000.0, 1100.0}};
    mission.waypoints._length = 2;
    mission.waypoints._maximum = 2;
    mission.waypoints._buffer = points;
    mission.waypoints._release = false;
    mission.surge_speed = 0.5;
    mission.guidance_law = mpcg_GUIDANCE_LAW_MPC;
    check(dds_write(missions_, &mission), "write Mission");
  }

  /// A valid NavState of `vehicle` at the start of its mission.
  void write_nav(const std::string& vehicle, std::uint64_t seq, double stamp) {
    mpcg_NavState nav{};
    copy_id(vehicle, nav.vehicle_id, sizeof nav.vehicle_id);
    nav.seq = seq;
    nav.stamp.sec = static_cast<std::int32_t>(stamp);
    nav.stamp.nanosec =
        static_cast<std::uint32_t>((stamp - static_cast<double>(nav.stamp.sec)) * 1e9);
    nav.x = 1000.0;
    nav.y = 1000.0;
    nav.psi = 1.5707963267948966;
    nav.u = 0.5;
    nav.quality = 1.0;
    check(dds_write(navs_, &nav), "write NavState");
  }

  /// Readers matched by the NavState writer (the server, the controller...).
  std::uint32_t nav_readers() const {
    dds_publication_matched_status_t status{};
    check(dds_get_publication_matched_status(navs_, &status), "matched status");
    return status.current_count;
  }

 private:
  // The project's profiles (docs/dds.md): a reader matches only a writer
  // offering at least its reliability, durability, deadline and lease.
  dds_entity_t writer(const dds_topic_descriptor_t* type, const char* name, bool mission) {
    const dds_entity_t topic = dds_create_topic(participant_, type, name, nullptr, nullptr);
    check(topic, std::string("create topic ") + name);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(qos, mission ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
    if (!mission) {
      dds_qset_deadline(qos, DDS_MSECS(500));
      dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
    }
    dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(qos, 1, &xcdr1);
    const dds_entity_t w = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    check(w, std::string("create writer ") + name);
    return w;
  }

  static void copy_id(const std::string& id, char* out, std::size_t size) {
    id.copy(out, size - 1);
  }
  static void check(dds_return_t rc, const std::string& what) {
    if (rc < 0) throw std::runtime_error("Cyclone: " + what + ": " + dds_strretcode(-rc));
  }

  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t missions_ = 0;
  dds_entity_t navs_ = 0;
};

}  // namespace mpcg::system_test
