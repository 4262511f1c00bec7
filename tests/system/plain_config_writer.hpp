// A Mission and GuidanceConfig writer the project did not write: a plain
// Cyclone DDS C participant on the generated mpcg types, with the QoS the
// topics need (reliable, transient local, keep last 1), not mpcg_dds's
// layer. Every field is set here from the IDL's own names, so a test can
// send what an attacker or a third-party tool would (Tp = 1e300, ...).
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "mpcg/dds/participant.hpp"  // cyclone_loopback_config() only
#include "mpcg_idl/cyclone/mpcg.h"

namespace mpcg::system_test {

class PlainCycloneConfigWriter {
 public:
  explicit PlainCycloneConfigWriter(int domain) {
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain),
                                dds::cyclone_loopback_config().c_str());
    if (domain_ == DDS_RETCODE_PRECONDITION_NOT_MET) domain_ = 0;  // the process has it already
    check(domain_, "create domain");
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    check(participant_, "create participant");
    missions_ = make_writer(&mpcg_Mission_desc, "mpcg/mission");
    configs_ = make_writer(&mpcg_GuidanceConfig_desc, "mpcg/guidance_config");
  }
  ~PlainCycloneConfigWriter() { dds_delete(domain_ > 0 ? domain_ : participant_); }
  PlainCycloneConfigWriter(const PlainCycloneConfigWriter&) = delete;
  PlainCycloneConfigWriter& operator=(const PlainCycloneConfigWriter&) = delete;

  /// A waypoint mission of the MPC law.
  void write_mission(const std::string& vehicle, std::uint32_t id, std::vector<mpcg_Point2> points,
                     double surge_speed, double switch_distance = 0.0) {
    mpcg_Mission m{};
    vehicle.copy(m.vehicle_id, sizeof m.vehicle_id - 1);
    m.mission_id = id;
    m.kind = mpcg_MISSION_KIND_WAYPOINTS;
    m.waypoints._length = m.waypoints._maximum = static_cast<std::uint32_t>(points.size());
    m.waypoints._buffer = points.data();
    m.waypoints._release = false;
    m.surge_speed = surge_speed;
    m.guidance_law = mpcg_GUIDANCE_LAW_MPC;
    m.switch_distance = switch_distance;
    check(dds_write(missions_, &m), "write Mission");
  }

  /// The guidance defaults (docs/dds.md), then `Tp` and `r_max` as given.
  void write_config(const std::string& vehicle, std::uint32_t id, double Tp, double r_max) {
    mpcg_GuidanceConfig c{};
    vehicle.copy(c.vehicle_id, sizeof c.vehicle_id - 1);
    c.config_id = id;
    c.Tp = Tp;
    c.Nsteps = 10;
    c.horizon_mode = mpcg_HORIZON_MODE_ACADO;
    c.Ts = 0.125;
    c.model = mpcg_PREDICTION_MODEL_LINEAR;
    c.use_dint = true;
    c.Kd = 1.0;
    c.Kbeta = 0.001;
    c.Kdint = 0.01;
    c.r_max = r_max;
    c.beta_bound = 3.141592653589793;
    c.collocation_degree = 3;
    c.elements_per_interval = 1;
    c.max_solve_time = 0.1;
    c.tol = 1e-6;
    c.acceptable_tol = 1e-4;
    c.max_iter = 100;
    c.current_estimator = {0.02, 0.005, 0.5, 13.8155, 5, 0.3, 10.0, 30, 0.03};
    check(dds_write(configs_, &c), "write GuidanceConfig");
  }

 private:
  dds_entity_t make_writer(const dds_topic_descriptor_t* type, const char* name) {
    const dds_entity_t topic = dds_create_topic(participant_, type, name, nullptr, nullptr);
    check(topic, std::string("create topic ") + name);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
    dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(qos, 1, &xcdr1);
    const dds_entity_t writer = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    check(writer, std::string("create writer ") + name);
    return writer;
  }
  static void check(dds_return_t rc, const std::string& what) {
    if (rc < 0) throw std::runtime_error("Cyclone: " + what + ": " + dds_strretcode(-rc));
  }
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t missions_ = 0;
  dds_entity_t configs_ = 0;
};

}  // namespace mpcg::system_test
