// Every message type through DDS on each vendor pair: all fields equal after
// the trip. Same-vendor pairs are the round trips; mixed pairs are the
// cross-vendor interop (Cyclone C writer -> Fast DDS reader and back).
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "dds_test_util.hpp"

namespace mpcg::dds::test {
namespace {

// Domains 110..137: 110 + 4 * message type + vendor pair (VendorPair::index 0..3).
constexpr int kDomainBase = 110;

class DdsRoundTrip : public ::testing::TestWithParam<VendorPair> {
 protected:
  int domain(int type_index) const { return kDomainBase + 4 * type_index + GetParam().index; }

  template <class T>
  void expect_round_trip(int type_index, const T& sent) {
    const VendorPair pair = GetParam();
    const int domain_id = domain(type_index);
    Link<T> link = make_link<T>(pair.writer, pair.reader, domain_id);
    Reader<T>& reader = link.reader;
    Writer<T>& writer = link.writer;
    ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout)) << "no reader matched";
    ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout)) << "no writer matched";

    writer.write(sent);
    ASSERT_TRUE(reader.wait_for_data(kDataTimeout)) << "nothing arrived";
    std::vector<Sample<T>> received = reader.take_samples();
    ASSERT_EQ(received.size(), 1u);
    EXPECT_TRUE(received[0].data == sent) << "fields differ after the trip";
    EXPECT_TRUE(received[0].info.instance_alive);
    EXPECT_GT(received[0].info.source_timestamp_ns, 0);
    EXPECT_TRUE(reader.take().empty());
    EXPECT_EQ(writer.status().written, 1u);
    EXPECT_EQ(reader.status().received, 1u);
    EXPECT_EQ(reader.status().invalid_samples, 0u);
  }
};

TEST_P(DdsRoundTrip, NavState) {
  expect_round_trip(0, sample_nav_state());
}

TEST_P(DdsRoundTrip, Mission) {
  expect_round_trip(1, sample_mission("asv-0123456789-0123456789-abcdef", 9, 12));
}

TEST_P(DdsRoundTrip, GuidanceConfig) {
  expect_round_trip(2, sample_guidance_config());
}

TEST_P(DdsRoundTrip, YawRateReference) {
  expect_round_trip(3, sample_reference("auv-7", 31));
}

TEST_P(DdsRoundTrip, ActuatorCommand) {
  expect_round_trip(4, sample_command());
}

TEST_P(DdsRoundTrip, Status) {
  expect_round_trip(5, sample_status());
}

TEST_P(DdsRoundTrip, CurrentEstimate) {
  expect_round_trip(6, sample_current_estimate());
}

INSTANTIATE_TEST_SUITE_P(Vendors, DdsRoundTrip, all_vendor_pairs(), vendor_pair_name);

}  // namespace
}  // namespace mpcg::dds::test
