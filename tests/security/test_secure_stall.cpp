// The secure cross-vendor stall (docs/security.md, "The cross-vendor
// stall"), provoked: the handshake's Final message is dropped on loopback
// (an iptables rule on this test's domain only, removed after the first
// drop), as Fast DDS 2.9.1 loses it when Cyclone 0.10.2 bundles it behind a
// secured submessage. Cyclone never sends it again, so without recovery the
// pair never matches. The Cyclone side sees the peer without endpoints and
// recreates its participant; the lock-step lawnmower completes.
// Domain 104. Needs iptables (root); skipped without it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "support/processes.hpp"

namespace mpcg::security_test {
namespace {

using namespace mpcg::test;
using namespace std::chrono_literals;

const fs::path kCa = MPCG_SECURITY_CA;
constexpr int kDomain = 104;

/// std::system's status (a helper, so that the callers may ignore it).
int shell(const std::string& command) {
  return std::system(command.c_str());
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The rule: UDP to the domain's ports (RTPS: 7400 + 250 x domain, 250 ports)
/// from Cyclone (RTPS vendor id 0x0110, bytes 6-7 of the RTPS header, 34-35
/// of the IP packet) whose payload holds a PKI-DH Final handshake message.
/// (Fast DDS sends a lost Final again when the Reply comes again; Cyclone
/// does not, which is the stall.)
std::string rule(const char* action) {
  const int low = 7400 + 250 * kDomain;
  return std::string("iptables ") + action + " INPUT -i lo -p udp --dport " + std::to_string(low) +
         ":" + std::to_string(low + 249) +
         " -m u32 --u32 '32&0xFFFF=0x0110' -m string --algo bm --string 'PKI-DH:1.0+Final'"
         " -j DROP -m comment --comment "
         "mpcg-secure-stall-104";
}

/// Packets the rule dropped so far, -1 if it is not there.
long dropped() {
  std::unique_ptr<FILE, int (*)(FILE*)> out(
      popen("iptables -L INPUT -v -x -n 2>/dev/null | grep mpcg-secure-stall-104", "r"), pclose);
  if (!out) return -1;
  long packets = -1;
  if (std::fscanf(out.get(), "%ld", &packets) != 1) return -1;
  return packets;
}

std::size_t lines_with(const fs::path& file, const std::string& text) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.find(text) != std::string::npos;
  return n;
}

TEST(SecureStall, RecoversFromALostHandshakeFinal) {
  if (shell("iptables -L INPUT -n >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no iptables here (needs root)";
  }
  shell(rule("-D"));  // a rule left by an aborted run
  ASSERT_EQ(shell(rule("-I")), 0);
  const fs::path dir = scratch("secure-stall");
  // The first Final dropped, then the rule goes: one pair stalls.
  std::atomic<bool> done{false};
  std::atomic<double> drop_at{0.0}, first_row_at{0.0};
  std::thread watcher([&] {
    while (!done) {
      if (drop_at == 0.0 && dropped() > 0) {
        drop_at = now_seconds();
        shell(rule("-D"));
      }
      if (drop_at > 0.0 && first_row_at == 0.0 && fs::exists(dir / "log.csv") &&
          read_log(dir / "log.csv").size() > 0) {
        first_row_at = now_seconds();
      }
      std::this_thread::sleep_for(20ms);
    }
  });
  // guidance_server on Cyclone, the rest on Fast DDS: the stalled pair
  // seen in the wild (run 1 of docs/security.md).
  const int status = launch_lockstep(
      dir, kDomain, {"--secure", kCa.string(), "--dds", "fastdds", "--dds-guidance", "cyclone"},
      dir / "launch.out");
  done = true;
  watcher.join();
  shell(rule("-D"));
  ASSERT_GT(drop_at.load(), 0.0) << "no Final was dropped: the stall was not provoked";
  ASSERT_EQ(status, 0) << file_text(dir / "launch.out");
  expect_lawnmower_summary(dir);
  EXPECT_GT(read_log(dir / "log.csv").size(), 1000u);
  // No reference outside the bound (r_max 20 deg/s, docs/reliability.md).
  EXPECT_LE(read_json(dir / "summary.json")["max_abs_r_ref_deg"].get<double>(), 20.0 + 1e-9);
  // guidance_server noticed the peer without endpoints and recreated itself.
  EXPECT_GE(lines_with(dir / "guidance_server.log", "recreating this participant"), 1u)
      << file_text(dir / "guidance_server.log");
  // References flowed again (the recorder's first row) within 15 s of the
  // drop: the 5 s bound, the watch's 1 s period and a new handshake.
  ASSERT_GT(first_row_at.load(), 0.0);
  const double recovery = first_row_at - drop_at;
  std::printf("recovery: first row %.2f s after the dropped Final\n", recovery);
  EXPECT_LT(recovery, 15.0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::security_test
