// DDS Security on both vendors: the test CA's certificates, the file checks,
// secure lock-step runs that complete the lawnmower while intruders on the
// same domain get nothing in and nothing out, cross-vendor secure runs, and
// the cross-vendor handshake direction (the trap of dds-interop.md).
// Domains 200-205 and 209 (CMakeLists.txt).
#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <set>
#include <thread>

#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/participant.hpp"
#include "mpcg/process/process_options.hpp"
#include "support/processes.hpp"

namespace mpcg::security_test {
namespace {

using namespace mpcg::test;

using namespace std::chrono_literals;

const fs::path kCa = MPCG_SECURITY_CA;

/// SHA-256 of the DER-encoded subject name of a PEM certificate, in hex,
/// computed as Fast DDS does (X509_NAME_digest); Cyclone hashes the same
/// bytes. The script draws these through its own encoding; this checks them.
std::string subject_hash(const fs::path& file) {
  std::unique_ptr<FILE, int (*)(FILE*)> in(std::fopen(file.c_str(), "r"), std::fclose);
  if (!in) return "";
  std::unique_ptr<X509, void (*)(X509*)> cert(PEM_read_X509(in.get(), nullptr, nullptr, nullptr),
                                              X509_free);
  if (!cert) return "";
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (X509_NAME_digest(X509_get_subject_name(cert.get()), EVP_sha256(), digest, &length) != 1) {
    return "";
  }
  std::string hex;
  char byte[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// ------------------------------------------------------------ certificates

TEST(SecurityCa, EveryCycloneIdentityHashesBelowEveryFastDdsOne) {
  std::vector<std::string> cyclone, fastdds;
  for (const fs::path& dir : {kCa, kCa / "foreign"}) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      const bool is_cyclone = ends_with(name, ".cyclone.cert");
      const bool is_fastdds = ends_with(name, ".fastdds.cert");
      if (!is_cyclone && !is_fastdds) continue;
      const std::string hash = subject_hash(entry.path());
      ASSERT_EQ(hash.size(), 64u) << name;
      (is_cyclone ? cyclone : fastdds).push_back(hash);
    }
  }
  // guidance_server, vehicle_sim, low_level_controller, mission, record,
  // monitor, bench_client, vehicle-asv-1, vehicle-asv-2, intruder, and the
  // foreign intruder.
  ASSERT_EQ(cyclone.size(), 11u);
  ASSERT_EQ(fastdds.size(), 11u);
  // Hex strings of equal length order as the numbers do.
  EXPECT_LT(*std::max_element(cyclone.begin(), cyclone.end()),
            *std::min_element(fastdds.begin(), fastdds.end()));
}

// ------------------------------------------------------------- file checks

void expect_secure_error(const std::string& fragment, const std::function<void()>& call) {
  try {
    call();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "secure");
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(SecurityFiles, NameTheMissingFile) {
  const fs::path dir = scratch("security-files");
  for (const char* file : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s",
                           "guidance_server.cyclone.cert", "guidance_server.cyclone.key"}) {
    fs::copy_file(kCa / file, dir / file);
  }
  expect_secure_error("permissions-guidance_server.p7s", [&] {
    dds::SecurityFiles::from_directory(dir.string(), "guidance_server", dds::Vendor::kCyclone);
  });
  // No Fast DDS certificate and no generic one: the generic one is named.
  fs::copy_file(kCa / "permissions-guidance_server.p7s", dir / "permissions-guidance_server.p7s");
  expect_secure_error("guidance_server.cert", [&] {
    dds::SecurityFiles::from_directory(dir.string(), "guidance_server", dds::Vendor::kFastDds);
  });
  const dds::SecurityFiles files =
      dds::SecurityFiles::from_directory(dir.string(), "guidance_server", dds::Vendor::kCyclone);
  EXPECT_EQ(files.identity_certificate, (dir / "guidance_server.cyclone.cert").string());
  expect_secure_error("no such directory", [&] {
    dds::SecurityFiles::from_directory((dir / "nowhere").string(), "x", dds::Vendor::kCyclone);
  });
  // make_participant checks hand-made sets too.
  dds::ParticipantOptions options;
  options.security = files;
  options.security.governance = (dir / "gone.p7s").string();
  expect_secure_error("gone.p7s",
                      [&] { dds::make_participant(dds::Vendor::kFastDds, 204, options); });
  fs::remove_all(dir);
}

TEST(SecurityFiles, ProcessesAndLaunchRefuseAMissingFileBeforeStarting) {
  const fs::path dir = scratch("security-flags");
  fs::copy(kCa, dir / "ca", fs::copy_options::recursive);
  fs::remove(dir / "ca" / "permissions-vehicle_sim.p7s");
  EXPECT_EQ(run("guidance_server",
                {bin("guidance_server"), "--secure", (dir / "nowhere").string(), "--domain", "204"},
                dir / "server.out", 30s),
            2);
  EXPECT_NE(file_text(dir / "server.out").find("secure"), std::string::npos);
  EXPECT_EQ(run("launch",
                {bin("mpcg"), "launch", "--lockstep", "--secure", (dir / "ca").string(), "--domain",
                 "204", "--out", (dir / "run").string()},
                dir / "launch.out", 30s),
            2);
  const std::string out = file_text(dir / "launch.out");
  EXPECT_NE(out.find("permissions-vehicle_sim.p7s"), std::string::npos) << out;
  EXPECT_EQ(out.find("mpcg launch: mission on"), std::string::npos) << "started a child";
  fs::remove_all(dir);
}

// ------------------------------------------- secure runs and intruders

struct Probe {
  std::string name, vehicle;
  std::vector<std::string> security;  // flags
};

/// Starts a security_probe; its report goes to dir/<name>.json when stopped.
process::ChildProcess start_probe(const fs::path& dir, const Probe& probe,
                                  const std::string& vendor, int domain) {
  std::vector<std::string> argv = {MPCG_PROBE,
                                   "--vehicle",
                                   probe.vehicle,
                                   "--out",
                                   (dir / (probe.name + ".json")).string(),
                                   "--seconds",
                                   "220",
                                   "--lockstep",
                                   "--dds",
                                   vendor,
                                   "--domain",
                                   std::to_string(domain)};
  argv.insert(argv.end(), probe.security.begin(), probe.security.end());
  return process::ChildProcess(probe.name, argv, (dir / (probe.name + ".log")).string());
}

int launch(const fs::path& dir, int domain, std::vector<std::string> flags) {
  flags.insert(flags.begin(), {"--secure", kCa.string()});
  return launch_lockstep(dir, domain, flags, dir / "launch.out");
}

void expect_lawnmower_complete(const fs::path& dir) {
  expect_lawnmower_summary(dir);
  EXPECT_GT(read_log(dir / "log.csv").size(), 1000u);
}

class SecureLaunch : public ::testing::TestWithParam<std::string> {};

TEST_P(SecureLaunch, CompletesTheLawnmowerAndIntrudersGetNothing) {
  const std::string vendor = GetParam();
  const int domain = vendor == "cyclone" ? 200 : 201;
  const fs::path dir = scratch("secure-" + vendor);
  auto as = [](const fs::path& ca) {
    return std::vector<std::string>{"--secure", ca.string(), "--secure-identity"};
  };
  auto with = [](std::vector<std::string> flags, const std::string& identity) {
    flags.push_back(identity);
    return flags;
  };
  const std::vector<Probe> probes = {
      // A permitted client (bench_client may publish NavState and Mission and
      // read references): the control that the same path works with rights.
      {"friend", "friend-1", with(as(kCa), "bench_client")},
      // monitor may read references but publish neither Mission nor NavState.
      {"monitor", "monitor-1", with(as(kCa), "monitor")},
      {"plain", "intruder-plain", {}},  // no security at all
      // A certificate of our identity CA, permissions that grant nothing.
      {"denied", "intruder-denied", with(as(kCa), "intruder")},
      // The same certificate, permissions for everything from a rogue CA.
      {"forged", "intruder-forged", with(as(kCa / "forged"), "intruder")},
      // Certificate and permissions from a rogue CA.
      {"foreign", "intruder-foreign", with(as(kCa / "foreign"), "intruder")},
  };
  std::vector<process::ChildProcess> children;
  for (const Probe& probe : probes) children.push_back(start_probe(dir, probe, vendor, domain));
  const int status = launch(dir, domain, {"--dds", vendor});
  for (process::ChildProcess& child : children) child.stop(10000ms);
  ASSERT_EQ(status, 0) << file_text(dir / "launch.out");
  expect_lawnmower_complete(dir);

  std::map<std::string, nlohmann::json> report;
  for (const Probe& probe : probes) {
    ASSERT_TRUE(fs::exists(dir / (probe.name + ".json"))) << file_text(dir / (probe.name + ".log"));
    report[probe.name] = read_json(dir / (probe.name + ".json"));
  }
  // The permitted client was served, and saw the run's references.
  const nlohmann::json& ok = report["friend"];
  EXPECT_TRUE(ok["errors"].empty()) << ok.dump();
  EXPECT_GT(ok["references"].value("friend-1", 0), 0) << ok.dump();
  // (It polls every 0.125 s and keeps the latest per vehicle: a sample of them.)
  EXPECT_GT(ok["references"].value("asv-1", 0), 10) << ok.dump();
  // The server never answered an intruder's mission and NavState: the
  // permitted reader saw references for no other vehicle.
  for (const auto& [vehicle, count] : ok["references"].items()) {
    EXPECT_TRUE(vehicle == "asv-1" || vehicle == "friend-1") << vehicle << ": " << count;
  }
  // Least privilege: monitor's own access control refused its writers, and
  // its reader works.
  const nlohmann::json& monitor = report["monitor"];
  EXPECT_TRUE(monitor["errors"].contains("mission") && monitor["errors"].contains("nav") &&
              !monitor["errors"].contains("reader") && !monitor["errors"].contains("participant"))
      << monitor.dump();
  EXPECT_GT(monitor["references"].value("asv-1", 0), 10) << monitor.dump();
  EXPECT_EQ(monitor["references"].value("monitor-1", 0), 0) << monitor.dump();
  // The intruders read no reference and matched nobody.
  for (const char* name : {"plain", "denied", "forged", "foreign"}) {
    const nlohmann::json& r = report[name];
    EXPECT_TRUE(r["references"].empty()) << name << ": " << r.dump();
    EXPECT_EQ(r["reader_max_matched"].get<int>(), 0) << name;
    EXPECT_EQ(r["nav_max_matched"].get<int>(), 0) << name;
    EXPECT_EQ(r["mission_max_matched"].get<int>(), 0) << name;
  }
  // Those with credentials of their own did take part locally...
  for (const char* name : {"plain", "forged", "foreign"}) {
    EXPECT_TRUE(report[name]["errors"].empty()) << name << ": " << report[name].dump();
    EXPECT_GT(report[name]["navs_written"].get<int>(), 0) << name;
  }
  // ...while the denied one's own access control refused its endpoints.
  const nlohmann::json& denied = report["denied"]["errors"];
  EXPECT_TRUE(denied.contains("participant") ||
              (denied.contains("reader") && denied.contains("mission") && denied.contains("nav")))
      << denied.dump();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecureLaunch, ::testing::Values("cyclone", "fastdds"),
                         [](const auto& param) { return param.param; });

// ------------------------------------------------------------ cross-vendor

struct CrossCase {
  const char* name;
  int domain;
  std::vector<std::string> flags;
};

void PrintTo(const CrossCase& c, std::ostream* out) {
  *out << c.name << " on domain " << c.domain;
}

class SecureCrossVendor : public ::testing::TestWithParam<CrossCase> {};

// With the per-vendor certificates of the test CA (every Cyclone identity
// hashes lower, so Cyclone starts every cross-vendor handshake) both
// directions complete.
TEST_P(SecureCrossVendor, CompletesTheLawnmower) {
  const CrossCase& c = GetParam();
  const fs::path dir = scratch(std::string("secure-") + c.name);
  ASSERT_EQ(launch(dir, c.domain, c.flags), 0) << file_text(dir / "launch.out");
  expect_lawnmower_complete(dir);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Pairs, SecureCrossVendor,
    ::testing::Values(
        CrossCase{"guidance_fastdds", 202, {"--dds", "cyclone", "--dds-guidance", "fastdds"}},
        CrossCase{"guidance_cyclone", 203, {"--dds", "fastdds", "--dds-guidance", "cyclone"}}),
    [](const auto& param) { return std::string(param.param.name); });

// ------------------------------------------------------------ ownership

// Two secure Fast DDS guidance servers of one strength (an operator's
// mistake): both warn of the tie, and so does a secure Fast DDS monitor.
// Each writer's strength travels in discovery under DDS Security too.
// Domain 209.
TEST(SecureOwnership, ATieOfTwoFastDdsServersIsWarnedByBothAndByTheMonitor) {
  const fs::path dir = scratch("secure-tie");
  auto secure = [&](std::vector<std::string> argv) {
    argv.insert(argv.end(), {"--dds", "fastdds", "--domain", "209", "--secure", kCa.string()});
    return argv;
  };
  std::vector<process::ChildProcess> servers;
  for (const std::string name : {"first", "second"}) {
    servers.emplace_back(name, secure({bin("guidance_server"), "--strength", "5"}),
                         (dir / (name + ".log")).string());
  }
  process::ChildProcess monitor("monitor",
                                secure({bin("mpcg"), "monitor", "--json", "--duration", "6"}),
                                (dir / "monitor.log").string());
  const std::optional<int> monitored = monitor.wait_for(40s);
  ASSERT_TRUE(monitored.has_value()) << "the monitor did not end";
  EXPECT_EQ(*monitored, 0) << file_text(dir / "monitor.log");
  const std::string seen = file_text(dir / "monitor.log");
  EXPECT_NE(seen.find(R"("event":"ownership_tie")"), std::string::npos) << seen;
  EXPECT_NE(seen.find(R"("strength":5)"), std::string::npos) << seen;
  EXPECT_NE(seen.find(R"("writers":2)"), std::string::npos) << seen;
  for (const std::string name : {"first", "second"}) {
    const std::string log = file_text(dir / (name + ".log"));
    EXPECT_NE(log.find("publish references at the same strength 5"), std::string::npos)
        << name << ":\n"
        << log;
  }
  for (process::ChildProcess& server : servers) EXPECT_EQ(server.stop(10s), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

/// The Cyclone and Fast DDS sides of a secure pair in this process, each
/// with the certificate of `*_cert_vendor` ("cyclone" or "fastdds"-ordered),
/// with the stall recovery the processes have (process::stalled_peer_watch)
/// or, `Recovery::kNone`, the vendors alone.
struct SecurePair {
  enum class Recovery { kPeerWatch, kNone };
  std::shared_ptr<dds::Participant> cyclone, fastdds;

  SecurePair(int domain, const std::string& cyclone_cert_vendor,
             const std::string& fastdds_cert_vendor, Recovery recovery) {
    cyclone = dds::make_participant(dds::Vendor::kCyclone, domain,
                                    options("guidance_server", cyclone_cert_vendor, recovery));
    fastdds = dds::make_participant(dds::Vendor::kFastDds, domain,
                                    options("vehicle_sim", fastdds_cert_vendor, recovery));
  }
  static dds::ParticipantOptions options(const std::string& identity,
                                         const std::string& cert_vendor, Recovery recovery) {
    dds::ParticipantOptions options;
    if (recovery == Recovery::kPeerWatch)
      options.peer_watch = process::stalled_peer_watch(identity);
    options.name = identity;
    options.security.identity_ca = (kCa / "identity_ca.pem").string();
    options.security.permissions_ca = (kCa / "permissions_ca.pem").string();
    options.security.governance = (kCa / "governance.p7s").string();
    options.security.permissions = (kCa / ("permissions-" + identity + ".p7s")).string();
    options.security.identity_certificate =
        (kCa / (identity + "." + cert_vendor + ".cert")).string();
    options.security.private_key = (kCa / (identity + "." + cert_vendor + ".key")).string();
    return options;
  }
};

/// NavState from vehicle_sim (Fast DDS) to guidance_server (Cyclone):
/// whether `count` samples arrive within `timeout`.
bool nav_flows(SecurePair& pair, std::chrono::seconds timeout) {
  auto reader = pair.cyclone->create_reader<msg::NavState>();
  auto writer = pair.fastdds->create_writer<msg::NavState>();
  msg::NavState nav;
  nav.vehicle_id = "asv-1";
  std::size_t received = 0;
  const double end = process::monotonic_seconds() + static_cast<double>(timeout.count());
  while (process::monotonic_seconds() < end && received < 5) {
    ++nav.seq;
    writer.write(nav);
    if (reader.wait_for_data(100ms)) received += reader.take().size();
  }
  return received >= 5;
}

// With the processes' recovery: the vendors' handshake stall (about one
// pair in ten, docs/security.md) recreates a participant after 5 s rather
// than failing the pair for good.
TEST(SecureHandshake, CycloneStartingWorksAcrossVendors) {
  SecurePair pair(204, "cyclone", "fastdds", SecurePair::Recovery::kPeerWatch);
  EXPECT_TRUE(nav_flows(pair, 60s));
  std::printf("[ measured ] participants recreated: Cyclone %llu, Fast DDS %llu\n",
              static_cast<unsigned long long>(pair.cyclone->recreations()),
              static_cast<unsigned long long>(pair.fastdds->recreations()));
}

// The known failure, kept as a check so that a vendor update that fixes it
// shows: with the certificates swapped Fast DDS 2.9.1 starts the handshake
// with classic DH, which Cyclone 0.10.2 rejects ("Failed to convert octet
// sequence to ASN1 integer"), and nothing ever flows. Both sides still
// work with peers of their own vendor.
TEST(SecureHandshake, FastDdsStartingFailsWithCyclone0102) {
  SecurePair pair(205, "fastdds", "cyclone", SecurePair::Recovery::kNone);
  EXPECT_FALSE(nav_flows(pair, 8s));
}

}  // namespace
}  // namespace mpcg::security_test
