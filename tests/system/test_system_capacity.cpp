// Capacity by design (issue 17, items 2 and 3): a plain Cyclone participant
// writes Missions and NavStates for 1100 fake vehicle ids beside one real
// vehicle in real time. guidance_server (--max-vehicles 8, --session-timeout
// 4) keeps answering the real vehicle within 2 samples, its mission goes on
// to its second leg, low_level_controller keeps commanding it, `mpcg record`
// records it and finishes, and every
// fake id is refused (1100 - 7) or its session closed for silence (7), and
// counted. On today's main the readers' 1024-instance limit blinded both
// processes for as long as the flood's writer lived. Fixed domains 4 and 5
// (Cyclone server, Fast DDS server), clear of every other test's.
#include <gtest/gtest.h>

#include "capacity_flood.hpp"
#include "support/processes.hpp"

namespace mpcg::system_test {
namespace {

struct ServerCase {
  const char* vendor;  // guidance_server's and low_level_controller's
  dds::Vendor client;  // the real vehicle's, the other one
  int domain;
};

void PrintTo(const ServerCase& value, std::ostream* out) {
  *out << value.vendor;
}

class Capacity : public ::testing::TestWithParam<ServerCase> {};

TEST_P(Capacity, AFloodOfVehicleIdsIsRefusedOrExpiredAndTheRealVehicleFlies) {
  FloodSettings settings;
  settings.domain = GetParam().domain;
  settings.server_vendor = GetParam().vendor;
  settings.client_vendor = GetParam().client;
  settings.ids = 1100;  // above the old 1024-instance readers
  settings.seconds = 14.0;
  settings.max_vehicles = 8;
  settings.session_timeout = 4.0;
  settings.dir = test::scratch(std::string("capacity-") + GetParam().vendor);
  const FloodResult r = run_capacity_flood(settings);
  const std::string log = test::file_text(settings.dir / "guidance.log");

  ASSERT_TRUE(r.server_alive) << log;
  // 14 s at 8 Hz: about 112 samples of the real vehicle, each answered
  // within 2 samples (Ts = 0.125 s) and none taken for stale navigation.
  EXPECT_GE(r.real_sent, 100u);
  EXPECT_GE(r.real_references, r.real_sent - 4) << log;
  EXPECT_LE(r.longest_unanswered, 2) << "longest gap " << r.longest_gap << " s, "
                                     << r.vehicle_stalls << " stalls of the test's vehicle\n"
                                     << log;
  EXPECT_EQ(r.real_stale, 0u) << log;
  EXPECT_GE(r.last_line, 1) << "the real vehicle's mission did not reach its second leg";
  // The controller was not blinded: a tracking command for most samples.
  EXPECT_GE(r.commands, r.real_sent / 2) << test::file_text(settings.dir / "controller.log");
  // The recorder was not blinded: it finished on time (--duration 11) with
  // rows of most of it (62-64 seen: its start and discovery take 3 s).
  EXPECT_EQ(r.recorder_status, 0) << test::file_text(settings.dir / "recorder.log");
  EXPECT_GE(r.recorded_rows, 48u) << test::file_text(settings.dir / "recorder.log");
  // 7 fake ids took the free room (8 sessions with the real one), fell
  // silent after 3 s and were closed 4 s later; the other 1093 were refused,
  // each once (its one Mission); the real vehicle's session is the one left.
  EXPECT_EQ(r.refused, 1100 - 7) << log;
  EXPECT_EQ(r.expired, 7) << log;
  EXPECT_EQ(r.sessions, 1) << log;
  EXPECT_NE(log.find("new vehicle refused"), std::string::npos) << log;
  EXPECT_NE(log.find("session closed"), std::string::npos) << log;
  // Refusals and unknown ids are logged a few lines a second, not 1100.
  std::size_t lines = 0;
  for (std::size_t at = log.find("guidance: vehicle 'fake-"); at != std::string::npos;
       at = log.find("guidance: vehicle 'fake-", at + 1))
    ++lines;
  EXPECT_LE(lines, 200u);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(settings.dir);
}

INSTANTIATE_TEST_SUITE_P(BothVendors, Capacity,
                         ::testing::Values(ServerCase{"cyclone", dds::Vendor::kFastDds, 4},
                                           ServerCase{"fastdds", dds::Vendor::kCyclone, 5}),
                         [](const auto& test_case) { return std::string(test_case.param.vendor); });

}  // namespace
}  // namespace mpcg::system_test
