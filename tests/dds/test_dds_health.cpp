// Incompatible QoS as events and counts, on each vendor pair: a best-effort
// writer of a topic whose reader requires reliable. Both sides count it
// with the policy's name, hand it to their participant's handler and sum it
// in the participant's totals. Domains 196..199 (196 + pair index): the
// end of tests/dds's 100..199 that no other suite uses (docs/dds.md).
#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <vector>

#include "dds_test_util.hpp"

namespace mpcg::dds::test {
namespace {

constexpr int kDomainBase = 196;

/// The events a participant's handler got.
class EventLog {
 public:
  explicit EventLog(Participant& participant) {
    participant.set_event_handler([this](const DdsEvent& event) {
      std::lock_guard<std::mutex> lock(mutex_);
      events_.push_back(event);
    });
  }
  std::vector<DdsEvent> events() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<DdsEvent> events_;
};

class DdsHealth : public ::testing::TestWithParam<VendorPair> {};

/// One remote endpoint, one mismatch. Fast DDS 2.9 counts it twice about
/// once in 30 runs, also with nothing else on the network: its local
/// endpoint's creation and the remote one's discovery both pair them, and
/// an incompatible pair is not remembered (docs/dds.md, "Fast DDS counts
/// one mismatch twice"). Cyclone counts exactly.
void expect_one_mismatch(Vendor counter, std::uint64_t count, const char* side) {
  if (counter == Vendor::kFastDds) {
    EXPECT_TRUE(count == 1u || count == 2u) << side << " counted " << count;
  } else {
    EXPECT_EQ(count, 1u) << side;
  }
}

TEST_P(DdsHealth, BestEffortWriterBesideReliableReaderIsReportedOnBothSides) {
  const int domain = kDomainBase + GetParam().index;
  auto subscriber = make_participant(GetParam().reader, domain);
  auto publisher = make_participant(GetParam().writer, domain);
  EventLog reader_events(*subscriber);
  EventLog writer_events(*publisher);
  Reader<msg::NavState> reader = subscriber->create_reader<msg::NavState>();
  QosProfile best_effort = publisher->default_qos(MessageType::kNavState);
  best_effort.reliability = Reliability::kBestEffort;
  Writer<msg::NavState> writer = publisher->create_writer<msg::NavState>(best_effort);

  ASSERT_TRUE(detail::poll_until(
      [&] {
        return reader.status().incompatible_qos >= 1 && writer.status().incompatible_qos >= 1 &&
               !reader_events.events().empty() && !writer_events.events().empty();
      },
      kMatchTimeout))
      << "reader " << reader.status().incompatible_qos << ", writer "
      << writer.status().incompatible_qos;
  EXPECT_EQ(reader.matched_writers(), 0u);
  EXPECT_EQ(writer.matched_readers(), 0u);
  expect_one_mismatch(GetParam().reader, reader.status().incompatible_qos, "reader");
  EXPECT_EQ(reader.status().last_incompatible_policy, "reliability");
  expect_one_mismatch(GetParam().writer, writer.status().incompatible_qos, "writer");
  EXPECT_EQ(writer.status().last_incompatible_policy, "reliability");

  const DdsEvent requested = reader_events.events().front();
  EXPECT_EQ(requested.kind, DdsEvent::Kind::kRequestedIncompatibleQos);
  EXPECT_EQ(requested.topic, "mpcg/nav_state");
  EXPECT_EQ(requested.policy, "reliability");
  EXPECT_EQ(requested.total, 1u);
  EXPECT_EQ(describe(requested),
            "incompatible QoS on mpcg/nav_state: a writer offers less than this reader requests "
            "(policy reliability, 1 so far); no data flows from it");
  const DdsEvent offered = writer_events.events().front();
  EXPECT_EQ(offered.kind, DdsEvent::Kind::kOfferedIncompatibleQos);
  EXPECT_EQ(offered.policy, "reliability");

  const DdsEventTotals totals = subscriber->event_totals();
  expect_one_mismatch(GetParam().reader, totals.incompatible_qos, "reader's participant");
  EXPECT_EQ(totals.last_incompatible_topic, "mpcg/nav_state");
  EXPECT_EQ(totals.last_incompatible_policy, "reliability");
  expect_one_mismatch(GetParam().writer, publisher->event_totals().incompatible_qos,
                      "writer's participant");
}

TEST(DdsHealthNames, PolicyNamesFollowTheDdsSpecification) {
  EXPECT_EQ(qos_policy_name(2), "durability");
  EXPECT_EQ(qos_policy_name(4), "deadline");
  EXPECT_EQ(qos_policy_name(8), "liveliness");
  EXPECT_EQ(qos_policy_name(11), "reliability");
  EXPECT_EQ(qos_policy_name(22), "durability_service");
  EXPECT_EQ(qos_policy_name(99), "policy 99");
}

INSTANTIATE_TEST_SUITE_P(Pairs, DdsHealth, all_vendor_pairs(), vendor_pair_name);

}  // namespace
}  // namespace mpcg::dds::test
