// Per-vehicle permissions by DDS partition (issue 17, item 8): beside a
// secure lock-step run of asv-1 under --vehicle-partitions (the fleet
// identities), a participant with the vehicle-asv-2 identity (granted the
// partition asv-2 only) can neither read nor write asv-1's topics, and its
// NavStates for asv-1 are refused by the server: asv-1 flies its whole
// lawnmower, asv-2's own mission is served. On Cyclone, on Fast DDS and
// across them. The asv-2 side is a partition_peer process (Cyclone keeps
// one security configuration per domain and process). Domains 2, 3, 138
// (139: tests/dds DdsPartitions).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "mpcg/common/input_error.hpp"
#include "mpcg/process/child_process.hpp"
#include "mpcg/process/process_options.hpp"
#include "support/processes.hpp"

namespace mpcg::security_test {
namespace {

using namespace mpcg::test;
using namespace std::chrono_literals;

const fs::path kCa = MPCG_SECURITY_CA;

struct PartitionCase {
  const char* name;
  const char* run_vendor;     // the run's processes but guidance_server
  const char* server_vendor;  // guidance_server's
  const char* peer_vendor;    // the vehicle-asv-2 participant's
  int domain;
};

void PrintTo(const PartitionCase& c, std::ostream* out) {
  *out << c.name << " on domain " << c.domain;
}

// No DDS: which partitions a process's participant takes.
TEST(VehiclePartitions, OneVehicleItsOwnAFleetTheDefault) {
  process::ProcessOptions options;
  EXPECT_TRUE(process::vehicle_partitions(options, "asv-1").empty());  // flag off
  options.vehicle_partitions = true;
  EXPECT_EQ(process::vehicle_partitions(options, "asv-1"), std::vector<std::string>{"asv-1"});
  EXPECT_TRUE(process::vehicle_partitions(options, "").empty());  // a fleet server
  try {
    process::vehicle_partitions(options, "asv 1");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "vehicle");
  }
}

class SecurePartitions : public ::testing::TestWithParam<PartitionCase> {};

TEST_P(SecurePartitions, AVehicleIdentityNeitherReadsNorSteersAnother) {
  const PartitionCase& c = GetParam();
  const fs::path dir = scratch(std::string("partitions-") + c.name);
  process::ChildProcess peer(
      "partition_peer",
      {MPCG_PARTITION_PEER, "--out", (dir / "asv-2.json").string(), "--seconds", "200",
       "--lockstep", "--dds", c.peer_vendor, "--domain", std::to_string(c.domain), "--secure",
       kCa.string(), "--secure-identity", "vehicle-asv-2"},
      (dir / "asv-2.log").string());
  const int status = launch_lockstep(dir, c.domain,
                                     {"--secure", kCa.string(), "--vehicle-partitions", "--dds",
                                      c.run_vendor, "--dds-guidance", c.server_vendor},
                                     dir / "launch.out");
  peer.stop(10000ms);
  ASSERT_EQ(status, 0) << file_text(dir / "launch.out");
  // asv-1's leg was not skipped: every segment of the lawnmower, in order.
  expect_lawnmower_summary(dir);
  EXPECT_GT(read_log(dir / "log.csv").size(), 1000u);

  ASSERT_TRUE(fs::exists(dir / "asv-2.json")) << file_text(dir / "asv-2.log");
  const nlohmann::json v = read_json(dir / "asv-2.json");
  EXPECT_TRUE(v["errors"].empty()) << v.dump(2);
  // Its own access control refuses every entity outside asv-2: asv-1's
  // NavState and references, the wildcard, the default partition.
  for (const char* entity : {"nav_writer_asv-1", "reference_reader_asv-1", "reference_reader_*",
                             "mission_writer_default"}) {
    ASSERT_TRUE(v["refused"].contains(entity)) << entity << ": " << v.dump(2);
    EXPECT_NE(v["refused"][entity].get<std::string>(), "") << entity << " was created";
  }
  // In its own partition the server answers its own NavStates (one every
  // 0.1 s; it takes every 50 ms, keep-last 1) and it reads none of asv-1's
  // references, written all along in asv-1.
  EXPECT_GT(v["counts"].value("asv-2/asv-2", 0), 20) << v.dump(2);
  EXPECT_EQ(v["counts"].value("asv-2/asv-1", 0), 0) << v.dump(2);
  EXPECT_GT(v["written"].get<int>(), 40) << v.dump(2);
  std::printf("asv-2: %d own references read, %d of asv-1, %d NavStates written (half for asv-1)\n",
              v["counts"].value("asv-2/asv-2", 0), v["counts"].value("asv-2/asv-1", 0),
              v["written"].get<int>());
  // Its NavStates for asv-1 came in asv-2's partition: refused, named.
  const std::string server = file_text(dir / "guidance_server.log");
  EXPECT_NE(server.find("NavState.vehicle_id rejected: 'asv-1' came in the partition of vehicle "
                        "'asv-2'"),
            std::string::npos)
      << server;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Vendors, SecurePartitions,
    ::testing::Values(PartitionCase{"cyclone", "cyclone", "cyclone", "cyclone", 2},
                      PartitionCase{"fastdds", "fastdds", "fastdds", "fastdds", 3},
                      // asv-2's identity on Cyclone, guidance_server on Fast DDS.
                      PartitionCase{"server_fastdds_peer_cyclone", "cyclone", "fastdds", "cyclone",
                                    138}),
    [](const auto& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace mpcg::security_test
