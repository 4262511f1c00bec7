// The ROS 2 profile's process edges, through the project's own pub/sub
// layer (test_ros2_node.cpp has the peers the project did not write): the
// ROS 2 environment as rmw reads it, bad flags, variables and parameters
// refused before anything starts (exit 2, the field named), and
// low_level_controller --ros2 turning cmd_vel into a Wrench. Loopback only;
// domains 158..159.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "mpcg/control/low_level_controller.hpp"
#include "mpcg/dds/participant.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/profile.hpp"
#include "mpcg/scenario/scenario.hpp"
#include "support/processes.hpp"

namespace mpcg::ros2_test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using process::Ros2Topic;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs `argv` to its end (at most 20 s); its exit status and output.
std::pair<int, std::string> run(const std::vector<std::string>& argv, const fs::path& log) {
  process::ChildProcess child("child", argv, log.string());
  const std::optional<int> status = child.wait_for(20s);
  return {status.value_or(-1), read_text(log)};
}

/// Sets (or with nullptr unsets) an environment variable for this scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

class Ros2Processes : public ::testing::Test {
 protected:
  ScopedEnv localhost_{"ROS_LOCALHOST_ONLY", "1"};
  ScopedEnv network_{"MPCG_DDS_NETWORK", nullptr};
  ScopedEnv native_domain_{"MPCG_DDS_DOMAIN", nullptr};
};

TEST_F(Ros2Processes, GuidanceServerTakesItsDomainFromRosDomainId) {
  const fs::path dir = test::scratch("ros2-domain");
  const ScopedEnv domain("ROS_DOMAIN_ID", "158");
  process::ChildProcess server("guidance_server",
                               {test::bin("guidance_server"), "--ros2", "--namespace", "asv1"},
                               (dir / "guidance.log").string());
  auto participant = dds::make_participant(dds::Vendor::kCyclone, 158);
  const ros2::VehicleTopics topics = ros2::vehicle_topics("asv1");
  auto missions = participant->create_writer<msg::ros2::Path>(
      topics.mission, process::ros2_qos(Ros2Topic::kMission, false));
  auto odometry = participant->create_writer<msg::ros2::Odometry>(
      topics.odom, process::ros2_qos(Ros2Topic::kOdometryOut, false));
  auto cmd_vel = participant->create_reader<msg::ros2::Twist>(
      topics.cmd_vel, process::ros2_qos(Ros2Topic::kCommand, false));
  missions.write(ros2::to_path({{0.0, 0.0}, {50.0, 0.0}}, {1, 0}));
  msg::NavState nav;
  nav.y = 2.0;  // left of the line: the MPC turns right, at its bound
  nav.u = 0.5;
  nav.stamp = {1, 0};
  std::optional<msg::ros2::Twist> answer;
  for (int attempt = 0; attempt < 100 && !answer; ++attempt) {
    odometry.write(ros2::to_odometry(nav));
    if (cmd_vel.wait_for_data(200ms)) {
      const std::vector<msg::ros2::Twist> twists = cmd_vel.take();
      if (!twists.empty()) answer = twists.back();
    }
  }
  ASSERT_TRUE(answer.has_value()) << read_text(dir / "guidance.log");
  EXPECT_DOUBLE_EQ(answer->linear.x, 0.5);
  EXPECT_NEAR(answer->angular.z, -20.0 * M_PI / 180.0, 1e-9);
  EXPECT_NE(read_text(dir / "guidance.log").find("domain 158"), std::string::npos);
}

TEST_F(Ros2Processes, BadVariablesAreNamedBeforeAnythingStarts) {
  const fs::path dir = test::scratch("ros2-variables");
  {
    const ScopedEnv localhost("ROS_LOCALHOST_ONLY", "yes");
    const auto [status, output] =
        run({test::bin("guidance_server"), "--ros2", "--namespace", "asv1"}, dir / "a.log");
    EXPECT_EQ(status, 2) << output;
    EXPECT_NE(output.find("ROS_LOCALHOST_ONLY"), std::string::npos) << output;
  }
  {
    // The project's own variables, in every process (issue 16, item 1):
    // refused where they would be used, never an abort, not for --help.
    const ScopedEnv vendor("MPCG_DDS_VENDOR", "rti");
    const auto [status, output] =
        run({test::bin("guidance_server"), "--ros2", "--namespace", "asv1"}, dir / "c.log");
    EXPECT_EQ(status, 2) << output;
    EXPECT_NE(output.find("MPCG_DDS_VENDOR"), std::string::npos) << output;
    const auto [help, help_output] = run({test::bin("vehicle_sim"), "--help"}, dir / "d.log");
    EXPECT_EQ(help, 0) << help_output;
  }
  {
    const ScopedEnv domain("ROS_DOMAIN_ID", "500");
    const auto [status, output] =
        run({test::bin("guidance_server"), "--ros2", "--namespace", "asv1"}, dir / "b.log");
    EXPECT_EQ(status, 2) << output;
    EXPECT_NE(output.find("ROS_DOMAIN_ID"), std::string::npos) << output;
  }
}

TEST_F(Ros2Processes, BadFlagsAndParametersAreNamed) {
  const fs::path dir = test::scratch("ros2-flags");
  std::ofstream(dir / "lcf.yaml") << "/**:\n  ros__parameters:\n    guidance: lcf\n";
  std::ofstream(dir / "typo.yaml") << "guidance_server:\n  ros__parameters:\n    Tpp: 3\n";
  const std::string server = test::bin("guidance_server");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{server, "--ros2"}, "namespace"},
      {{server, "--ros2", "--namespace", "1asv"}, "namespace"},
      {{server, "--namespace", "asv1"}, "namespace"},  // native: not a ROS 2 flag's place
      {{server, "--ros2", "--namespace", "asv1", "--params-file", (dir / "lcf.yaml").string()},
       "guidance"},
      {{server, "--ros2", "--namespace", "asv1", "--params-file", (dir / "typo.yaml").string()},
       "Tpp"},
      {{server, "--ros2", "--namespace", "asv1", "--turn-radius", "-1"}, "turn-radius"},
      {{test::bin("low_level_controller"), "--ros2", "--namespace", "asv1"}, "vehicle"},
  };
  int index = 0;
  for (const auto& [argv, field] : cases) {
    const auto [status, output] = run(argv, dir / ("case" + std::to_string(index++) + ".log"));
    EXPECT_EQ(status, 2) << argv.back() << ": " << output;
    EXPECT_NE(output.find(field), std::string::npos) << argv.back() << ": " << output;
  }
}

TEST_F(Ros2Processes, LowLevelControllerAnswersCmdVelWithTheControllersWrench) {
  const fs::path dir = test::scratch("ros2-controller");
  std::ofstream(dir / "dynamic.yaml") << "vehicle: dynamic\n";
  process::ChildProcess controller(
      "low_level_controller",
      {test::bin("low_level_controller"), "--ros2", "--namespace", "asv1", "--domain", "159",
       "--config", (dir / "dynamic.yaml").string()},
      (dir / "controller.log").string());
  auto participant = dds::make_participant(dds::Vendor::kFastDds, 159);
  const ros2::VehicleTopics topics = ros2::vehicle_topics("asv1");
  auto odometry = participant->create_writer<msg::ros2::Odometry>(
      topics.odom, process::ros2_qos(Ros2Topic::kOdometryOut, false));
  auto cmd_vel = participant->create_writer<msg::ros2::Twist>(
      topics.cmd_vel, process::ros2_qos(Ros2Topic::kCommand, false));
  auto wrench = participant->create_reader<msg::ros2::Wrench>(
      topics.cmd_wrench, process::ros2_qos(Ros2Topic::kCommand, false));
  ASSERT_TRUE(odometry.wait_for_readers(1, 20s));
  ASSERT_TRUE(cmd_vel.wait_for_readers(1, 20s));
  ASSERT_TRUE(wrench.wait_for_writers(1, 20s));
  std::this_thread::sleep_for(300ms);  // matched both ways (docs/dds.md)

  // The measurement first, then the reference: the command tracks it.
  msg::NavState nav;
  nav.u = 0.4;
  nav.r = 0.05;
  nav.stamp = {3, 0};
  msg::ros2::Twist twist;
  twist.linear.x = 0.5;
  twist.angular.z = 0.1;
  std::optional<msg::ros2::Wrench> got;
  for (int attempt = 0; attempt < 20 && !got; ++attempt) {
    odometry.write(ros2::to_odometry(nav));
    std::this_thread::sleep_for(50ms);
    cmd_vel.write(twist);
    if (wrench.wait_for_data(500ms)) {
      const std::vector<msg::ros2::Wrench> wrenches = wrench.take();
      if (!wrenches.empty()) got = wrenches.front();
    }
  }
  ASSERT_TRUE(got.has_value()) << read_text(dir / "controller.log");
  // What the one controller component makes of that reference and state.
  scenarios::Scenario scenario;
  control::LowLevelController expected_controller(vehicle::ActuationKind::kForceAndTorque,
                                                  scenario.low_level, scenario.dynamics);
  const vehicle::ActuatorCommand expected = expected_controller.step(
      {0.5, 0.1, 0.0}, control::YawMode::kYawRate, {0.0, 0.0, 0.0, 0.4, 0.05}, scenario.Ts);
  EXPECT_NEAR(got->force.x, expected.surge_force, 1e-12);
  EXPECT_NEAR(got->torque.z, expected.yaw_torque, 1e-12);
  EXPECT_GT(got->torque.z, 0.0);  // turning left, faster than now
  EXPECT_EQ(got->force.y, 0.0);
  EXPECT_EQ(got->torque.x, 0.0);

  // cmd_vel stops: a safe hold (the yaw-rate loop on r = 0) within 2 s.
  wrench.take();
  std::optional<msg::ros2::Wrench> hold;
  const auto end = std::chrono::steady_clock::now() + 2s;
  while (!hold && std::chrono::steady_clock::now() < end) {
    if (wrench.wait_for_data(100ms)) {
      const std::vector<msg::ros2::Wrench> wrenches = wrench.take();
      if (!wrenches.empty()) hold = wrenches.back();
    }
  }
  ASSERT_TRUE(hold.has_value()) << read_text(dir / "controller.log");
  EXPECT_LT(hold->torque.z, 0.0);  // brakes the turn the vehicle is in
}

}  // namespace
}  // namespace mpcg::ros2_test
