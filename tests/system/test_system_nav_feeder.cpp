// The integrator's example, clients/examples/nav_feeder.c, against a real
// guidance_server (docs/integration.md): its first sample is answered and
// its stamps agree with its seq. Domain 219 (fixed, see CMakeLists.txt).
#include <chrono>
#include <set>
#include <thread>

#include "mpcg/dds/participant.hpp"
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

  // The server's answers as a reader of the test's own gets them, each one
  // (64 deep). The example's reader keeps the newest only: at load 10 on 2
  // cores the answer to seq 0 (the first solve, the slowest) came after the
  // example's 125 ms wait, and seq 1's replaced it before it looked again.
  auto observer = dds::make_participant(dds::Vendor::kCyclone, kFeederDomain);
  dds::QosProfile every_answer = observer->default_qos(dds::MessageType::kYawRateReference);
  every_answer.history_depth = 64;
  auto references = observer->create_reader<msg::YawRateReference>(every_answer);
  ASSERT_TRUE(references.wait_for_writers(1, 30s)) << file_text(dir / "guidance.log");

  const int samples = 24;  // 3 s of NavState
  ASSERT_EQ(
      run("feeder",
          {bin("nav_feeder"), std::to_string(kFeederDomain), "asv-1", std::to_string(samples)},
          dir / "feeder.log", 60s),
      0)
      << file_text(dir / "feeder.log");
  const std::string feeder = file_text(dir / "feeder.log");
  EXPECT_NE(feeder.find("  line 0  d +2.000 m"), std::string::npos) << feeder;
  std::set<std::uint64_t> answered;
  for (const msg::YawRateReference& r : references.take()) {
    if (r.vehicle_id == "asv-1") answered.insert(r.seq);
  }
  // Before: seq 0 was written before discovery and lost.
  EXPECT_EQ(answered.count(0), 1u) << feeder;
  // Before: whole-second stamps, 0.875 s off seq x Ts once a second.
  server.stop();
  EXPECT_EQ(file_text(dir / "guidance.log").find("stamps stepped"), std::string::npos)
      << file_text(dir / "guidance.log");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
