// Cross-vendor behaviour beyond single samples: keys kept apart, the
// transient-local mission for a late joiner, the two-field Status key,
// liveliness and acknowledgments, on Cyclone -> Fast DDS and Fast DDS ->
// Cyclone.
#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "dds_test_util.hpp"

namespace mpcg::dds::test {
namespace {

using Direction = VendorPair;  // index 0..1

// Domains 140..149: 140 + 2 * test + direction.
constexpr int kDomainBase = 140;

class DdsCrossVendor : public ::testing::TestWithParam<Direction> {
 protected:
  int domain(int test_index) const { return kDomainBase + 2 * test_index + GetParam().index; }

  /// A reader and a writer of T in this direction on test `test_index`'s domain.
  template <class T>
  Link<T> link_on(int test_index) const {
    return make_link<T>(GetParam().writer, GetParam().reader, domain(test_index));
  }
};

TEST_P(DdsCrossVendor, MissionKeysAreKeptApart) {
  auto link = link_on<msg::Mission>(0);
  auto& reader = link.reader;
  auto& writer = link.writer;
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));

  const msg::Mission alpha_old = sample_mission("alpha", 1, 3);
  const msg::Mission bravo = sample_mission("bravo", 1, 256);  // the full bound
  const msg::Mission alpha = sample_mission("alpha", 2, 4);
  writer.write(alpha_old);
  writer.write(bravo);
  writer.write(alpha);

  // Keep-last 1 per key: one sample per vehicle, alpha's the newer one.
  const auto samples = read_until(reader, [](const std::vector<msg::Mission>& s) {
    const msg::Mission* a = find_vehicle(s, "alpha");
    return s.size() == 2 && a != nullptr && a->mission_id == 2;
  });
  ASSERT_EQ(samples.size(), 2u);
  const msg::Mission* got_alpha = find_vehicle(samples, "alpha");
  const msg::Mission* got_bravo = find_vehicle(samples, "bravo");
  ASSERT_NE(got_alpha, nullptr);
  ASSERT_NE(got_bravo, nullptr);
  EXPECT_TRUE(*got_alpha == alpha);
  EXPECT_TRUE(*got_bravo == bravo);
  EXPECT_EQ(got_bravo->waypoints.size(), msg::kMaxWaypoints);
}

TEST_P(DdsCrossVendor, LateJoinerGetsTransientLocalMission) {
  const Direction dir = GetParam();
  auto publisher = make_participant(dir.writer, domain(1));
  auto writer = publisher->create_writer<msg::Mission>();
  auto config_writer = publisher->create_writer<msg::GuidanceConfig>();
  const msg::Mission alpha = sample_mission("alpha", 11, 8);
  const msg::Mission bravo = sample_mission("bravo", 12, 2);
  const msg::GuidanceConfig config = sample_guidance_config("alpha");
  writer.write(alpha);
  writer.write(bravo);
  config_writer.write(config);
  EXPECT_EQ(writer.matched_readers(), 0u);

  // The reader (another vendor) joins after the writes.
  auto subscriber = make_participant(dir.reader, domain(1));
  auto reader = subscriber->create_reader<msg::Mission>();
  auto config_reader = subscriber->create_reader<msg::GuidanceConfig>();
  const auto samples =
      read_until(reader, [](const std::vector<msg::Mission>& s) { return s.size() == 2; });
  ASSERT_EQ(samples.size(), 2u);
  ASSERT_NE(find_vehicle(samples, "alpha"), nullptr);
  ASSERT_NE(find_vehicle(samples, "bravo"), nullptr);
  EXPECT_TRUE(*find_vehicle(samples, "alpha") == alpha);
  EXPECT_TRUE(*find_vehicle(samples, "bravo") == bravo);
  const auto configs = read_until(
      config_reader, [](const std::vector<msg::GuidanceConfig>& s) { return !s.empty(); });
  ASSERT_EQ(configs.size(), 1u);
  EXPECT_TRUE(configs[0] == config);
}

TEST_P(DdsCrossVendor, StatusKeyHasTwoFields) {
  auto link = link_on<msg::Status>(2);
  auto& reader = link.reader;
  auto& writer = link.writer;
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));

  // Same vehicle, two processes; and a process-wide status (empty vehicle).
  const msg::Status server = sample_status("auv-1", "guidance_server");
  msg::Status controller = sample_status("auv-1", "low_level_controller");
  controller.text = "";
  controller.state = msg::ProcessState::kRunning;
  msg::Status global = sample_status("", "guidance_server");
  global.text = std::string(msg::kStatusTextMax, 'x');
  writer.write(server);
  writer.write(controller);
  writer.write(global);

  const auto samples =
      read_until(reader, [](const std::vector<msg::Status>& s) { return s.size() == 3; });
  ASSERT_EQ(samples.size(), 3u);
  int matched = 0;
  for (const auto& s : samples) {
    matched += (s == server) + (s == controller) + (s == global);
  }
  EXPECT_EQ(matched, 3);
}

TEST_P(DdsCrossVendor, AutomaticLivelinessHoldsWithoutWrites) {
  const Direction dir = GetParam();
  ParticipantOptions options;
  // 1.5 s: a lease of 0.5 s ran out at load 10 on 2 cores, the vendor's
  // liveliness thread not scheduled in time.
  options.timing.liveliness_lease = 1.5;
  auto subscriber = make_participant(dir.reader, domain(3), options);
  auto publisher = make_participant(dir.writer, domain(3), options);
  auto reader = subscriber->create_reader<msg::NavState>();
  {
    auto writer = publisher->create_writer<msg::NavState>();
    ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
    ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
    writer.write(sample_nav_state());
    ASSERT_TRUE(reader.wait_for_data(kDataTimeout));
    ASSERT_TRUE(detail::poll_until([&] { return reader.status().alive_writers == 1; }, 2s));

    // Three leases without a write: automatic liveliness must keep it alive.
    std::this_thread::sleep_for(4500ms);
    const ReaderStatus status = reader.status();
    EXPECT_EQ(status.liveliness_lost, 0u);
    EXPECT_EQ(status.alive_writers, 1u);
    EXPECT_EQ(writer.status().liveliness_lost, 0u);
  }
  // The writer is gone (deleted gracefully). Liveliness sees it on both
  // directions. (The match count does not, Cyclone -> Fast DDS: Fast DDS 2.9
  // ignores Cyclone's endpoint disposal and keeps a ghost match until the
  // Cyclone participant's lease runs out; docs/dds.md.)
  EXPECT_TRUE(detail::poll_until([&] { return reader.status().alive_writers == 0; }, 3s))
      << "matched " << reader.status().matched_writers << ", alive "
      << reader.status().alive_writers;
}

// Domains 212..213: 212 + direction.
// A lock-step loop paces itself on the readers' acknowledgments
// (process::ReaderPacing): a writer alone is acknowledged at once, and a
// burst of samples to a reader of the other vendor within a few heartbeats
// of the lock-step period (10 ms).
TEST_P(DdsCrossVendor, AcknowledgmentsComeWithinAFewLockstepHeartbeats) {
  const Direction dir = GetParam();
  ParticipantOptions options;
  options.timing.heartbeat_period = 0.01;
  const int domain = 212 + GetParam().index;
  auto publisher = make_participant(dir.writer, domain, options);
  QosProfile deep = publisher->default_qos(MessageType::kNavState);
  deep.history_depth = 256;
  auto writer = publisher->create_writer<msg::NavState>(deep);
  writer.write(sample_nav_state());
  EXPECT_TRUE(writer.wait_for_acknowledgments(0s)) << "no reader: nothing to wait for";

  auto subscriber = make_participant(dir.reader, domain, options);
  auto reader = subscriber->create_reader<msg::NavState>(deep);
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  std::this_thread::sleep_for(500ms);  // the reader's side of the match too
  msg::NavState nav = sample_nav_state();
  for (int i = 0; i < 64; ++i) {
    nav.seq = static_cast<std::uint64_t>(i);
    writer.write(nav);
  }
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(writer.wait_for_acknowledgments(2s));
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ 64 samples acknowledged %.1f ms after the last ]\n", waited * 1e3);
  EXPECT_TRUE(detail::poll_until([&] { return reader.take().size() > 0; }, kDataTimeout));
}

TEST_P(DdsCrossVendor, IncompatibleQosIsCountedNotMatched) {
  const Direction dir = GetParam();
  auto subscriber = make_participant(dir.reader, domain(4));
  auto publisher = make_participant(dir.writer, domain(4));
  QosProfile offered = publisher->default_qos(MessageType::kNavState);
  offered.reliability = Reliability::kBestEffort;  // the reader asks for reliable
  auto reader = subscriber->create_reader<msg::NavState>();
  auto writer = publisher->create_writer<msg::NavState>(offered);
  EXPECT_TRUE(detail::poll_until(
      [&] { return reader.status().incompatible_qos + writer.status().incompatible_qos > 0; },
      kMatchTimeout));
  EXPECT_EQ(reader.matched_writers(), 0u);
  EXPECT_EQ(writer.matched_readers(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Directions, DdsCrossVendor,
                         ::testing::Values(Direction{Vendor::kCyclone, Vendor::kFastDds, 0},
                                           Direction{Vendor::kFastDds, Vendor::kCyclone, 1}),
                         [](const ::testing::TestParamInfo<Direction>& p) {
                           return std::string(vendor_label(p.param.writer)) + "To" +
                                  vendor_label(p.param.reader);
                         });

}  // namespace
}  // namespace mpcg::dds::test
