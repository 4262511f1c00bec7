// The loop in the ROS 2 profile (docs/ros2.md): `mpcg launch --ros2
// --lockstep` (mission, guidance_server, vehicle_sim with its in-process
// low-level controller, recorder, all --ros2) flies the default lawnmower
// as the native `mpcg launch --lockstep` does, row by row; and vehicle_sim
// refuses a bad namespace naming the flag. Fixed domains 206..208, loopback
// only (ROS_LOCALHOST_ONLY=1).
#include <cmath>
#include <cstdlib>

#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

constexpr int kNativeDomain = 206;
constexpr int kRos2Domain = 207;
constexpr int kMixedDomain = 208;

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

// The largest differences between two logs, over their common rows.
struct Differences {
  double x = 0.0, y = 0.0, psi = 0.0, r_ref = 0.0;
};

Differences compare(const std::vector<Row>& a, const std::vector<Row>& b) {
  Differences worst;
  auto widen = [](double& worst_so_far, const Row& p, const Row& q, const char* key) {
    worst_so_far = std::max(worst_so_far, std::abs(number(p, key) - number(q, key)));
  };
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(number(a[i], "t"), number(b[i], "t")) << "row " << i;
    widen(worst.x, a[i], b[i], "x");
    widen(worst.y, a[i], b[i], "y");
    widen(worst.psi, a[i], b[i], "psi");
    // The recorder's pairing of cmd_vels (no stamp) with the odometry.
    widen(worst.r_ref, a[i], b[i], "r_ref");
    // Its leg switching over the positions is the guidance's.
    EXPECT_EQ(a[i].at("line"), b[i].at("line")) << "row " << i;
  }
  return worst;
}

// The ROS 2 loop on `domain` with `flags` against the native `native` run.
void expect_same_as_native(const fs::path& dir, const std::vector<Row>& native, int domain,
                           std::vector<std::string> flags) {
  flags.insert(flags.begin(), "--ros2");
  {
    LocalhostOnly localhost;
    ASSERT_EQ(test::launch_lockstep(dir, domain, flags, dir.string() + ".out"), 0)
        << file_text(dir.string() + ".out") << file_text(dir / "vehicle_sim.log");
  }
  test::expect_lawnmower_summary(dir);
  const std::vector<Row> ros2 = read_log(dir / "log.csv");
  // Both logs end at the row whose sample completed the mission.
  EXPECT_EQ(ros2.size(), native.size());
  ASSERT_GT(ros2.size(), 1000u);
  const Differences worst = compare(native, ros2);
  std::printf(
      "%s: ROS 2 vs native %zu / %zu rows, max |dx| %.3g m, |dy| %.3g m, |dpsi| %.3g rad, "
      "|dr_ref| %.3g rad/s\n",
      dir.filename().c_str(), ros2.size(), native.size(), worst.x, worst.y, worst.psi, worst.r_ref);
  EXPECT_LE(worst.x, 1e-6);
  EXPECT_LE(worst.y, 1e-6);
  EXPECT_LE(worst.psi, 1e-6);
  EXPECT_LE(worst.r_ref, 1e-6);
}

TEST(Ros2Loop, LockstepLawnmowerEqualsTheNativeLoop) {
  const fs::path dir = scratch("ros2-loop");
  ASSERT_EQ(test::launch_lockstep(dir / "native", kNativeDomain, {}, dir / "native.out"), 0)
      << file_text(dir / "native.out");
  test::expect_lawnmower_summary(dir / "native");
  const std::vector<Row> native = read_log(dir / "native" / "log.csv");
  expect_same_as_native(dir / "cyclone", native, kRos2Domain, {"--dds", "cyclone"});
  // The guidance's cmd_vel reaches the recorder through another vendor's
  // transport than the vehicle's odometry (and may outrun it).
  expect_same_as_native(
      dir / "mixed", native, kMixedDomain,
      {"--dds", "cyclone", "--dds-guidance", "fastdds", "--dds-recorder", "fastdds"});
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
