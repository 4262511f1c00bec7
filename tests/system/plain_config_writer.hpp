// A Mission and GuidanceConfig writer the project did not write: a plain
// Cyclone DDS C participant on the generated mpcg types, with the QoS the
// topics need (reliable, transient local, keep last 1), not mpcg_dds's
// layer. Every field is set here from the IDL's own names, so a test can
// send what an attacker or a third-party tool would (Tp = 1e300, ...). The
// participant's set-up: plain_cyclone.hpp.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "mpcg_idl/cyclone/mpcg.h"
#include "plain_cyclone.hpp"

namespace mpcg::system_test {

class PlainCycloneConfigWriter {
 public:
  explicit PlainCycloneConfigWriter(int domain)
      : participant_(domain),
        missions_(participant_.create_writer(&mpcg_Mission_desc, "mpcg/mission", kQos)),
        configs_(
            participant_.create_writer(&mpcg_GuidanceConfig_desc, "mpcg/guidance_config", kQos)) {}

  /// A waypoint mission of the MPC law.
  void write_mission(const std::string& vehicle, std::uint32_t id, std::vector<mpcg_Point2> points,
                     double surge_speed, double switch_distance = 0.0) {
    mpcg_Mission m{};
    copy_vehicle_id(vehicle, m.vehicle_id);
    m.mission_id = id;
    m.kind = mpcg_MISSION_KIND_WAYPOINTS;
    m.waypoints._length = m.waypoints._maximum = static_cast<std::uint32_t>(points.size());
    m.waypoints._buffer = points.data();
    m.waypoints._release = false;
    m.surge_speed = surge_speed;
    m.guidance_law = mpcg_GUIDANCE_LAW_MPC;
    m.switch_distance = switch_distance;
    cyclone_check(dds_write(missions_, &m), "write Mission");
  }

  /// The guidance defaults (docs/dds.md), then `Tp` and `r_max` as given.
  void write_config(const std::string& vehicle, std::uint32_t id, double Tp, double r_max) {
    mpcg_GuidanceConfig c{};
    copy_vehicle_id(vehicle, c.vehicle_id);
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
    cyclone_check(dds_write(configs_, &c), "write GuidanceConfig");
  }

 private:
  static constexpr PlainWriterQos kQos = {DDS_RELIABILITY_RELIABLE, DDS_SECS(1),
                                          DDS_DURABILITY_TRANSIENT_LOCAL, std::nullopt,
                                          std::nullopt};
  PlainCycloneParticipant participant_;
  dds_entity_t missions_;
  dds_entity_t configs_;
};

}  // namespace mpcg::system_test
