// Deadline events, the data callback, entity lifetimes and per-key
// separation, on each vendor.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

#include "dds_test_util.hpp"

namespace mpcg::dds::test {
namespace {

// Domains 160..169: 160 + 2 * test + vendor.
constexpr int kDomainBase = 160;

class DdsEvents : public ::testing::TestWithParam<Vendor> {
 protected:
  int domain(int test_index) const {
    return kDomainBase + 2 * test_index + (GetParam() == Vendor::kCyclone ? 0 : 1);
  }
};

TEST_P(DdsEvents, DeadlineMissesAreCounted) {
  ParticipantOptions options;
  options.timing.ts = 0.025;
  options.timing.deadline_periods = 4.0;  // 100 ms
  auto link = make_link<msg::NavState>(GetParam(), GetParam(), domain(0), options);
  EXPECT_DOUBLE_EQ(link.subscriber->default_qos(MessageType::kNavState).deadline, 0.1);
  auto& reader = link.reader;
  auto& writer = link.writer;
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  EXPECT_EQ(reader.status().deadline_missed, 0u);

  writer.write(sample_nav_state());  // then silence: the deadline runs out
  ASSERT_TRUE(reader.wait_for_data(kDataTimeout));
  EXPECT_TRUE(detail::poll_until(
      [&] { return reader.status().deadline_missed >= 2 && writer.status().deadline_missed >= 2; },
      3s))
      << "reader " << reader.status().deadline_missed << ", writer "
      << writer.status().deadline_missed;
}

TEST_P(DdsEvents, NoDeadlineMissesWhileWritingInTime) {
  ParticipantOptions options;
  // A deadline of 1 s, written every 20 ms for 2 s. The reference's own
  // deadline, 2.4 x 50 ms = 120 ms, was missed at load 10 on 2 cores: the
  // writing thread or the vendor's was not scheduled in time.
  options.timing.ts = 0.05;
  options.timing.deadline_periods = 20.0;
  options.timing.reference_deadline_periods = 20.0;
  auto link = make_link<msg::YawRateReference>(GetParam(), GetParam(), domain(1), options);
  auto& reader = link.reader;
  auto& writer = link.writer;
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  msg::YawRateReference ref = sample_reference("auv-1", 0);
  for (int i = 0; i < 100; ++i) {
    ref.seq = static_cast<std::uint64_t>(i);
    writer.write(ref);
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(reader.status().deadline_missed, 0u);
  EXPECT_EQ(writer.status().deadline_missed, 0u);
  // Keep-last 1: only the newest sample is held.
  const auto samples = reader.take();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].seq, 99u);
}

TEST_P(DdsEvents, CallbackSeesEverySampleOfAStream) {
  auto subscriber = make_participant(GetParam(), domain(2));
  auto publisher = make_participant(GetParam(), domain(2));
  auto reader = subscriber->create_reader<msg::ActuatorCommand>();
  std::atomic<int> calls{0};
  std::atomic<std::uint64_t> last_seq{0};
  reader.set_on_data([&] {
    ++calls;
    for (const auto& command : reader.take()) last_seq = command.seq;
  });
  auto writer = publisher->create_writer<msg::ActuatorCommand>();
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  msg::ActuatorCommand command = sample_command();
  for (std::uint64_t i = 1; i <= 10; ++i) {
    command.seq = i;
    writer.write(command);
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_TRUE(detail::poll_until([&] { return last_seq.load() == 10; }, kDataTimeout));
  EXPECT_GE(calls.load(), 1);
  reader.set_on_data({});
}

TEST_P(DdsEvents, KeysAreKeptApartAndDisposeIsSeen) {
  auto link = make_link<msg::NavState>(GetParam(), GetParam(), domain(3));
  auto& reader = link.reader;
  auto& writer = link.writer;
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  for (int i = 0; i < 3; ++i) {
    msg::NavState a = sample_nav_state("alpha");
    msg::NavState b = sample_nav_state("bravo");
    a.seq = static_cast<std::uint64_t>(i);
    b.seq = static_cast<std::uint64_t>(100 + i);
    writer.write(a);
    writer.write(b);
  }
  auto samples = read_until(reader, [](const std::vector<msg::NavState>& s) {
    const auto* a = find_vehicle(s, "alpha");
    const auto* b = find_vehicle(s, "bravo");
    return s.size() == 2 && a && b && a->seq == 2 && b->seq == 102;
  });
  ASSERT_EQ(samples.size(), 2u);
  // read() leaves them: a second read sees the same latest-per-key.
  EXPECT_EQ(reader.read().size(), 2u);

  // After the dispose, alpha's sample is either marked not alive (Cyclone
  // keeps the data) or replaced by the dispose notification (Fast DDS,
  // keep-last 1); bravo is untouched.
  writer.dispose(sample_nav_state("alpha"));
  EXPECT_TRUE(detail::poll_until(
      [&] {
        for (const auto& s : reader.read_samples()) {
          if (s.data.vehicle_id == "alpha" && s.info.instance_alive) return false;
        }
        return true;
      },
      kDataTimeout));
  bool bravo_alive = false;
  for (const auto& s : reader.take_samples()) {
    if (s.data.vehicle_id == "bravo") bravo_alive = s.info.instance_alive && s.data.seq == 102;
  }
  EXPECT_TRUE(bravo_alive);
  EXPECT_TRUE(reader.read().empty());
}

TEST_P(DdsEvents, EntitiesOutliveTheirParticipantHandle) {
  Writer<msg::NavState> writer;
  Reader<msg::NavState> reader;
  EXPECT_FALSE(writer);
  EXPECT_THROW(writer.write(sample_nav_state()), DdsError);
  {
    auto participant = make_participant(GetParam(), domain(4));
    EXPECT_EQ(participant->vendor(), GetParam());
    EXPECT_EQ(participant->domain_id(), domain(4));
    writer = participant->create_writer<msg::NavState>();
    reader = participant->create_reader<msg::NavState>();
    // The same topic with another type is refused.
    EXPECT_THROW(participant->create_writer<msg::Mission>(
                     kTopicNavState, participant->default_qos(MessageType::kMission)),
                 DdsError);
  }
  // The participant handle is gone; the entities keep it alive.
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  writer.write(sample_nav_state());
  ASSERT_TRUE(reader.wait_for_data(kDataTimeout));
  EXPECT_EQ(reader.take().size(), 1u);
  EXPECT_EQ(writer.topic(), kTopicNavState);
}

TEST_P(DdsEvents, WaitForDataTimesOut) {
  auto participant = make_participant(GetParam(), domain(5));
  auto reader = participant->create_reader<msg::Status>();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(reader.wait_for_data(150ms));
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, 140ms);
  EXPECT_LT(waited, 2s);
}

INSTANTIATE_TEST_SUITE_P(Vendors, DdsEvents, ::testing::Values(Vendor::kCyclone, Vendor::kFastDds),
                         [](const ::testing::TestParamInfo<Vendor>& p) {
                           return std::string(vendor_label(p.param));
                         });

}  // namespace
}  // namespace mpcg::dds::test
