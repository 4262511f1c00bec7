// Partitions (QosProfile::partitions): a sample reaches only the readers
// that share a partition with its writer, on Cyclone, on Fast DDS and across
// them; "*" reads every named partition. All in one test on domain 139 (the
// domains of issue 17 item 8), one writer per vendor and partition.
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "dds_test_util.hpp"
#include "mpcg/process/runtime.hpp"

namespace mpcg::dds::test {
namespace {

QosProfile in(const Participant& participant, std::vector<std::string> partitions) {
  QosProfile qos = participant.default_qos(MessageType::kNavState);
  qos.deadline = 0.0;
  qos.liveliness_lease = 0.0;
  qos.partitions = std::move(partitions);
  return qos;
}

TEST(DdsPartitions, SamplesReachOnlyTheirPartitionOnBothVendorsAndAcross) {
  constexpr int kDomain = 139;
  auto cyclone = make_participant(Vendor::kCyclone, kDomain);
  auto fastdds = make_participant(Vendor::kFastDds, kDomain);
  // Writers: each vendor in asv-1 and in asv-2, vehicle_id "<vendor>/<partition>".
  std::map<std::string, Writer<msg::NavState>> writers;
  for (const auto& [name, participant] : {std::pair{"cyclone", cyclone}, {"fastdds", fastdds}}) {
    for (const std::string partition : {"asv-1", "asv-2"}) {
      writers[std::string(name) + "/" + partition] =
          participant->create_writer<msg::NavState>(in(*participant, {partition}));
    }
  }
  // Readers: each vendor in asv-1, in "*" and in the default partition.
  std::map<std::string, Reader<msg::NavState>> readers;
  for (const auto& [name, participant] : {std::pair{"cyclone", cyclone}, {"fastdds", fastdds}}) {
    readers[std::string(name) + " asv-1"] =
        participant->create_reader<msg::NavState>(in(*participant, {"asv-1"}));
    readers[std::string(name) + " *"] =
        participant->create_reader<msg::NavState>(in(*participant, {"*"}));
    readers[std::string(name) + " default"] =
        participant->create_reader<msg::NavState>(in(*participant, {}));
  }
  // asv-1 readers match the two asv-1 writers, "*" all four.
  for (auto& [name, reader] : readers) {
    if (name.find("default") != std::string::npos) continue;
    const std::uint32_t want = name.find('*') != std::string::npos ? 4 : 2;
    ASSERT_TRUE(reader.wait_for_writers(want, kMatchTimeout)) << name;
  }
  std::map<std::string, std::map<std::string, int>> seen;  // reader -> vehicle_id -> samples
  msg::NavState nav;
  const double end = process::monotonic_seconds() + 3.0;
  while (process::monotonic_seconds() < end) {
    ++nav.seq;
    for (auto& [id, writer] : writers) {
      nav.vehicle_id = id;
      writer.write(nav);
    }
    std::this_thread::sleep_for(20ms);
    for (auto& [name, reader] : readers) {
      for (const msg::NavState& got : reader.take()) ++seen[name][got.vehicle_id];
    }
  }
  for (const char* vendor : {"cyclone", "fastdds"}) {
    const std::string v(vendor);
    // asv-1 readers: both vendors' asv-1 writers, never asv-2's.
    auto& one = seen[v + " asv-1"];
    EXPECT_GT(one["cyclone/asv-1"], 20) << v;
    EXPECT_GT(one["fastdds/asv-1"], 20) << v;
    EXPECT_EQ(one.count("cyclone/asv-2") + one.count("fastdds/asv-2"), 0u) << v;
    // "*": all four.
    for (const char* id : {"cyclone/asv-1", "cyclone/asv-2", "fastdds/asv-1", "fastdds/asv-2"}) {
      EXPECT_GT(seen[v + " *"][id], 20) << v << " * " << id;
    }
    // The default partition: none of them.
    EXPECT_TRUE(seen[v + " default"].empty()) << v;
    EXPECT_EQ(readers[v + " default"].matched_writers(), 0u) << v;
  }
  // Other partitions are no QoS mismatch (Cyclone reports them as one,
  // policy partition; the layer leaves them out): no event, no count.
  for (auto& [name, reader] : readers) EXPECT_EQ(reader.status().incompatible_qos, 0u) << name;
  for (auto& [name, writer] : writers) EXPECT_EQ(writer.status().incompatible_qos, 0u) << name;
  EXPECT_EQ(cyclone->event_totals().incompatible_qos, 0u);
  EXPECT_EQ(fastdds->event_totals().incompatible_qos, 0u);
}

}  // namespace
}  // namespace mpcg::dds::test
