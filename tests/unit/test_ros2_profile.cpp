// The ROS 2 profile without middleware: namespaces and topic names, the
// conversions and the checks that refuse bad input naming the field, the
// predicted path against hand-computed arcs, diagnostics and parameters files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mpcg/common/input_error.hpp"
#include "mpcg/ros2/diagnostics.hpp"
#include "mpcg/ros2/parameters.hpp"
#include "mpcg/ros2/profile.hpp"
#include "support/fresh_directory.hpp"

namespace mpcg::ros2 {
namespace {

template <class F>
void expect_input_error(const std::string& field, F f) {
  try {
    f();
    ADD_FAILURE() << "expected InputError for " << field;
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

msg::ros2::Odometry odometry_at(double x, double y, double yaw) {
  msg::NavState nav;
  nav.x = x;
  nav.y = y;
  nav.psi = yaw;
  nav.u = 0.5;
  nav.r = 0.1;
  nav.depth = 2.0;
  nav.stamp = {12, 500000000};
  return to_odometry(nav);
}

msg::ros2::Path path_of(const std::vector<msg::Point2>& points, const std::string& frame = "map") {
  return to_path(points, {3, 0}, frame);
}

TEST(Ros2Names, NamespacesAreRosNamesAndVehicleIds) {
  EXPECT_EQ(normalize_namespace("asv1"), "asv1");
  EXPECT_EQ(normalize_namespace("/fleet/asv_1/"), "fleet/asv_1");
  for (const char* bad : {"", "/", "1asv", "asv-1", "fleet//asv", "asv 1"}) {
    expect_input_error("namespace", [&] { normalize_namespace(bad); });
  }
  expect_input_error("namespace", [] { normalize_namespace(std::string(33, 'a')); });
  const VehicleTopics topics = vehicle_topics("fleet/asv1");
  EXPECT_EQ(topics.odom, "rt/fleet/asv1/odom");
  EXPECT_EQ(topics.mission, "rt/fleet/asv1/mission");
  EXPECT_EQ(topics.cmd_vel, "rt/fleet/asv1/cmd_vel");
  EXPECT_EQ(topics.predicted_path, "rt/fleet/asv1/mpc/predicted_path");
}

TEST(Ros2Odometry, BecomesTheNavStateItWasMadeOf) {
  const msg::ros2::Odometry odometry = odometry_at(3.0, -4.0, 2.5);
  EXPECT_EQ(odometry.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(odometry.pose.pose.position.z, -2.0);
  const msg::NavState nav = to_nav_state(odometry, "asv1", 7);
  EXPECT_EQ(nav.vehicle_id, "asv1");
  EXPECT_EQ(nav.seq, 7u);
  EXPECT_EQ(nav.stamp, (msg::Time{12, 500000000}));
  EXPECT_DOUBLE_EQ(nav.x, 3.0);
  EXPECT_DOUBLE_EQ(nav.y, -4.0);
  EXPECT_NEAR(nav.psi, 2.5, 1e-15);
  EXPECT_DOUBLE_EQ(nav.u, 0.5);
  EXPECT_DOUBLE_EQ(nav.r, 0.1);
  EXPECT_DOUBLE_EQ(nav.depth, 2.0);
}

TEST(Ros2Odometry, YawIgnoresRollAndPitch) {
  // Roll 0.2 rad, pitch -0.1 rad, yaw 1.0 rad (ZYX), composed by hand.
  const double cr = std::cos(0.1), sr = std::sin(0.1);
  const double cp = std::cos(-0.05), sp = std::sin(-0.05);
  const double cy = std::cos(0.5), sy = std::sin(0.5);
  const msg::ros2::Quaternion q{sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                                cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy};
  EXPECT_NEAR(yaw_of(q), 1.0, 1e-12);
  EXPECT_NEAR(yaw_of(quaternion_of_yaw(-3.0)), -3.0, 1e-15);
  // An unwrapped heading comes back wrapped: the guidance wraps beta anyway.
  EXPECT_NEAR(yaw_of(quaternion_of_yaw(7.0)), 7.0 - 2.0 * M_PI, 1e-12);
}

TEST(Ros2Odometry, BadFieldsAreNamed) {
  msg::ros2::Odometry odometry = odometry_at(1.0, 2.0, 0.3);
  odometry.pose.pose.position.x = std::nan("");
  expect_input_error("Odometry.pose.pose.position.x", [&] { to_nav_state(odometry, "a", 0); });
  odometry = odometry_at(1.0, 2.0, 0.3);
  odometry.pose.pose.orientation = {0.0, 0.0, 0.0, 0.5};
  expect_input_error("Odometry.pose.pose.orientation", [&] { to_nav_state(odometry, "a", 0); });
  odometry.pose.pose.orientation = {0.0, 0.0, 0.0, 1.0005};  // float32 noise: accepted
  EXPECT_NO_THROW(to_nav_state(odometry, "a", 0));
  odometry.header.frame_id = "odom";
  expect_input_error("Odometry.header.frame_id", [&] { to_nav_state(odometry, "a", 0); });
  EXPECT_NO_THROW(to_nav_state(odometry, "a", 0, "odom"));
  odometry = odometry_at(1.0, 2.0, 0.3);
  odometry.twist.twist.angular.z = INFINITY;
  expect_input_error("Odometry.twist.twist.angular.z", [&] { to_nav_state(odometry, "a", 0); });
}

TEST(Ros2Odometry, SamplesAreNumberedByTheirStamps) {
  SampleNumbering numbering;
  EXPECT_EQ(numbering.number({10, 0}), 0u);
  EXPECT_EQ(numbering.number({10, 0}), 0u);  // a repeat
  EXPECT_EQ(numbering.number({10, 125000000}), 1u);
  EXPECT_EQ(numbering.number({10, 250000000}), 2u);
  EXPECT_EQ(numbering.number({10, 125000000}), 1u);  // late: behind the newest
  EXPECT_EQ(numbering.number({11, 0}), 3u);
  // A source started afresh: its stamps are far behind, the numbering restarts.
  EXPECT_EQ(numbering.number({0, 0}), 0u);
  EXPECT_EQ(numbering.number({0, 125000000}), 1u);
}

TEST(Ros2Mission, APathIsAWaypointMission) {
  const MissionParameters parameters{0.7, 1.5, 2.0, msg::GuidanceLaw::kMpc};
  const msg::Mission mission =
      to_mission(path_of({{0, 0}, {20, 0}, {20, 5}, {0, 5}}), parameters, "asv1", 4);
  EXPECT_EQ(mission.vehicle_id, "asv1");
  EXPECT_EQ(mission.mission_id, 4u);
  EXPECT_EQ(mission.kind, msg::MissionKind::kWaypoints);
  ASSERT_EQ(mission.waypoints.size(), 4u);
  EXPECT_EQ(mission.waypoints[2], (msg::Point2{20, 5}));
  EXPECT_DOUBLE_EQ(mission.surge_speed, 0.7);
  EXPECT_DOUBLE_EQ(mission.switch_distance, 1.5);
  EXPECT_DOUBLE_EQ(mission.turn_radius, 2.0);
}

TEST(Ros2Mission, BadPathsAreNamed) {
  const MissionParameters parameters;
  expect_input_error("Path.poses", [&] { to_mission(path_of({}), parameters, "a", 1); });
  expect_input_error("Path.poses", [&] { to_mission(path_of({{1, 1}}), parameters, "a", 1); });
  std::vector<msg::Point2> many(msg::kMaxWaypoints + 1);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = {static_cast<double>(i), 0.0};
  expect_input_error("Path.poses", [&] { to_mission(path_of(many), parameters, "a", 1); });
  expect_input_error("Path.header.frame_id", [&] {
    to_mission(path_of({{0, 0}, {9, 0}}, "odom"), parameters, "a", 1);
  });
  msg::ros2::Path path = path_of({{0, 0}, {9, 0}, {9, 9}});
  path.poses[2].header.frame_id = "utm";
  expect_input_error("Path.poses[2].header.frame_id",
                     [&] { to_mission(path, parameters, "a", 1); });
  path = path_of({{0, 0}, {9, 0}, {9, 9}});
  path.poses[1].pose.position.y = std::nan("");
  expect_input_error("Path.poses[1].pose.position.y",
                     [&] { to_mission(path, parameters, "a", 1); });
  // What a native mission refuses too: one distinct point.
  expect_input_error("Mission.waypoints", [&] {
    to_mission(path_of({{2, 2}, {2, 2}}), parameters, "a", 1);
  });
}

TEST(Ros2Outputs, CmdVelCarriesTheReferencesOnly) {
  msg::YawRateReference ref;
  ref.r_ref = -0.2;
  ref.u_ref = 0.5;
  ref.psi_ref = 1.0;
  const msg::ros2::Twist twist = to_cmd_vel(ref);
  EXPECT_EQ(twist.linear, (msg::ros2::Vector3{0.5, 0.0, 0.0}));
  EXPECT_EQ(twist.angular, (msg::ros2::Vector3{0.0, 0.0, -0.2}));
}

TEST(Ros2Outputs, PredictedPathIntegratesTheHorizonAlongArcs) {
  msg::NavState nav;
  nav.x = 1.0;
  nav.y = 2.0;
  nav.psi = 0.0;
  msg::YawRateReference ref;
  ref.stamp = {100, 0};
  ref.u_ref = 0.5;
  // A quarter circle at r = pi/20 over 10 s (radius U / r = 10/pi m), then straight.
  const double r = M_PI / 20.0;
  ref.horizon = {{0.0, 0, 0, r}, {10.0, 0, 0, 0.0}, {12.0, 0, 0, 0.0}};
  const msg::ros2::Path path = predicted_path(ref, nav, 0.0, 0.1);
  ASSERT_EQ(path.poses.size(), 3u);
  EXPECT_EQ(path.header.frame_id, "map");
  const double radius = 0.5 / r;
  EXPECT_NEAR(path.poses[1].pose.position.x, 1.0 + radius, 1e-12);
  EXPECT_NEAR(path.poses[1].pose.position.y, 2.0 + radius + 0.1 * 10.0, 1e-12);
  EXPECT_NEAR(yaw_of(path.poses[1].pose.orientation), M_PI / 2.0, 1e-12);
  EXPECT_EQ(path.poses[1].header.stamp, (msg::ros2::Time{110, 0}));
  EXPECT_NEAR(path.poses[2].pose.position.x, 1.0 + radius, 1e-12);
  EXPECT_NEAR(path.poses[2].pose.position.y, 2.0 + radius + 1.2 + 1.0, 1e-12);
  ref.horizon.clear();
  EXPECT_EQ(predicted_path(ref, nav, 0.0, 0.0).poses.size(), 1u);
}

TEST(Ros2Diagnostics, AVehicleReportsItsStateAndCounters) {
  VehicleHealth health;
  health.vehicle_id = "asv1";
  health.mission_id = 2;
  health.counters.rejected = 5;
  health.counters.last_problem = "Path rejected: Path.poses: ...";
  msg::YawRateReference ref;
  ref.active_line = 3;
  ref.solver_status = msg::SolverStatus::kFallbackShifted;
  ref.solve_time = 0.0012;
  ref.iterations = 9;
  ref.stamp = {40, 125000000};
  health.reference = ref;
  const msg::ros2::DiagnosticStatus status = vehicle_status(health);
  EXPECT_EQ(status.name, "guidance_server: asv1");
  EXPECT_EQ(status.hardware_id, "asv1");
  EXPECT_EQ(status.level, static_cast<std::uint8_t>(msg::ros2::DiagnosticLevel::kWarn));
  EXPECT_EQ(value_of(status, "mission_id"), "2");
  EXPECT_EQ(value_of(status, "active_line"), "3");
  EXPECT_EQ(value_of(status, "mission_complete"), "false");
  EXPECT_EQ(value_of(status, "solver_status"), "fallback-shifted");
  EXPECT_EQ(value_of(status, "solve_time_ms"), "1.2");
  EXPECT_EQ(value_of(status, "iterations"), "9");
  EXPECT_EQ(value_of(status, "rejected_messages"), "5");
  EXPECT_EQ(value_of(status, "last_stamp"), "40.125");
  health.reference->stamp = {1766300000, 5};
  EXPECT_EQ(value_of(vehicle_status(health), "last_stamp"), "1766300000.000000005");
  EXPECT_FALSE(value_of(status, "current_x").has_value());  // not estimating
  health.reference->solver_status = msg::SolverStatus::kFailed;
  EXPECT_EQ(vehicle_status(health).level,
            static_cast<std::uint8_t>(msg::ros2::DiagnosticLevel::kError));
  health.reference.reset();
  EXPECT_EQ(vehicle_status(health).message, "waiting for odometry");
  EXPECT_STREQ(level_name(status.level), "warn");
  EXPECT_STREQ(level_name(7), "unknown");
  EXPECT_EQ(process_status({}, true).level,
            static_cast<std::uint8_t>(msg::ros2::DiagnosticLevel::kWarn));
}

TEST(Ros2Diagnostics, IncompatibleQosIsCountedAndWarned) {
  EXPECT_EQ(value_of(process_status({}, false), "incompatible_qos"), "0");
  EXPECT_EQ(process_status({}, false).level,
            static_cast<std::uint8_t>(msg::ros2::DiagnosticLevel::kOk));
  dds::DdsEventTotals events;
  events.incompatible_qos = 2;
  events.last_incompatible_topic = "rt/asv1/odom";
  events.last_incompatible_policy = "reliability";
  events.liveliness_lost = 1;
  const msg::ros2::DiagnosticStatus status = process_status({}, false, events);
  EXPECT_EQ(status.level, static_cast<std::uint8_t>(msg::ros2::DiagnosticLevel::kWarn));
  EXPECT_EQ(status.message, "incompatible QoS: rt/asv1/odom reliability");
  EXPECT_EQ(value_of(status, "incompatible_qos"), "2");
  EXPECT_EQ(value_of(status, "incompatible_qos_last"), "rt/asv1/odom reliability");
  EXPECT_EQ(value_of(status, "liveliness_lost"), "1");
  VehicleHealth health;
  health.vehicle_id = "asv1";
  health.events = events;
  EXPECT_EQ(value_of(vehicle_status(health), "incompatible_qos"), "2");
}

TEST(Ros2Parameters, BlocksApplyFromTheWildcardToTheNamespace) {
  const std::filesystem::path dir = test::fresh_directory("mpcg-", "ros2_parameters");
  const std::filesystem::path file = dir / "params.yaml";
  std::ofstream(file) << "/**:\n  ros__parameters:\n    use_sim_time: false\n    U: 0.8\n"
                         "    turn_radius: 3.0\n    Tp: 20.0\n"
                         "guidance_server:\n  ros__parameters:\n    Tp: 12.0\n"
                         "/asv2/guidance_server:\n  ros__parameters:\n    Tp: 9.0\n";
  scenarios::Scenario one = scenarios::preset_scenario();
  apply_parameters_file(one, file, "guidance_server", "asv1");
  EXPECT_DOUBLE_EQ(one.U, 0.8);
  EXPECT_DOUBLE_EQ(one.turn_radius, 3.0);
  EXPECT_DOUBLE_EQ(one.mpc.Tp, 12.0);
  scenarios::Scenario two = scenarios::preset_scenario();
  apply_parameters_file(two, file, "guidance_server", "asv2");
  EXPECT_DOUBLE_EQ(two.mpc.Tp, 9.0);
}

TEST(Ros2Parameters, BadFilesAndKeysAreNamed) {
  const std::filesystem::path dir = test::fresh_directory("mpcg-", "ros2_parameters_bad");
  scenarios::Scenario scenario = scenarios::preset_scenario();
  std::ofstream(dir / "list.yaml") << "- 1\n- 2\n";
  expect_input_error("params-file", [&] {
    apply_parameters_file(scenario, dir / "list.yaml", "guidance_server");
  });
  expect_input_error("params-file", [&] {
    apply_parameters_file(scenario, dir / "missing.yaml", "guidance_server");
  });
  std::ofstream(dir / "bad.yaml") << "/**:\n  ros__parameters:\n    Tp: fast\n";
  expect_input_error("Tp",
                     [&] { apply_parameters_file(scenario, dir / "bad.yaml", "guidance_server"); });
  std::ofstream(dir / "unknown.yaml") << "/**:\n  ros__parameters:\n    horizon: 3\n";
  expect_input_error(
      "horizon", [&] { apply_parameters_file(scenario, dir / "unknown.yaml", "guidance_server"); });
  std::ofstream(dir / "flat.yaml") << "guidance_server:\n  Tp: 3\n";
  try {
    apply_parameters_file(scenario, dir / "flat.yaml", "guidance_server");
    ADD_FAILURE() << "a block without ros__parameters accepted";
  } catch (const InputError& error) {
    EXPECT_NE(error.reason().find("ros__parameters"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace mpcg::ros2
