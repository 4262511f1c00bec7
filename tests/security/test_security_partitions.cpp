// Per-vehicle permissions by DDS partition (issue 17, item 8): an identity
// granted only the partition asv-2 (vehicle-asv-2 of the test CA) can
// neither read nor write asv-1's topics, on Cyclone, on Fast DDS and across
// them. Each side is a partition_peer process (Cyclone keeps one security
// configuration per domain and process). Domains 2, 3, 138 (139: the plain
// partition routing test of tests/dds).
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "mpcg/process/child_process.hpp"
#include "support/processes.hpp"

namespace mpcg::security_test {
namespace {

using namespace mpcg::test;
using namespace std::chrono_literals;

const fs::path kCa = MPCG_SECURITY_CA;

struct PartitionCase {
  const char* name;
  const char* fleet_vendor;    // the guidance_server identity's side
  const char* vehicle_vendor;  // the vehicle-asv-2 identity's side
  int domain;
};

void PrintTo(const PartitionCase& c, std::ostream* out) {
  *out << c.name << " on domain " << c.domain;
}

process::ChildProcess start_peer(const fs::path& dir, const std::string& role,
                                 const std::string& vendor, const std::string& identity,
                                 int domain) {
  return process::ChildProcess(
      role,
      {MPCG_PARTITION_PEER, "--role", role, "--out", (dir / (role + ".json")).string(), "--seconds",
       "8", "--dds", vendor, "--domain", std::to_string(domain), "--secure", kCa.string(),
       "--secure-identity", identity},
      (dir / (role + ".log")).string());
}

class SecurePartitions : public ::testing::TestWithParam<PartitionCase> {};

TEST_P(SecurePartitions, AVehicleIdentityNeitherReadsNorWritesAnotherVehicle) {
  const PartitionCase& c = GetParam();
  const fs::path dir = scratch(std::string("partitions-") + c.name);
  process::ChildProcess fleet =
      start_peer(dir, "fleet", c.fleet_vendor, "guidance_server", c.domain);
  process::ChildProcess vehicle =
      start_peer(dir, "vehicle", c.vehicle_vendor, "vehicle-asv-2", c.domain);
  // Each stops by itself after 8 s of traffic.
  EXPECT_EQ(vehicle.wait_for(40000ms), std::optional<int>(0)) << file_text(dir / "vehicle.log");
  EXPECT_EQ(fleet.wait_for(40000ms), std::optional<int>(0)) << file_text(dir / "fleet.log");
  ASSERT_TRUE(fs::exists(dir / "vehicle.json")) << file_text(dir / "vehicle.log");
  ASSERT_TRUE(fs::exists(dir / "fleet.json")) << file_text(dir / "fleet.log");
  const nlohmann::json v = read_json(dir / "vehicle.json");
  const nlohmann::json f = read_json(dir / "fleet.json");
  EXPECT_TRUE(v["errors"].empty()) << v.dump(2);
  EXPECT_TRUE(f["errors"].empty()) << f.dump(2);

  // Its own access control refuses every entity outside asv-2: asv-1's
  // NavState and references, the wildcard, the default partition.
  for (const char* entity : {"nav_writer_asv-1", "reference_reader_asv-1", "reference_reader_*",
                             "mission_writer_default"}) {
    ASSERT_TRUE(v["refused"].contains(entity)) << entity << ": " << v.dump(2);
    EXPECT_NE(v["refused"][entity].get<std::string>(), "") << entity << " was created";
  }
  // In its own partition it reads its own references (160 written in 8 s;
  // it takes every 50 ms, keep-last 1: most of them) and none of asv-1's,
  // which flow all along in asv-1.
  EXPECT_GT(v["counts"].value("asv-2/asv-2", 0), 40) << v.dump(2);
  EXPECT_EQ(v["counts"].value("asv-2/asv-1", 0), 0) << v.dump(2);
  // What it writes reaches the fleet in asv-2 only: its NavStates for
  // vehicle asv-1 arrive in asv-2, where the vehicle_id does not match the
  // partition (guidance_server --vehicle-partitions refuses them), never in
  // asv-1.
  EXPECT_EQ(f["counts"].value("asv-1/asv-1", 0), 0) << f.dump(2);
  EXPECT_EQ(f["counts"].value("asv-1/asv-2", 0), 0) << f.dump(2);
  EXPECT_GT(f["counts"].value("asv-2/asv-2", 0), 20) << f.dump(2);
  EXPECT_GT(f["counts"].value("asv-2/asv-1", 0), 20) << f.dump(2);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecurePartitions,
                         ::testing::Values(PartitionCase{"cyclone", "cyclone", "cyclone", 2},
                                           PartitionCase{"fastdds", "fastdds", "fastdds", 3},
                                           PartitionCase{"fleet_cyclone_vehicle_fastdds", "cyclone",
                                                         "fastdds", 138}),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace mpcg::security_test
