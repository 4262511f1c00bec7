// The integrator's example, clients/examples/nav_feeder.c, against a real
// guidance_server (docs/integration.md): its first sample is answered and
// its stamps agree with its seq. Domain 219 (fixed, see CMakeLists.txt).
#include <chrono>
#include <thread>

#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;

constexpr int kFeederDomain = 219;

/// Waits until `file` contains `text`, at most `timeout`.
bool wait_for_text(const fs::path& file, const std::string& text, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (file_text(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

TEST(NavFeeder, HelpPrintsTheUsageAndExitsZero) {
  const fs::path dir = scratch("feeder-help");
  // Before: "--help" was read as domain 0 and the feeder ran for 5 s, exit 1.
  EXPECT_EQ(run("feeder", {bin("nav_feeder"), "--help"}, dir / "help.log", 10s), 0);
  EXPECT_NE(file_text(dir / "help.log").find("Usage: nav_feeder [domain] [vehicle_id] [samples]"),
            std::string::npos)
      << file_text(dir / "help.log");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(NavFeeder, FirstSampleIsAnswered) {
  const fs::path dir = scratch("feeder-first");
  ChildProcess server("guidance", with_dds({bin("guidance_server")}, kFeederDomain),
                      (dir / "guidance.log").string());
  ChildProcess mission("mission",
                       with_dds({bin("mpcg"), "mission", "--waypoints", "0,0;50,0"}, kFeederDomain),
                       (dir / "mission.log").string());
  // The server has the mission, so every sample from the first on is answered.
  ASSERT_TRUE(wait_for_text(dir / "guidance.log", "vehicle 'asv-1': mission 1", 30s))
      << file_text(dir / "guidance.log");

  const int samples = 24;  // 3 s of NavState
  ASSERT_EQ(
      run("feeder",
          {bin("nav_feeder"), std::to_string(kFeederDomain), "asv-1", std::to_string(samples)},
          dir / "feeder.log", 60s),
      0)
      << file_text(dir / "feeder.log");
  const std::string feeder = file_text(dir / "feeder.log");
  // Before: seq 0 was written before discovery and lost.
  EXPECT_NE(feeder.find("seq   0  line"), std::string::npos) << feeder;
  // Before: whole-second stamps, 0.875 s off seq x Ts once a second.
  server.stop();
  EXPECT_EQ(file_text(dir / "guidance.log").find("stamps stepped"), std::string::npos)
      << file_text(dir / "guidance.log");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
