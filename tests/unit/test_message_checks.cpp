// services/checks: which received messages pass, and which field the
// InputError names for the ones that do not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"
#include "support/field_of.hpp"

namespace mpcg::checks {
namespace {

using test::field_of;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A message of type M for vehicle "a", every other field at its default.
template <class M>
M for_a() {
  M m;
  m.vehicle_id = "a";
  return m;
}

msg::NavState good_nav() {
  auto n = for_a<msg::NavState>();
  n.x = 10.0;
  n.u = 1.2;
  n.quality = 0.8;
  return n;
}

msg::Mission good_mission() {
  auto m = for_a<msg::Mission>();
  m.waypoints = {{0, 0}, {50, 0}, {50, 20}};
  m.surge_speed = 1.0;
  return m;
}

msg::Mission good_lawnmower() {
  msg::Mission m = good_mission();
  m.kind = msg::MissionKind::kLawnmower;
  m.lawnmower.leg_length = 40.0;
  m.lawnmower.spacing = 10.0;
  m.lawnmower.legs = 3;
  return m;
}

msg::YawRateReference good_reference() {
  auto r = for_a<msg::YawRateReference>();
  r.r_ref = 0.2;
  r.u_ref = 1.0;
  return r;
}

msg::ActuatorCommand good_command() {
  auto c = for_a<msg::ActuatorCommand>();
  c.surge_force = 20.0;
  c.yaw_torque = -3.0;
  return c;
}

TEST(NavStateCheck, AcceptsAPlausibleSolution) {
  EXPECT_NO_THROW(check(good_nav()));
  msg::NavState edge = good_nav();
  edge.quality = 1.0;  // the upper end of (0, 1]
  edge.x = -1.0e6;     // exactly at the position limit
  EXPECT_NO_THROW(check(edge));
}

TEST(NavStateCheck, NamesTheFirstBadField) {
  const auto refused = [](auto change) {
    msg::NavState n = good_nav();
    change(n);
    return field_of([&] { check(n); });
  };
  EXPECT_EQ(refused([](msg::NavState& n) { n.vehicle_id.clear(); }), "NavState.vehicle_id");
  EXPECT_EQ(refused([](msg::NavState& n) { n.x = kNaN; }), "NavState.x");
  EXPECT_EQ(refused([](msg::NavState& n) { n.y = 2.0e6; }), "NavState.y");
  EXPECT_EQ(refused([](msg::NavState& n) { n.psi = kInf; }), "NavState.psi");
  EXPECT_EQ(refused([](msg::NavState& n) { n.u = 25.0; }), "NavState.u");
  EXPECT_EQ(refused([](msg::NavState& n) { n.r = -11.0; }), "NavState.r");
  EXPECT_EQ(refused([](msg::NavState& n) { n.depth = 13000.0; }), "NavState.depth");
  EXPECT_EQ(refused([](msg::NavState& n) { n.quality = 0.0; }), "NavState.quality");
  EXPECT_EQ(refused([](msg::NavState& n) { n.quality = 1.5; }), "NavState.quality");
  EXPECT_EQ(refused([](msg::NavState& n) { n.quality = kNaN; }), "NavState.quality");
  // Two bad fields: the first in the message's order is named.
  EXPECT_EQ(refused([](msg::NavState& n) {
              n.x = kNaN;
              n.u = kNaN;
            }),
            "NavState.x");
}

TEST(NavStateCheck, LimitsComeFromTheCaller) {
  NavLimits tight;
  tight.max_abs_surge = 1.0;
  EXPECT_EQ(field_of([&] { check(good_nav(), tight); }), "NavState.u");
  NavLimits loose;
  loose.max_abs_position = 1.0e7;
  msg::NavState far = good_nav();
  far.x = 5.0e6;
  EXPECT_NO_THROW(check(far, loose));
  EXPECT_EQ(field_of([&] { check(far); }), "NavState.x");
}

TEST(NavStateCheck, TheReasonSaysWhatIsWrong) {
  msg::NavState n = good_nav();
  n.quality = 0.0;
  try {
    check(n);
    FAIL() << "quality 0 accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("(0, 1]"), std::string::npos) << error.what();
  }
}

TEST(MissionCheck, AcceptsWaypointsAndALawnmower) {
  EXPECT_NO_THROW(check(good_mission()));
  const auto points = mission_waypoints(good_mission());
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[2].x, 50.0);
  EXPECT_EQ(points[2].y, 20.0);
  EXPECT_NO_THROW(check(good_lawnmower()));
  EXPECT_GE(mission_waypoints(good_lawnmower()).size(), 2u);
}

TEST(MissionCheck, NamesTheFirstBadField) {
  const auto refused = [](const msg::Mission& base, auto change) {
    msg::Mission m = base;
    change(m);
    return field_of([&] { check(m); });
  };
  const msg::Mission w = good_mission();
  EXPECT_EQ(refused(w, [](msg::Mission& m) { m.vehicle_id.clear(); }), "Mission.vehicle_id");
  EXPECT_EQ(refused(w, [](msg::Mission& m) { m.surge_speed = 0.0; }), "Mission.surge_speed");
  EXPECT_EQ(refused(w, [](msg::Mission& m) { m.surge_speed = kNaN; }), "Mission.surge_speed");
  EXPECT_EQ(refused(w, [](msg::Mission& m) { m.switch_distance = -1.0; }),
            "Mission.switch_distance");
  EXPECT_EQ(refused(w, [](msg::Mission& m) { m.guidance_law = static_cast<msg::GuidanceLaw>(7); }),
            "Mission.guidance_law");
  EXPECT_EQ(refused(w, [](msg::Mission& m) { m.waypoints[1].x = kNaN; }), "Mission.waypoints[1].x");
  EXPECT_EQ(refused(w, [](msg::Mission& m) { m.waypoints[2].y = kInf; }), "Mission.waypoints[2].y");
  const msg::Mission l = good_lawnmower();
  EXPECT_EQ(refused(l, [](msg::Mission& m) { m.lawnmower.origin.x = kNaN; }),
            "Mission.lawnmower.origin.x");
  EXPECT_EQ(refused(l, [](msg::Mission& m) { m.lawnmower.heading = kInf; }),
            "Mission.lawnmower.heading");
  EXPECT_EQ(refused(l, [](msg::Mission& m) { m.lawnmower.leg_length = 0.0; }),
            "Mission.lawnmower.leg_length");
  EXPECT_EQ(refused(l, [](msg::Mission& m) { m.lawnmower.spacing = kNaN; }),
            "Mission.lawnmower.spacing");
  EXPECT_EQ(refused(l, [](msg::Mission& m) { m.lawnmower.legs = 0; }), "Mission.lawnmower.legs");
  EXPECT_EQ(refused(l,
                    [](msg::Mission& m) {
                      m.lawnmower.legs = static_cast<int>(msg::kMaxWaypoints / 2) + 1;
                    }),
            "Mission.lawnmower.legs");
}

TEST(MissionCheck, APathNeedsTwoDistinctPointsAndIsNamedInTheMessagesTerms) {
  msg::Mission empty = good_mission();
  empty.waypoints.clear();
  const std::string empty_field = field_of([&] { check(empty); });
  EXPECT_EQ(empty_field.rfind("Mission.", 0), 0u) << empty_field;
  msg::Mission one_point = good_mission();
  one_point.waypoints = {{1, 1}, {1, 1}};
  const std::string one_field = field_of([&] { check(one_point); });
  EXPECT_EQ(one_field.rfind("Mission.", 0), 0u) << one_field;
}

TEST(GuidanceConfigCheck, TheDefaultsConvertToTheSettingsTheyCarry) {
  auto config = for_a<msg::GuidanceConfig>();
  config.Tp = 20.0;
  config.Nsteps = 8;
  config.model = msg::PredictionModel::kSin;
  config.max_iter = 30;
  mpc::MpcSettings settings;
  ASSERT_NO_THROW(settings = to_mpc_settings(config, mpc::MpcSettings{}, 1.5));
  EXPECT_EQ(settings.Tp, 20.0);
  EXPECT_EQ(settings.Nsteps, 8);
  EXPECT_EQ(settings.model, mpc::PredictionModel::kSin);
  EXPECT_EQ(settings.ipopt.max_iter, 30);
  EXPECT_EQ(settings.U, 1.5);
  // And back: the same configuration (apart from the key fields).
  msg::GuidanceConfig back = to_guidance_config(settings);
  back.vehicle_id = config.vehicle_id;
  back.config_id = config.config_id;
  EXPECT_EQ(back, config);
}

TEST(GuidanceConfigCheck, NamesTheBadFieldAsTheMessageSpellsIt) {
  const auto refused = [](auto change) {
    auto c = for_a<msg::GuidanceConfig>();
    change(c);
    return field_of([&] { to_mpc_settings(c, mpc::MpcSettings{}, 1.0); });
  };
  EXPECT_EQ(refused([](msg::GuidanceConfig& c) { c.vehicle_id.clear(); }),
            "GuidanceConfig.vehicle_id");
  EXPECT_EQ(refused([](msg::GuidanceConfig& c) { c.max_solve_time = 0.0; }),
            "GuidanceConfig.max_solve_time");
  EXPECT_EQ(refused([](msg::GuidanceConfig& c) { c.tol = -1e-6; }), "GuidanceConfig.tol");
  EXPECT_EQ(refused([](msg::GuidanceConfig& c) { c.acceptable_tol = kNaN; }),
            "GuidanceConfig.acceptable_tol");
  EXPECT_EQ(refused([](msg::GuidanceConfig& c) { c.max_iter = 0; }), "GuidanceConfig.max_iter");
  // Those mpc::validate refuses, relabelled from the settings' names.
  EXPECT_EQ(refused([](msg::GuidanceConfig& c) { c.Tp = -1.0; }), "GuidanceConfig.Tp");
  EXPECT_EQ(refused([](msg::GuidanceConfig& c) { c.d_int_zone = -1.0; }),
            "GuidanceConfig.d_int_zone");
}

TEST(GuidanceConfigCheck, ARelabelledErrorKeepsItsReason) {
  auto c = for_a<msg::GuidanceConfig>();
  c.Tp = -1.0;
  try {
    to_mpc_settings(c, mpc::MpcSettings{}, 1.0);
    FAIL() << "Tp -1 accepted";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind("GuidanceConfig.Tp: ", 0), 0u) << what;
    EXPECT_EQ(what.find("GuidanceConfig.Tp: Tp"), std::string::npos) << what;
  }
}

TEST(YawRateReferenceCheck, AcceptsAReferenceWithinTheBound) {
  EXPECT_NO_THROW(check(good_reference()));
  EXPECT_NO_THROW(check(good_reference(), 0.35));
  msg::YawRateReference big = good_reference();
  big.r_ref = 5.0;
  EXPECT_NO_THROW(check(big));  // r_max 0: no bound
}

TEST(YawRateReferenceCheck, NamesTheFirstBadField) {
  const auto refused = [](auto change, double r_max = 0.0) {
    msg::YawRateReference r = good_reference();
    change(r);
    return field_of([&] { check(r, r_max); });
  };
  EXPECT_EQ(refused([](msg::YawRateReference& r) { r.vehicle_id.clear(); }),
            "YawRateReference.vehicle_id");
  EXPECT_EQ(refused([](msg::YawRateReference& r) { r.r_ref = kNaN; }), "YawRateReference.r_ref");
  EXPECT_EQ(refused([](msg::YawRateReference& r) { r.u_ref = -0.1; }), "YawRateReference.u_ref");
  EXPECT_EQ(refused([](msg::YawRateReference& r) { r.psi_ref = kInf; }),
            "YawRateReference.psi_ref");
  EXPECT_EQ(refused([](msg::YawRateReference& r) { r.r_ref = -0.4; }, 0.35),
            "YawRateReference.r_ref");
}

TEST(ActuatorCommandCheck, AcceptsFiniteAndNamesTheFirstBadField) {
  EXPECT_NO_THROW(check(good_command()));
  const auto refused = [](auto change) {
    msg::ActuatorCommand c = good_command();
    change(c);
    return field_of([&] { check(c); });
  };
  EXPECT_EQ(refused([](msg::ActuatorCommand& c) { c.vehicle_id.clear(); }),
            "ActuatorCommand.vehicle_id");
  EXPECT_EQ(refused([](msg::ActuatorCommand& c) { c.surge_speed = kNaN; }),
            "ActuatorCommand.surge_speed");
  EXPECT_EQ(refused([](msg::ActuatorCommand& c) { c.yaw_rate = kInf; }),
            "ActuatorCommand.yaw_rate");
  EXPECT_EQ(refused([](msg::ActuatorCommand& c) { c.surge_force = -kInf; }),
            "ActuatorCommand.surge_force");
  EXPECT_EQ(refused([](msg::ActuatorCommand& c) { c.yaw_torque = kNaN; }),
            "ActuatorCommand.yaw_torque");
}

}  // namespace
}  // namespace mpcg::checks
