// A vehicle that falls silent longer than --session-timeout and then comes
// back (a dive without navigation, a radio gap) gets references again at
// once, on its mission, without sending the mission again (issue 17: a
// closed session used to forget its mission, and the vehicle's NavStates
// were refused as an unknown vehicle's until an operator resent it). A real
// guidance_server in real time; the vehicle is a plain mpcg_dds
// participant sending NavState at 8 Hz. Fixed domain 108.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "support/missions.hpp"
#include "support/processes.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kDomain = 108;

msg::NavState nav_of(const std::string& id, std::uint64_t seq) {
  msg::NavState n;
  n.vehicle_id = id;
  n.seq = seq;
  n.stamp = msg::Time::from_seconds(0.125 * static_cast<double>(seq));
  n.x = 0.0625 * static_cast<double>(seq);  // 0.5 m/s along the line, 1 m left of it
  n.y = 1.0;
  n.u = 0.5;
  return n;
}

TEST(SessionReturn, AVehicleBackAfterTheSessionTimeoutIsGuidedWithoutItsMissionAgain) {
  const fs::path dir = test::scratch("session-return");
  const std::string vehicle = "asv-r";
  process::ChildProcess server("guidance",
                               {test::bin("guidance_server"), "--dds", "cyclone", "--domain",
                                std::to_string(kDomain), "--session-timeout", "2"},
                               (dir / "guidance.log").string());
  auto participant = dds::make_participant(dds::Vendor::kCyclone, kDomain);
  auto missions = participant->create_writer<msg::Mission>();
  auto navs = participant->create_writer<msg::NavState>();
  auto references = participant->create_reader<msg::YawRateReference>();
  ASSERT_TRUE(navs.wait_for_readers(1, 20s)) << test::file_text(dir / "guidance.log");
  ASSERT_TRUE(references.wait_for_writers(1, 20s));
  missions.write(test::line_mission(vehicle, {{0, 0}, {200, 0}}));
  std::this_thread::sleep_for(500ms);  // the mission before the first NavState

  std::set<std::uint64_t> answered;
  const auto fly = [&](std::uint64_t first, std::uint64_t last) {
    for (std::uint64_t seq = first; seq <= last; ++seq) {
      navs.write(nav_of(vehicle, seq));
      std::this_thread::sleep_for(125ms);
      for (const msg::YawRateReference& r : references.take()) {
        if (r.vehicle_id == vehicle && r.solver_status != msg::SolverStatus::kStaleNav)
          answered.insert(r.seq);
      }
    }
  };
  fly(0, 23);  // 3 s
  const std::size_t before = answered.size();
  EXPECT_GE(before, 20u) << test::file_text(dir / "guidance.log");
  std::this_thread::sleep_for(3500ms);  // silent: the session closes after 2 s
  fly(52, 75);                          // back for 3 s, the mission never sent again
  const std::size_t after = answered.size() - before;
  const std::string log = test::file_text(dir / "guidance.log");
  EXPECT_NE(log.find("session closed"), std::string::npos) << log;
  EXPECT_NE(log.find("is back: session reopened with mission 1 on segment 0"), std::string::npos)
      << log;
  // All but the last one or two answered (the last may still be on its way).
  EXPECT_GE(after, 22u) << log;
  EXPECT_EQ(log.find("unknown vehicle"), std::string::npos) << log;
  EXPECT_EQ(server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
