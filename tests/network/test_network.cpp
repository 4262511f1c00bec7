// Two hosts on one machine: two network namespaces joined by a veth pair
// (10.77.0.1 and 10.77.0.2, inside the namespaces only), made and removed by
// each test. Participants in them find each other only through --interface
// and --peers, multicast off: net_peer (echo / ask) on each vendor and
// across vendors, and a guidance_server answering a client on the other
// host. Without CAP_NET_ADMIN the namespace tests are skipped.
//
// DDS domains 70..77 (inside the namespaces they only need to differ from
// each other; the checks of the flags use 77 on the host's loopback, and a
// refused process never makes a participant). One test narrows a
// namespace's ephemeral ports so that Cyclone's transmit socket lands on
// another domain's port.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "support/processes.hpp"

namespace {

namespace fs = std::filesystem;
using mpcg::process::ChildProcess;
using mpcg::test::bin;
using mpcg::test::file_text;
using mpcg::test::scratch;
using namespace std::chrono_literals;

constexpr const char* kAddressA = "10.77.0.1";
constexpr const char* kAddressB = "10.77.0.2";
constexpr const char* kNobody = "10.77.0.9";  // on the link, but no host has it

int shell(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str());
}

/// `argv` run inside network namespace `ns`.
std::vector<std::string> in_namespace(const std::string& ns, const std::vector<std::string>& argv) {
  std::vector<std::string> out = {"/usr/sbin/ip", "netns", "exec", ns};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

/// Namespaces A and B, their veth ends (named after this process, so that
/// two runs never meet) addressed and up; removed again by the destructor.
class TwoHosts {
 public:
  TwoHosts() {
    const std::string id = std::to_string(::getpid());
    a_ = "mpcg-net-a-" + id;
    b_ = "mpcg-net-b-" + id;
    veth_a = "mpna" + id;
    veth_b = "mpnb" + id;
    const std::vector<std::string> steps = {
        "ip netns add " + a_,
        "ip netns add " + b_,
        "ip link add " + veth_a + " type veth peer name " + veth_b,
        "ip link set " + veth_a + " netns " + a_,
        "ip link set " + veth_b + " netns " + b_,
        "ip -n " + a_ + " addr add " + kAddressA + "/24 dev " + veth_a,
        "ip -n " + b_ + " addr add " + kAddressB + "/24 dev " + veth_b,
        "ip -n " + a_ + " link set " + veth_a + " up",
        "ip -n " + b_ + " link set " + veth_b + " up",
        "ip -n " + a_ + " link set lo up",
        "ip -n " + b_ + " link set lo up",
    };
    for (const std::string& step : steps) {
      if (shell(step) != 0) {
        failed_step = step;
        return;
      }
    }
  }
  ~TwoHosts() {
    shell("ip link del " + veth_a);  // only if it never moved into a namespace
    shell("ip netns del " + a_);
    shell("ip netns del " + b_);
  }

  /// `argv` run inside namespace A or B.
  std::vector<std::string> in_a(const std::vector<std::string>& argv) const {
    return in_namespace(a_, argv);
  }
  std::vector<std::string> in_b(const std::vector<std::string>& argv) const {
    return in_namespace(b_, argv);
  }

  std::string veth_a, veth_b;
  std::optional<std::string> failed_step;

 private:
  std::string a_, b_;
};

#define MAKE_TWO_HOSTS_OR_SKIP(hosts)                                                     \
  TwoHosts hosts;                                                                         \
  if (hosts.failed_step) {                                                                \
    GTEST_SKIP() << "cannot make network namespaces (needs CAP_NET_ADMIN and iproute2): " \
                 << *hosts.failed_step << " failed";                                      \
  }

std::vector<std::string> peer(const std::string& role, const std::string& vendor, int domain,
                              const std::string& interface, const std::string& peers,
                              double seconds) {
  std::vector<std::string> argv = {MPCG_NET_PEER, role,
                                   "--dds",       vendor,
                                   "--domain",    std::to_string(domain),
                                   "--seconds",   std::to_string(seconds)};
  if (!interface.empty()) argv.insert(argv.end(), {"--interface", interface});
  if (!peers.empty()) argv.insert(argv.end(), {"--peers", peers});
  return argv;
}

struct Exchange {
  int ask_status = -1;
  std::string ask_log;
  std::string echo_log;
};

/// An echo on host A and an ask on host B; the ask's status and both logs.
Exchange exchange(const TwoHosts& hosts, const fs::path& dir, const std::string& echo_vendor,
                  const std::string& ask_vendor, int domain, const std::string& peers_of_a,
                  const std::string& peers_of_b, double ask_seconds, bool with_interface = true) {
  // A by interface name, B by address: both forms of --interface.
  const std::string interface_a = with_interface ? hosts.veth_a : "";
  const std::string interface_b = with_interface ? kAddressB : "";
  ChildProcess echo("echo",
                    hosts.in_a(peer("echo", echo_vendor, domain, interface_a, peers_of_a, 30)),
                    (dir / "echo.log").string());
  ChildProcess ask(
      "ask", hosts.in_b(peer("ask", ask_vendor, domain, interface_b, peers_of_b, ask_seconds)),
      (dir / "ask.log").string());
  Exchange result;
  const std::optional<int> status = ask.wait_for(std::chrono::seconds(30));
  result.ask_status = status ? *status : -1;
  echo.stop();
  result.ask_log = file_text(dir / "ask.log");
  result.echo_log = file_text(dir / "echo.log");
  return result;
}

struct VendorPair {
  const char* echo;
  const char* ask;
  int domain;
};

void PrintTo(const VendorPair& pair, std::ostream* out) {
  *out << pair.echo << " -> " << pair.ask << " on domain " << pair.domain;
}

std::string pair_name(const ::testing::TestParamInfo<VendorPair>& pair) {
  return std::string(pair.param.echo) + "_" + pair.param.ask;
}

class NetworkPair : public ::testing::TestWithParam<VendorPair> {};

// Unicast discovery across the link: each side lists the other; the
// reference that comes back answers one of the ask's own NavStates.
TEST_P(NetworkPair, FindEachOtherAcrossHostsWithInterfaceAndPeers) {
  MAKE_TWO_HOSTS_OR_SKIP(hosts);
  const VendorPair pair = GetParam();
  const fs::path dir = scratch(std::string("net-") + pair.echo + "-" + pair.ask);
  const Exchange result =
      exchange(hosts, dir, pair.echo, pair.ask, pair.domain, kAddressB, kAddressA, 20.0);
  EXPECT_EQ(result.ask_status, 0) << result.ask_log << result.echo_log;
  EXPECT_NE(result.ask_log.find("reference seq="), std::string::npos) << result.ask_log;
  EXPECT_NE(result.ask_log.find("mission=7"), std::string::npos) << result.ask_log;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, NetworkPair,
                         ::testing::Values(VendorPair{"cyclone", "cyclone", 70},
                                           VendorPair{"fastdds", "fastdds", 71},
                                           VendorPair{"cyclone", "fastdds", 72},
                                           VendorPair{"fastdds", "cyclone", 73}),
                         pair_name);

// --peers without --interface: the vendor picks the interface (here the
// namespace's only one besides loopback), discovery is still unicast.
TEST(Network, PeersAloneSufficeAcrossVendors) {
  MAKE_TWO_HOSTS_OR_SKIP(hosts);
  const fs::path dir = scratch("net-peers-alone");
  for (const auto& [echo, ask] :
       {std::pair{"cyclone", "fastdds"}, std::pair{"fastdds", "cyclone"}}) {
    const Exchange result = exchange(hosts, dir, echo, ask, 72, kAddressB, kAddressA, 20.0, false);
    EXPECT_EQ(result.ask_status, 0) << echo << " -> " << ask << ": " << result.ask_log;
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// Peers that name nobody: no multicast to fall back on, so the two never
// meet, though they share the link, the domain and the topics. The same two
// without --peers (multicast discovery on the interface) do meet: it is the
// peer list that kept them apart.
class WrongPeers : public ::testing::TestWithParam<VendorPair> {};

TEST_P(WrongPeers, DoNotMatchWhereMulticastWould) {
  MAKE_TWO_HOSTS_OR_SKIP(hosts);
  const VendorPair pair = GetParam();
  const fs::path dir = scratch(std::string("net-wrong-") + pair.echo);
  const Exchange wrong =
      exchange(hosts, dir, pair.echo, pair.ask, pair.domain, kNobody, kNobody, 5.0);
  EXPECT_EQ(wrong.ask_status, 3) << wrong.ask_log << wrong.echo_log;
  EXPECT_NE(wrong.ask_log.find("no reference"), std::string::npos) << wrong.ask_log;
  EXPECT_NE(wrong.echo_log.find("answered 0"), std::string::npos) << wrong.echo_log;
  const Exchange multicast = exchange(hosts, dir, pair.echo, pair.ask, pair.domain, "", "", 20.0);
  EXPECT_EQ(multicast.ask_status, 0) << multicast.ask_log << multicast.echo_log;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, WrongPeers,
                         ::testing::Values(VendorPair{"cyclone", "cyclone", 74},
                                           VendorPair{"fastdds", "fastdds", 75}),
                         pair_name);

// Two processes on one host (B's vehicle stack) whose peer list names only
// the other host still find each other: each also announces to its own
// interface's address.
TEST(Network, ProcessesOnOneHostFindEachOtherThroughTheirInterface) {
  MAKE_TWO_HOSTS_OR_SKIP(hosts);
  const fs::path dir = scratch("net-same-host");
  for (const char* vendor : {"cyclone", "fastdds"}) {
    ChildProcess echo("echo", hosts.in_b(peer("echo", vendor, 76, kAddressB, kAddressA, 30)),
                      (dir / "echo.log").string());
    ChildProcess ask("ask", hosts.in_b(peer("ask", vendor, 76, hosts.veth_b, kAddressA, 20)),
                     (dir / "ask.log").string());
    EXPECT_EQ(ask.wait_for(std::chrono::seconds(30)).value_or(-1), 0)
        << vendor << ": " << file_text(dir / "ask.log");
    echo.stop();
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// The real process: guidance_server on host A (Cyclone), a Fast DDS client
// with its Mission and NavState on host B; the MPC's reference comes back.
TEST(Network, GuidanceServerAnswersAClientOnAnotherHost) {
  MAKE_TWO_HOSTS_OR_SKIP(hosts);
  const fs::path dir = scratch("net-guidance");
  ChildProcess server("guidance_server",
                      hosts.in_a({bin("guidance_server"), "--dds", "cyclone", "--domain", "76",
                                  "--interface", hosts.veth_a, "--peers", kAddressB}),
                      (dir / "guidance.log").string());
  std::vector<std::string> ask = peer("ask", "fastdds", 76, kAddressB, kAddressA, 25.0);
  ask.push_back("--mission");
  ChildProcess client("ask", hosts.in_b(ask), (dir / "ask.log").string());
  const std::optional<int> status = client.wait_for(std::chrono::seconds(35));
  const std::string log = file_text(dir / "ask.log");
  EXPECT_EQ(status.value_or(-1), 0) << log << file_text(dir / "guidance.log");
  EXPECT_NE(log.find("mission=1"), std::string::npos) << log;
  EXPECT_TRUE(server.running()) << file_text(dir / "guidance.log");
  EXPECT_EQ(server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

struct Refusal {
  int status;
  std::string log;
};

Refusal run_refused(const std::string& name, const std::vector<std::string>& argv,
                    const fs::path& dir) {
  const fs::path log = dir / (name + ".log");
  const int status = mpcg::test::run(name, argv, log, std::chrono::seconds(30));
  return {status, file_text(log)};
}

// ------------------------------------------------ one host, two domains

/// One namespace with only its loopback up, for the tests that narrow its
/// ephemeral port range; removed again by the destructor.
class OneHost {
 public:
  OneHost() : name_("mpcg-net-l-" + std::to_string(::getpid())) {
    for (const std::string& step :
         {"ip netns add " + name_, "ip -n " + name_ + " link set lo up"}) {
      if (shell(step) != 0) {
        failed_step = step;
        return;
      }
    }
  }
  ~OneHost() { shell("ip netns del " + name_); }

  std::vector<std::string> in(const std::vector<std::string>& argv) const {
    return in_namespace(name_, argv);
  }
  /// The ports the kernel picks from for sockets bound to port 0.
  bool set_ephemeral_ports(int low, int high) const {
    return shell("ip netns exec " + name_ + " sysctl -qw net.ipv4.ip_local_port_range='" +
                 std::to_string(low) + " " + std::to_string(high) + "'") == 0;
  }
  bool udp_port_bound(int port) const {
    const std::string command =
        "ip netns exec " + name_ + " ss -Huan 'sport = :" + std::to_string(port) + "' | grep -q .";
    return std::system(command.c_str()) == 0;
  }

  std::optional<std::string> failed_step;

 private:
  std::string name_;
};

// Cyclone 0.10 binds its transmit socket to an ephemeral port and reads it,
// and it takes a participant announcement without a domain id, as Fast DDS
// 2.9 sends them, as one of its own domain. A Cyclone participant whose
// transmit port is another domain's discovery port was therefore joined by
// that domain's Fast DDS participants (they probe it). mpcg makes such a
// domain again on other ports. Here the namespace's ephemeral ports are
// 25409 (no domain's) and 25410, the discovery port of participant 0 on
// domain 72; the Cyclone echo is on domain 71.
TEST(Network, ACycloneSocketOnAnotherDomainsPortIsMovedAndThatDomainStaysOut) {
  OneHost host;
  if (host.failed_step) GTEST_SKIP() << "cannot make a network namespace: " << *host.failed_step;
  const fs::path dir = scratch("net-port-collision");
  constexpr int kFree = 25409, kDomain72Discovery = 25410;
  const std::string moved =
      "UDP port 25410, the unicast discovery port of participant 0 on domain 72";

  // With no other port to move to, the echo refuses to run, naming the port.
  ASSERT_TRUE(host.set_ephemeral_ports(kDomain72Discovery, kDomain72Discovery));
  Refusal r = run_refused("cornered", host.in(peer("echo", "cyclone", 71, "", "", 5)), dir);
  EXPECT_NE(r.status, 0) << r.log;
  EXPECT_NE(r.log.find(moved), std::string::npos) << r.log;

  // With one: the kernel picks either; start the echo until it had picked
  // 25410 once (an even chance each time) and moved to 25409.
  ASSERT_TRUE(host.set_ephemeral_ports(kFree, kDomain72Discovery));
  std::optional<ChildProcess> echo;
  bool was_moved = false;
  for (int start = 0; start < 16 && !was_moved; ++start) {
    if (echo) echo->stop();
    fs::remove(dir / "echo.log");
    echo.emplace("echo", host.in(peer("echo", "cyclone", 71, "", "", 60)),
                 (dir / "echo.log").string());
    const auto until = std::chrono::steady_clock::now() + 15s;
    while (!host.udp_port_bound(kFree) && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(100ms);
    }
    ASSERT_TRUE(host.udp_port_bound(kFree)) << file_text(dir / "echo.log");
    ASSERT_TRUE(echo->running()) << file_text(dir / "echo.log");
    was_moved = file_text(dir / "echo.log").find(moved) != std::string::npos;
  }
  ASSERT_TRUE(was_moved) << "16 starts, never on port 25410";
  ASSERT_TRUE(host.set_ephemeral_ports(32768, 60999));  // for the Fast DDS participants

  // Domain 72 probes 25410 and finds nobody; domain 71 is answered.
  r = run_refused("ask-72", host.in(peer("ask", "fastdds", 72, "", "", 8)), dir);
  EXPECT_EQ(r.status, 3) << r.log << file_text(dir / "echo.log");
  EXPECT_NE(r.log.find("no reference"), std::string::npos) << r.log;
  r = run_refused("ask-71", host.in(peer("ask", "fastdds", 71, "", "", 15)), dir);
  EXPECT_EQ(r.status, 0) << r.log << file_text(dir / "echo.log");
  EXPECT_EQ(echo->stop(), 0) << file_text(dir / "echo.log");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// ------------------------------------------- refused before any participant

TEST(NetworkFlags, AnUnknownInterfaceOrABadPeerExitsTwoNamingTheFlag) {
  const fs::path dir = scratch("net-flags");
  const std::string server = bin("guidance_server");
  Refusal r = run_refused("interface", {server, "--domain", "77", "--interface", "nosuch0"}, dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("interface: no interface named or addressed 'nosuch0'"), std::string::npos)
      << r.log;
  EXPECT_NE(r.log.find("lo 127.0.0.1"), std::string::npos) << r.log;  // what there is
  r = run_refused("address", {server, "--domain", "77", "--interface", "192.0.2.77"}, dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("interface: "), std::string::npos) << r.log;
  r = run_refused("peers", {server, "--domain", "77", "--peers", "127.0.0.1,10.1.2.999"}, dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("peers: peer '10.1.2.999' is not an IPv4 address"), std::string::npos)
      << r.log;
  r = run_refused("empty", {server, "--domain", "77", "--peers", "127.0.0.1,,"}, dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("peers: expected HOST[,HOST...]"), std::string::npos) << r.log;
  r = run_refused("multicast", {server, "--domain", "77", "--peers", "239.255.0.1"}, dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("not a unicast"), std::string::npos) << r.log;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// The variables are checked like the flags, named as themselves, and give
// way to the flag; --help never looks at them.
TEST(NetworkFlags, TheVariablesAreCheckedLikeTheFlags) {
  const fs::path dir = scratch("net-env");
  const std::string server = bin("guidance_server");
  ::setenv("MPCG_DDS_INTERFACE", "nosuch0", 1);
  Refusal r = run_refused("env", {server, "--domain", "77"}, dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("MPCG_DDS_INTERFACE: no interface"), std::string::npos) << r.log;
  r = run_refused("help", {server, "--help"}, dir);
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_NE(r.log.find("--interface"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("--peers"), std::string::npos) << r.log;
  ::unsetenv("MPCG_DDS_INTERFACE");
  ::setenv("MPCG_DDS_PEERS", "1.2.3", 1);
  r = run_refused("env-peers", {server, "--domain", "77"}, dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("MPCG_DDS_PEERS: peer '1.2.3'"), std::string::npos) << r.log;
  // The flag overrides the variable: a run that gets past the check (and is
  // then stopped) on loopback.
  ChildProcess good("good", {server, "--domain", "77", "--interface", "lo", "--peers", "127.0.0.1"},
                    (dir / "good.log").string());
  EXPECT_FALSE(good.wait_for(1500ms).has_value()) << file_text(dir / "good.log");
  EXPECT_EQ(good.stop(), 0);
  ::unsetenv("MPCG_DDS_PEERS");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// launch refuses them before it starts any of its five processes.
TEST(NetworkFlags, LaunchRefusesABadInterfaceBeforeAnyChild) {
  const fs::path dir = scratch("net-launch");
  const fs::path out = dir / "run";
  Refusal r = run_refused(
      "launch",
      {bin("mpcg"), "launch", "--domain", "77", "--interface", "nosuch0", "--out", out.string()},
      dir);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("interface: no interface"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(out / "guidance_server.log"));
  EXPECT_FALSE(fs::exists(out / "mission.log"));
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
