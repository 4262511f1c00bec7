// The loop in the ROS 2 profile (docs/ros2.md): `mpcg launch --ros2
// --lockstep` (mission, guidance_server, vehicle_sim with its in-process
// low-level controller, recorder, all --ros2) flies the default lawnmower
// as the native `mpcg launch --lockstep` does, row by row; and vehicle_sim
// refuses a bad namespace naming the flag. Fixed domains 206..207, loopback
// only (ROS_LOCALHOST_ONLY=1).
#include <cmath>
#include <cstdlib>

#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

constexpr int kNativeDomain = 206;
constexpr int kRos2Domain = 207;

// ROS_LOCALHOST_ONLY=1 for the children of one test, as ROS 2 takes it.
class LocalhostOnly {
 public:
  LocalhostOnly() {
    const char* old = std::getenv("ROS_LOCALHOST_ONLY");
    if (old != nullptr) old_ = old;
    setenv("ROS_LOCALHOST_ONLY", "1", 1);
  }
  ~LocalhostOnly() {
    if (old_) {
      setenv("ROS_LOCALHOST_ONLY", old_->c_str(), 1);
    } else {
      unsetenv("ROS_LOCALHOST_ONLY");
    }
  }
  LocalhostOnly(const LocalhostOnly&) = delete;
  LocalhostOnly& operator=(const LocalhostOnly&) = delete;

 private:
  std::optional<std::string> old_;
};

TEST(Ros2Loop, LockstepLawnmowerEqualsTheNativeLoop) {
  const fs::path dir = scratch("ros2-loop");
  ASSERT_EQ(test::launch_lockstep(dir / "native", kNativeDomain, {}, dir / "native.out"), 0)
      << file_text(dir / "native.out");
  {
    LocalhostOnly localhost;
    ASSERT_EQ(test::launch_lockstep(dir / "ros2", kRos2Domain, {"--ros2"}, dir / "ros2.out"), 0)
        << file_text(dir / "ros2.out") << file_text(dir / "ros2" / "vehicle_sim.log");
  }
  test::expect_lawnmower_summary(dir / "native");
  test::expect_lawnmower_summary(dir / "ros2");
  const std::vector<Row> native = read_log(dir / "native" / "log.csv");
  const std::vector<Row> ros2 = read_log(dir / "ros2" / "log.csv");
  // Both logs end at the row whose sample completed the mission.
  EXPECT_EQ(ros2.size(), native.size());
  ASSERT_GT(std::min(ros2.size(), native.size()), 1000u);
  double worst_x = 0.0, worst_y = 0.0, worst_psi = 0.0;
  for (std::size_t i = 0; i < std::min(ros2.size(), native.size()); ++i) {
    ASSERT_EQ(number(ros2[i], "t"), number(native[i], "t")) << "row " << i;
    worst_x = std::max(worst_x, std::abs(number(ros2[i], "x") - number(native[i], "x")));
    worst_y = std::max(worst_y, std::abs(number(ros2[i], "y") - number(native[i], "y")));
    worst_psi = std::max(worst_psi, std::abs(number(ros2[i], "psi") - number(native[i], "psi")));
    // The recorder's leg switching over the positions is the guidance's.
    EXPECT_EQ(ros2[i].at("line"), native[i].at("line")) << "row " << i;
  }
  std::printf("ROS 2 vs native: %zu / %zu rows, max |dx| %.3g m, |dy| %.3g m, |dpsi| %.3g rad\n",
              ros2.size(), native.size(), worst_x, worst_y, worst_psi);
  EXPECT_LE(worst_x, 1e-6);
  EXPECT_LE(worst_y, 1e-6);
  EXPECT_LE(worst_psi, 1e-6);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// Bad input is refused before any participant, exit 2, naming the flag.
TEST(Ros2Loop, BadFlagsAreRefusedNamingThem) {
  const fs::path dir = scratch("ros2-loop-flags");
  struct Case {
    std::vector<std::string> argv;
    std::string flag;
  };
  const std::vector<Case> cases = {
      {{bin("vehicle_sim"), "--ros2", "--namespace", "1bad"}, "namespace"},
      {{bin("vehicle_sim"), "--ros2", "--vehicle", "asv-1"}, "vehicle"},
      {{bin("vehicle_sim"), "--namespace", "asv1"}, "namespace"},
      {{bin("mpcg"), "mission", "--ros2", "--namespace", "a//b"}, "namespace"},
      {{bin("mpcg"), "mission", "--ros2", "--guidance", "lcf"}, "guidance"},
      {{bin("mpcg"), "record", "--ros2", "--namespace", "-x"}, "namespace"},
      {{bin("mpcg"), "launch", "--ros2", "--vehicle", "asv-1"}, "vehicle"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path log = dir / ("case" + std::to_string(i) + ".out");
    std::vector<std::string> argv = cases[i].argv;
    argv.insert(argv.end(), {"--domain", std::to_string(kRos2Domain)});
    EXPECT_EQ(run("bad", argv, log, std::chrono::seconds(30)), 2) << file_text(log);
    EXPECT_NE(file_text(log).find(cases[i].flag), std::string::npos) << file_text(log);
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
