// Vendor, domain and network selection, the QoS profiles, and the IDL bound
// checks (before writing, on each vendor).
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <string>
#include <thread>

#include "dds_test_util.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::dds::test {
namespace {

TEST(DdsSelection, ParsesVendorNames) {
  EXPECT_EQ(parse_vendor("cyclone"), Vendor::kCyclone);
  EXPECT_EQ(parse_vendor("CycloneDDS"), Vendor::kCyclone);
  EXPECT_EQ(parse_vendor("fastdds"), Vendor::kFastDds);
  EXPECT_EQ(parse_vendor("Fast-DDS"), Vendor::kFastDds);
  EXPECT_EQ(parse_vendor("fastrtps"), Vendor::kFastDds);
  EXPECT_STREQ(to_string(Vendor::kCyclone), "cyclone");
  EXPECT_STREQ(to_string(Vendor::kFastDds), "fastdds");
  EXPECT_EQ(parse_vendor(to_string(Vendor::kFastDds)), Vendor::kFastDds);
  expect_input_error("dds", [] { parse_vendor("opendds"); });
  expect_input_error("--dds", [] { parse_vendor("", "--dds"); });
}

TEST(DdsSelection, VendorAndDomainDefaultFromTheEnvironment) {
  ::unsetenv("MPCG_DDS_VENDOR");
  ::unsetenv("MPCG_DDS_DOMAIN");
  EXPECT_EQ(default_vendor(), Vendor::kCyclone);
  EXPECT_EQ(default_domain(), 0);
  ::setenv("MPCG_DDS_VENDOR", "fastdds", 1);
  ::setenv("MPCG_DDS_DOMAIN", "17", 1);
  EXPECT_EQ(default_vendor(), Vendor::kFastDds);
  EXPECT_EQ(default_domain(), 17);
  ::setenv("MPCG_DDS_VENDOR", "", 1);
  EXPECT_EQ(default_vendor(), Vendor::kCyclone);
  ::setenv("MPCG_DDS_VENDOR", "rti", 1);
  expect_input_error("MPCG_DDS_VENDOR", [] { default_vendor(); });
  ::unsetenv("MPCG_DDS_VENDOR");
  ::unsetenv("MPCG_DDS_DOMAIN");
}

TEST(DdsSelection, ParsesDomainsAndNetworks) {
  EXPECT_EQ(parse_domain("0"), 0);
  EXPECT_EQ(parse_domain("232"), 232);
  expect_input_error("domain", [] { parse_domain("233"); });
  expect_input_error("domain", [] { parse_domain("-1"); });
  expect_input_error("domain", [] { parse_domain("7x"); });
  expect_input_error("--domain", [] { parse_domain("", "--domain"); });
  expect_input_error("domain", [] { make_participant(Vendor::kCyclone, 233); });
  expect_input_error("domain", [] { make_participant(Vendor::kFastDds, -1); });
  EXPECT_EQ(parse_network("loopback"), Network::kLoopback);
  EXPECT_EQ(parse_network("default"), Network::kVendorDefault);
  expect_input_error("dds-network", [] { parse_network("wifi"); });
  ::setenv("MPCG_DDS_NETWORK", "default", 1);
  EXPECT_EQ(ParticipantOptions::from_environment().network, Network::kVendorDefault);
  ::unsetenv("MPCG_DDS_NETWORK");
  EXPECT_EQ(ParticipantOptions::from_environment().network, Network::kLoopback);
  const std::string config = cyclone_loopback_config();
  EXPECT_NE(config.find("127.0.0.1"), std::string::npos);
  EXPECT_NE(config.find("<ParticipantIndex>auto</ParticipantIndex>"), std::string::npos);
}

TEST(DdsQos, ProfilesFollowTheSystemDesign) {
  const QosTiming timing;  // Ts = 0.125 s
  for (MessageType type :
       {MessageType::kNavState, MessageType::kYawRateReference, MessageType::kActuatorCommand}) {
    const QosProfile qos = default_qos(type, timing);
    EXPECT_EQ(qos.reliability, Reliability::kReliable);
    EXPECT_EQ(qos.durability, Durability::kVolatile);
    EXPECT_EQ(qos.history_depth, 1);
    const bool reference = type == MessageType::kYawRateReference;
    // The reference: exclusive, handed to a standby within 2 samples.
    EXPECT_DOUBLE_EQ(qos.deadline, reference ? 0.3 : 0.5);  // 2.4 Ts, 4 Ts
    EXPECT_DOUBLE_EQ(qos.liveliness_lease, reference ? 0.2 : 1.0);
    EXPECT_EQ(qos.ownership, reference ? Ownership::kExclusive : Ownership::kShared);
  }
  EXPECT_EQ(default_qos(MessageType::kCurrentEstimate, timing).ownership, Ownership::kExclusive);
  EXPECT_EQ(default_qos(MessageType::kStatus, timing).ownership, Ownership::kShared);
  for (MessageType type : {MessageType::kMission, MessageType::kGuidanceConfig}) {
    const QosProfile qos = default_qos(type, timing);
    EXPECT_EQ(qos.reliability, Reliability::kReliable);
    EXPECT_EQ(qos.durability, Durability::kTransientLocal);
    EXPECT_EQ(qos.history_depth, 1);
    EXPECT_EQ(qos.deadline, 0.0);
  }
  EXPECT_DOUBLE_EQ(default_qos(MessageType::kStatus, timing).deadline, 3.0);
  QosTiming lockstep;
  lockstep.deadline_periods = 0.0;
  EXPECT_EQ(default_qos(MessageType::kNavState, lockstep).deadline, 0.0);
  EXPECT_EQ(default_qos(MessageType::kYawRateReference, lockstep).deadline, 0.0);
  EXPECT_STREQ(default_topic(MessageType::kNavState), "mpcg/nav_state");
  EXPECT_STREQ(type_name(MessageType::kYawRateReference), "mpcg::YawRateReference");
}

TEST(DdsQos, RejectsBadProfiles) {
  QosTiming timing;
  timing.ts = 0.0;
  expect_input_error("qos.ts", [&] { default_qos(MessageType::kNavState, timing); });
  timing = QosTiming{};
  timing.heartbeat_period = 0.0;
  expect_input_error("qos.heartbeat_period", [&] { default_qos(MessageType::kNavState, timing); });
  QosProfile qos;
  qos.history_depth = 0;
  expect_input_error("qos.history_depth", [&] { validate(qos); });
  qos = QosProfile{};
  qos.deadline = std::numeric_limits<double>::quiet_NaN();
  expect_input_error("qos.deadline", [&] { validate(qos); });
  qos = QosProfile{};
  qos.max_instances = -1;  // 0 is unlimited, the default
  expect_input_error("qos.max_instances", [&] { validate(qos); });
  qos = QosProfile{};
  qos.ownership_strength = -1;
  expect_input_error("qos.ownership_strength", [&] { validate(qos); });
}

TEST(DdsQos, PartitionsAreCheckedByName) {
  QosProfile qos;
  qos.partitions = {"asv-1", "*", "fleet/a?"};
  EXPECT_NO_THROW(validate(qos));
  qos.partitions = {"asv-1", ""};
  expect_input_error("qos.partitions[1]", [&] { validate(qos); });
  qos.partitions = {"asv 1"};
  expect_input_error("qos.partitions[0]", [&] { validate(qos); });
  qos.partitions = {"asv\\1"};  // an escape one vendor's fnmatch would take, the other's not
  expect_input_error("qos.partitions[0]", [&] { validate(qos); });
  qos.partitions = {std::string(kMaxPartitionLength, 'p')};
  EXPECT_NO_THROW(validate(qos));
  qos.partitions = {std::string(kMaxPartitionLength + 1, 'p')};
  expect_input_error("qos.partitions[0]", [&] { validate(qos); });
  qos.partitions = {"asv-1", "asv-2", "asv-1"};
  expect_input_error("qos.partitions[2]", [&] { validate(qos); });
  // The participant's partitions, for its default profiles, the same way;
  // refused before any participant exists.
  ParticipantOptions options;
  options.partitions = {"asv-1", "asv-1"};
  expect_input_error("qos.partitions[1]",
                     [&] { make_participant(Vendor::kCyclone, 139, options); });
  options.partitions = {"asv-1"};
  EXPECT_EQ(make_participant(Vendor::kCyclone, 139, options)
                ->default_qos(MessageType::kNavState)
                .partitions,
            std::vector<std::string>{"asv-1"});
}

// The RTPS default mapping worked out by hand: domain 179 starts at
// 7400 + 250 * 179 = 52150; participant 0 listens at +10 and +11.
TEST(DdsPorts, WellKnownPortsFollowTheRtpsMapping) {
  EXPECT_EQ(discovery_multicast_port(0), 7400u);
  EXPECT_EQ(user_multicast_port(0), 7401u);
  EXPECT_EQ(discovery_unicast_port(179, 0), 52160u);
  EXPECT_EQ(user_unicast_port(179, 0), 52161u);
  EXPECT_EQ(discovery_unicast_port(72, 3), 25416u);

  EXPECT_EQ(well_known_port_owner(52160), (WellKnownPort{179, 0, true}));
  EXPECT_EQ(well_known_port_owner(52161), (WellKnownPort{179, 0, false}));
  EXPECT_EQ(well_known_port_owner(52150), (WellKnownPort{179, -1, true}));
  EXPECT_EQ(well_known_port_owner(7401), (WellKnownPort{0, -1, false}));
  EXPECT_EQ(well_known_port_owner(7473), (WellKnownPort{0, 31, false}));
  EXPECT_EQ(well_known_port_owner(65410), (WellKnownPort{232, 0, true}));
  // Offsets 2..9 belong to nobody, nor do indices from 32, nor ports below
  // 7400.
  EXPECT_FALSE(well_known_port_owner(52152).has_value());
  EXPECT_FALSE(well_known_port_owner(52159).has_value());
  EXPECT_FALSE(well_known_port_owner(7474).has_value());
  EXPECT_FALSE(well_known_port_owner(65535).has_value());
  EXPECT_FALSE(well_known_port_owner(7399).has_value());
  EXPECT_FALSE(well_known_port_owner(0).has_value());

  EXPECT_EQ(describe(WellKnownPort{179, 0, true}),
            "the unicast discovery port of participant 0 on domain 179");
  EXPECT_EQ(describe(WellKnownPort{5, -1, false}), "the multicast user data port of domain 5");
}

TEST(DdsMessages, TimeConvertsToAndFromSeconds) {
  EXPECT_EQ(msg::Time::from_seconds(12.125), (msg::Time{12, 125000000}));
  EXPECT_EQ(msg::Time::from_seconds(-0.5), (msg::Time{-1, 500000000}));
  EXPECT_EQ(msg::Time::from_seconds(1.9999999999), (msg::Time{2, 0}));
  EXPECT_DOUBLE_EQ((msg::Time{3, 250000000}).seconds(), 3.25);
  EXPECT_STREQ(msg::to_string(msg::SolverStatus::kFallbackSaturated), "fallback-saturated");
}

TEST(DdsBounds, ChecksNameTheField) {
  const std::string too_long(msg::kVehicleIdMax + 1, 'v');
  expect_input_error("NavState.vehicle_id", [&] { validate_bounds(sample_nav_state(too_long)); });
  expect_input_error("Mission.vehicle_id", [&] { validate_bounds(sample_mission(too_long)); });
  expect_input_error("GuidanceConfig.vehicle_id",
                     [&] { validate_bounds(sample_guidance_config(too_long)); });
  expect_input_error("YawRateReference.vehicle_id",
                     [&] { validate_bounds(sample_reference(too_long)); });
  expect_input_error("ActuatorCommand.vehicle_id",
                     [&] { validate_bounds(sample_command(too_long)); });
  expect_input_error("Status.vehicle_id", [&] { validate_bounds(sample_status(too_long)); });
  expect_input_error("Status.process", [&] { validate_bounds(sample_status("a", too_long)); });
  expect_input_error("Mission.waypoints",
                     [] { validate_bounds(sample_mission("a", 1, msg::kMaxWaypoints + 1)); });
  expect_input_error("YawRateReference.horizon",
                     [] { validate_bounds(sample_reference("a", msg::kMaxHorizonPoints + 1)); });
  msg::Status status = sample_status();
  status.text = std::string(msg::kStatusTextMax + 1, 't');
  expect_input_error("Status.text", [&] { validate_bounds(status); });
  msg::NavState nav = sample_nav_state(std::string("a\0b", 3));
  expect_input_error("NavState.vehicle_id", [&] { validate_bounds(nav); });
  nav = sample_nav_state();
  nav.source = static_cast<msg::NavSource>(9);
  expect_input_error("NavState.source", [&] { validate_bounds(nav); });
  nav = sample_nav_state();
  nav.stamp.nanosec = 1000000000u;
  expect_input_error("NavState.stamp.nanosec", [&] { validate_bounds(nav); });
  msg::Mission mission = sample_mission();
  mission.guidance_law = static_cast<msg::GuidanceLaw>(4);
  expect_input_error("Mission.guidance_law", [&] { validate_bounds(mission); });

  // At the bounds: accepted.
  EXPECT_NO_THROW(validate_bounds(sample_nav_state(std::string(msg::kVehicleIdMax, 'v'))));
  EXPECT_NO_THROW(validate_bounds(sample_mission("a", 1, msg::kMaxWaypoints)));
  EXPECT_NO_THROW(validate_bounds(sample_reference("a", msg::kMaxHorizonPoints)));
}

// Domains 100..101.
class DdsBoundsOnWrite : public ::testing::TestWithParam<Vendor> {
 protected:
  int domain() const { return 100 + (GetParam() == Vendor::kCyclone ? 0 : 1); }
};

TEST_P(DdsBoundsOnWrite, OversizedSamplesAreRejectedBeforeWriting) {
  auto link = make_link<msg::Mission>(GetParam(), GetParam(), domain());
  auto& reader = link.reader;
  auto& writer = link.writer;
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));

  expect_input_error("Mission.waypoints",
                     [&] { writer.write(sample_mission("alpha", 1, msg::kMaxWaypoints + 1)); });
  expect_input_error("Mission.vehicle_id", [&] {
    writer.write(sample_mission(std::string(msg::kVehicleIdMax + 1, 'v'), 1, 2));
  });
  EXPECT_EQ(writer.status().written, 0u);

  // At the bounds the sample goes through intact.
  const msg::Mission full =
      sample_mission(std::string(msg::kVehicleIdMax, 'v'), 2, msg::kMaxWaypoints);
  writer.write(full);
  ASSERT_TRUE(reader.wait_for_data(kDataTimeout));
  const auto samples = reader.take();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_TRUE(samples[0] == full);
  EXPECT_EQ(reader.status().invalid_samples, 0u);

  // The status text bound, on another topic of the same participant.
  auto status_writer = link.publisher->create_writer<msg::Status>();
  msg::Status status = sample_status();
  status.text = std::string(msg::kStatusTextMax + 1, 't');
  expect_input_error("Status.text", [&] { status_writer.write(status); });
}

INSTANTIATE_TEST_SUITE_P(Vendors, DdsBoundsOnWrite,
                         ::testing::Values(Vendor::kCyclone, Vendor::kFastDds),
                         [](const ::testing::TestParamInfo<Vendor>& p) {
                           return std::string(vendor_label(p.param));
                         });

}  // namespace
}  // namespace mpcg::dds::test
