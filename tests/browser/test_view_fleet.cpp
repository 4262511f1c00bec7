// What mpcg view serves, without DDS or HTTP: the fleet store (a reference
// joined with the pose it answers, the event cursor, the path with its
// arcs) and the replay of log.csv files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/ros2/diagnostics.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "view_fleet.hpp"
#include "view_replay.hpp"
#include "view_ros2.hpp"

namespace mpcg::cli::view {
namespace {

msg::NavState nav(std::uint64_t seq, double x) {
  msg::NavState n;
  n.vehicle_id = "a";
  n.seq = seq;
  n.x = x;
  n.y = 1.0;
  n.u = 1.0;
  n.stamp = msg::Time::from_seconds(100.0 + 0.125 * static_cast<double>(seq));
  return n;
}

msg::YawRateReference reference(std::uint64_t seq) {
  msg::YawRateReference r;
  r.vehicle_id = "a";
  r.seq = seq;
  r.stamp = msg::Time::from_seconds(100.0 + 0.125 * static_cast<double>(seq));
  r.u_ref = 1.0;
  r.d = 0.5;
  r.active_line = 0;
  r.horizon = {{0.0, 0.5, 0.0, 0.0}, {1.0, 0.5, 0.0, 0.0}, {2.0, 0.5, 0.0, 0.0}};
  return r;
}

msg::Mission mission() {
  msg::Mission m;
  m.vehicle_id = "a";
  m.mission_id = 1;
  m.waypoints = {{0, 0}, {20, 0}, {20, 10}};
  m.surge_speed = 1.0;
  m.turn_radius = 4.0;
  return m;
}

TEST(ViewFleet, AReferenceIsDrawnFromThePoseItAnswers) {
  Fleet fleet;
  fleet.on_nav(nav(1, 1.0));
  fleet.on_nav(nav(2, 2.0));
  fleet.on_reference(reference(1));
  const nlohmann::json v = fleet.state()["vehicles"][0];
  EXPECT_EQ(v["id"], "a");
  EXPECT_DOUBLE_EQ(v["x"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(v["d"].get<double>(), 0.5);
  // Straight ahead at 1 m/s for 2 s from (1, 1), heading 0.
  ASSERT_EQ(v["prediction"].size(), 3u);
  EXPECT_DOUBLE_EQ(v["prediction"][0][0].get<double>(), 1.0);
  EXPECT_NEAR(v["prediction"][2][0].get<double>(), 3.0, 1e-12);
  EXPECT_TRUE(v["deadline_misses"].is_null());  // no Status yet: unknown, not 0
}

TEST(ViewFleet, AStreamGetsEachSampleAndEachPathOnce) {
  Fleet fleet;
  fleet.on_mission(mission());
  fleet.on_nav(nav(1, 1.0));
  fleet.on_reference(reference(1));
  Cursor cursor;
  const nlohmann::json first = fleet.next_event(cursor, 0);
  ASSERT_EQ(first["vehicles"].size(), 1u);
  EXPECT_EQ(first["vehicles"][0]["samples"].size(), 1u);
  EXPECT_TRUE(first["vehicles"][0].contains("segments"));
  EXPECT_TRUE(fleet.next_event(cursor, 0).is_null());
  fleet.on_nav(nav(2, 2.0));
  fleet.on_reference(reference(2));
  fleet.on_reference(reference(2));  // a second sample before the client reads
  const nlohmann::json second = fleet.next_event(cursor, 0);
  EXPECT_EQ(second["vehicles"][0]["samples"].size(), 2u);
  EXPECT_FALSE(second["vehicles"][0].contains("segments"));
}

TEST(ViewFleet, ANewStreamGetsEveryVehiclesNewestSamples) {
  Fleet fleet;
  for (const char* id : {"a", "b", "c"}) {
    for (std::uint64_t seq = 1; seq <= 2000; ++seq) {
      msg::YawRateReference r = reference(seq);
      r.vehicle_id = id;
      fleet.on_reference(r);
    }
  }
  Cursor cursor;
  const nlohmann::json event = fleet.next_event(cursor, 0);
  ASSERT_EQ(event["vehicles"].size(), 3u);
  for (const auto& v : event["vehicles"]) {
    EXPECT_GT(v["samples"].size(), 1000u) << v["id"];
    EXPECT_DOUBLE_EQ(v["samples"].back()["t"].get<double>(), 100.0 + 0.125 * 2000);
  }
}

TEST(ViewFleet, ArcsAreDrawnOnTheirCircle) {
  const std::vector<Polyline> segments = sample_path(checks::mission_path(mission()));
  ASSERT_EQ(segments.size(), 3u);  // line, arc, line
  // The arc of radius 4 joining +x to +y at (20, 0): its centre is (16, 4).
  ASSERT_GT(segments[1].size(), 3u);
  for (const auto& p : segments[1]) EXPECT_NEAR(std::hypot(p[0] - 16.0, p[1] - 4.0), 4.0, 1e-9);
}

class ViewReplay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("mpcg-view-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_ / "mpc");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ViewReplay, PlaysALogAtTheSliderTime) {
  std::vector<simulation::LogRow> rows(3);
  for (int i = 0; i < 3; ++i) {
    rows[i].t = 0.5 * i;
    rows[i].x = 10.0 * i;
  }
  simulation::write_log_csv(dir_ / "mpc" / "log.csv", rows);
  const std::vector<ReplayRun> runs = load_replays({(dir_ / "mpc" / "log.csv").string()});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].id, "mpc");
  const nlohmann::json at = replay_state(runs, 0.7)["vehicles"][0];
  EXPECT_DOUBLE_EQ(at["x"].get<double>(), 10.0);  // the last row at or before 0.7 s
  EXPECT_EQ(replay_json(runs)["runs"][0]["rows"].size(), 3u);
}

TEST_F(ViewReplay, RefusesWhatIsNotALogNamingTheFlag) {
  std::ofstream(dir_ / "notes.md") << "# not a log\n";
  for (const std::string& file : {(dir_ / "notes.md").string(), (dir_ / "missing.csv").string()}) {
    try {
      load_replays({file});
      FAIL() << file;
    } catch (const InputError& error) {
      EXPECT_EQ(error.field(), "--replay");
      EXPECT_NE(std::string(error.what()).find(file), std::string::npos);
    }
  }
}

// ------------------------------------------------------------ --ros2

msg::ros2::Odometry odometry(double t, double x, double y, double yaw) {
  msg::ros2::Odometry o;
  o.header.stamp = ros2::to_ros(msg::Time::from_seconds(t));
  o.header.frame_id = "map";
  o.pose.pose.position.x = x;
  o.pose.pose.position.y = y;
  o.pose.pose.orientation = ros2::quaternion_of_yaw(yaw);
  o.twist.twist.linear.x = 0.5;
  return o;
}

msg::ros2::Path waypoints_path(const std::vector<msg::Point2>& points) {
  return ros2::to_path(points, msg::Time::from_seconds(1.0));
}

msg::ros2::Twist yaw_rate(double r) {
  msg::ros2::Twist t;
  t.linear.x = 0.5;
  t.angular.z = r;
  return t;
}

// A cmd_vel answers the newest odometry; d and beta are that pose's on the
// leg the switching puts it on: the second line of an L, 10 m along it.
TEST(ViewRos2, ACmdVelIsDrawnAtTheNewestOdometryOnItsLeg) {
  Fleet fleet;
  Ros2Feed feed(fleet, {});
  feed.on_path("asv1", waypoints_path({{0, 0}, {20, 0}, {20, 30}}));
  feed.on_odometry("asv1", odometry(10.0, 5.0, 0.5, 0.0));
  feed.on_cmd_vel("asv1", yaw_rate(0.1));
  // Past the first line's end: on the second, going up x = 20; 1 m to its
  // right (d < 0 for the right), heading along it plus 0.2 rad.
  feed.on_odometry("asv1", odometry(10.125, 21.0, 10.0, M_PI / 2 + 0.2));
  feed.on_cmd_vel("asv1", yaw_rate(-0.05));
  const nlohmann::json v = fleet.state()["vehicles"][0];
  EXPECT_EQ(v["id"], "asv1");
  EXPECT_EQ(v["line"], 1);
  EXPECT_NEAR(v["d"].get<double>(), -1.0, 1e-9);
  EXPECT_NEAR(v["beta"].get<double>(), 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(v["r_ref"].get<double>(), -0.05);
  EXPECT_DOUBLE_EQ(v["x"].get<double>(), 21.0);
  EXPECT_NEAR(v["t"].get<double>(), 10.125, 1e-9);
  EXPECT_EQ(v["path"].size(), 4u);  // two lines' ends
  EXPECT_NEAR(v["r_max"].get<double>(), msg::GuidanceConfig{}.r_max, 1e-12);
}

TEST(ViewRos2, ThePredictedPathIsShownAsPublished) {
  Fleet fleet;
  Ros2Feed feed(fleet, {});
  feed.on_odometry("asv1", odometry(1.0, 0.0, 0.0, 0.0));
  feed.on_cmd_vel("asv1", yaw_rate(0.0));
  msg::ros2::Path predicted = waypoints_path({{0, 0}, {1, 0.5}, {2, 1.5}});
  feed.on_predicted_path("asv1", predicted);
  const nlohmann::json v = fleet.state()["vehicles"][0];
  ASSERT_EQ(v["prediction"].size(), 3u);
  EXPECT_DOUBLE_EQ(v["prediction"][2][1].get<double>(), 1.5);
}

// The counters and the solver's figures come from the guidance's own
// diagnostics entry; another node's entry with the same hardware id is not it.
TEST(ViewRos2, DiagnosticsGiveTheCountersAndTheSolversFigures) {
  Fleet fleet;
  Ros2Feed feed(fleet, {});
  msg::ros2::DiagnosticArray array;
  ros2::VehicleHealth health;
  health.vehicle_id = "asv1";
  health.counters.deadline_misses = 3;
  health.counters.rejected = 2;
  msg::YawRateReference ref;
  ref.solver_status = msg::SolverStatus::kAcceptable;
  ref.solve_time = 0.0125;
  ref.iterations = 7;
  health.reference = ref;
  array.status.push_back(ros2::vehicle_status(health));
  msg::ros2::DiagnosticStatus other = array.status.back();
  other.name = "some_other_node";
  array.status.push_back(other);
  feed.on_diagnostics(array);
  feed.on_odometry("asv1", odometry(1.0, 0.0, 0.0, 0.0));
  feed.on_cmd_vel("asv1", yaw_rate(0.0));
  const nlohmann::json state = fleet.state();
  ASSERT_EQ(state["vehicles"].size(), 1u);
  const nlohmann::json v = state["vehicles"][0];
  EXPECT_EQ(v["deadline_misses"], 3);
  EXPECT_EQ(v["rejected"], 2);
  EXPECT_EQ(v["status"], "acceptable");
  EXPECT_NEAR(v["solve_ms"].get<double>(), 12.5, 1e-6);
  EXPECT_EQ(v["iterations"], 7);
}

TEST(ViewRos2, OdometryInAnotherFrameIsRefused) {
  Fleet fleet;
  Ros2Feed feed(fleet, {});
  msg::ros2::Odometry o = odometry(1.0, 0.0, 0.0, 0.0);
  o.header.frame_id = "odom";
  feed.on_odometry("asv1", o);
  feed.on_cmd_vel("asv1", yaw_rate(0.1));
  EXPECT_EQ(feed.refused(), 1u);
  EXPECT_TRUE(fleet.state()["vehicles"][0]["samples"].empty());
  EXPECT_FALSE(fleet.state()["vehicles"][0].contains("x"));  // nothing drawn
}

}  // namespace
}  // namespace mpcg::cli::view
