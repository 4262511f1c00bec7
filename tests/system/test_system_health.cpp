// Health of a running system as an operator sees it (issue 16): QoS
// mismatches logged, counted and shown instead of failing silently, and
// `mpcg monitor` telling a dead guidance from a live one (ages, stale,
// lost, n/a before data). Each case runs on Cyclone and on Fast DDS.
// Fixed domains 8-9, 228-229, 225-226 and 102 (the ROS 2 monitor), one per
// case: outside the rest of tests/dds,
// the other fixed system domains and the hashed bases of test_system
// (10..89), docs/dds.md.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "mpcg/process/process_options.hpp"
#include "plain_nav_writer.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;

struct VendorCase {
  const char* name;  // "cyclone" | "fastdds"
  dds::Vendor vendor;
  int domain_offset;  // 0 or 1: each case its own domain
};

void PrintTo(const VendorCase& value, std::ostream* out) {
  *out << value.name;
}

class Health : public ::testing::TestWithParam<VendorCase> {
 protected:
  int domain(int base) const { return base + GetParam().domain_offset; }
  std::vector<std::string> args(std::vector<std::string> argv, int domain) const {
    argv.insert(argv.end(), {"--dds", GetParam().name, "--domain", std::to_string(domain)});
    return argv;
  }
};

/// The JSON lines of a monitor's log (its stderr log lines start with '[').
std::vector<nlohmann::json> json_lines(const fs::path& log) {
  std::vector<nlohmann::json> out;
  std::stringstream text(file_text(log));
  for (std::string line; std::getline(text, line);) {
    if (line.empty() || line[0] != '{') continue;
    try {
      out.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception&) {
      // A line still being written.
    }
  }
  return out;
}

bool poll(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(50ms);
  }
  return done();
}

std::unique_ptr<PlainNavWriter> plain_writer(dds::Vendor vendor, int domain) {
  if (vendor == dds::Vendor::kCyclone) return std::make_unique<PlainCycloneNavWriter>(domain);
  return std::make_unique<PlainFastDdsNavWriter>(domain);
}

// A best-effort NavState writer of a plain participant beside guidance_server
// (reliable reader): the server logs the mismatch naming topic and policy and
// counts it in its Status.
TEST_P(Health, BestEffortNavStateIsLoggedAndCounted) {
  const int d = domain(8);
  const fs::path dir = scratch(std::string("health-best-effort-") + GetParam().name);
  ChildProcess server("guidance", args({bin("guidance_server")}, d),
                      (dir / "guidance.log").string());
  auto observer = dds::make_participant(GetParam().vendor, d);
  auto statuses = observer->create_reader<msg::Status>();
  auto writer = plain_writer(GetParam().vendor, d);

  std::optional<msg::Status> counted;
  std::uint64_t seq = 0;
  ASSERT_TRUE(poll(
      [&] {
        writer->write("asv-be", ++seq);
        for (const msg::Status& s : statuses.take()) {
          if (s.process == "guidance_server" && s.vehicle_id.empty() && s.incompatible_qos > 0) {
            counted = s;
          }
        }
        return counted.has_value();
      },
      20s))
      << file_text(dir / "guidance.log");
  EXPECT_EQ(counted->incompatible_qos, 1u);  // one writer, one mismatch
  EXPECT_EQ(counted->incompatible_qos_last, "mpcg/nav_state reliability");
  EXPECT_GE(writer->incompatible_readers(), 1u);  // the plain side sees it too
  const std::string log = file_text(dir / "guidance.log");
  EXPECT_NE(log.find("incompatible QoS on mpcg/nav_state"), std::string::npos) << log;
  EXPECT_NE(log.find("policy reliability"), std::string::npos) << log;
  EXPECT_TRUE(server.running()) << log;
  EXPECT_EQ(server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// `mpcg monitor` without --lockstep beside a lock-step guidance_server: its
// reference reader requests a wall-clock deadline the lock-step writer does
// not offer. It says so (policy deadline, with the hint), shows the
// server's Status count of the same mismatch, and exits 3.
TEST_P(Health, MonitorBesideLockstepSystemReportsTheMismatch) {
  const int d = domain(228);
  const fs::path dir = scratch(std::string("health-lockstep-") + GetParam().name);
  ChildProcess server("guidance", args({bin("guidance_server"), "--lockstep"}, d),
                      (dir / "guidance.log").string());
  ChildProcess json("monitor-json", args({bin("mpcg"), "monitor", "--json", "--duration", "5"}, d),
                    (dir / "monitor-json.log").string());
  ChildProcess text("monitor-text", args({bin("mpcg"), "monitor", "--duration", "5"}, d),
                    (dir / "monitor-text.log").string());
  EXPECT_EQ(json.wait_for(20s), std::optional<int>(3)) << file_text(dir / "monitor-json.log");
  EXPECT_EQ(text.wait_for(20s), std::optional<int>(3)) << file_text(dir / "monitor-text.log");

  std::size_t deadline_events = 0, server_lines = 0;
  int last_count = 0;
  for (const nlohmann::json& l : json_lines(dir / "monitor-json.log")) {
    SCOPED_TRACE(l.dump());
    if (l.value("process", "") == "guidance_server") {
      // The server's side of it: its reference writer refused the monitor.
      EXPECT_GE(l.at("incompatible_qos").get<int>(), 1);
      EXPECT_EQ(l.at("incompatible_qos_last"), "mpcg/yaw_rate_reference deadline");
      ++server_lines;
    }
    if (l.value("event", "") != "incompatible_qos") continue;
    // The YawRateReference reader (Status keeps its 3 s deadline in
    // lock-step; nobody writes NavState here).
    EXPECT_EQ(l.at("topic"), "mpcg/yaw_rate_reference");
    EXPECT_EQ(l.at("policy"), "deadline");
    EXPECT_NE(l.at("hint").get<std::string>().find("--lockstep"), std::string::npos);
    // Each line is a new mismatch in the vendor's count, never one printed
    // twice.
    const int count = l.at("count").get<int>();
    EXPECT_GT(count, last_count);
    last_count = count;
    ++deadline_events;
  }
  // One writer, one mismatch; Fast DDS 2.9 counts it twice about once in
  // 30 runs (docs/dds.md, "Fast DDS counts one mismatch twice"), and then
  // the second line says count 2. No other domain can reach this one: its
  // ports lie above the kernel's ephemeral range.
  if (GetParam().vendor == dds::Vendor::kFastDds) {
    EXPECT_TRUE(deadline_events == 1u || deadline_events == 2u)
        << file_text(dir / "monitor-json.log");
  } else {
    EXPECT_EQ(deadline_events, 1u) << file_text(dir / "monitor-json.log");
  }
  EXPECT_GE(server_lines, 1u) << file_text(dir / "monitor-json.log");
  const std::string out = file_text(dir / "monitor-text.log");
  EXPECT_NE(out.find("incompatible QoS on mpcg/yaw_rate_reference"), std::string::npos) << out;
  EXPECT_NE(out.find("policy deadline"), std::string::npos) << out;
  EXPECT_NE(out.find("run with --lockstep"), std::string::npos) << out;
  EXPECT_EQ(server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

/// NavState at Ts on the wall clock, as a vehicle would publish it, until
/// destroyed.
class NavFeeder {
 public:
  NavFeeder(dds::Participant& participant, std::string vehicle)
      : writer_(participant.create_writer<msg::NavState>()), vehicle_(std::move(vehicle)) {
    thread_ = std::thread([this] { loop(); });
  }
  ~NavFeeder() {
    stop_ = true;
    thread_.join();
  }

 private:
  void loop() {
    std::uint64_t seq = 0;
    auto next = std::chrono::steady_clock::now();
    while (!stop_) {
      msg::NavState nav;
      nav.vehicle_id = vehicle_;
      nav.seq = ++seq;
      nav.stamp = process::wall_time();
      nav.x = 0.0625 * static_cast<double>(seq);  // 0.5 m/s along the line
      nav.u = 0.5;
      writer_.write(nav);
      next += 125ms;
      std::this_thread::sleep_until(next);
    }
  }
  dds::Writer<msg::NavState> writer_;
  std::string vehicle_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// The monitor's lines of `vehicle` from line `from` on.
std::vector<nlohmann::json> vehicle_lines(const fs::path& log, const std::string& vehicle,
                                          std::size_t from = 0) {
  std::vector<nlohmann::json> out;
  const std::vector<nlohmann::json> all = json_lines(log);
  for (std::size_t i = from; i < all.size(); ++i) {
    if (all[i].value("vehicle", "") == vehicle) out.push_back(all[i]);
  }
  return out;
}

// Before any reference and Status the monitor shows n/a (null), not 0; with
// guidance_server up, ok with small ages; with it killed (SIGKILL), stale
// within 3.5 s and lost within 8 s, the reference's age growing, while the
// NavState stays fresh.
TEST_P(Health, MonitorShowsNaThenOkThenStaleThenLost) {
  const int d = domain(225);
  const std::string vehicle = "asv-h";
  const fs::path dir = scratch(std::string("health-stale-") + GetParam().name);
  const fs::path log = dir / "monitor.log";
  ChildProcess monitor("monitor", args({bin("mpcg"), "monitor", "--json", "--duration", "60"}, d),
                       log.string());
  auto participant = dds::make_participant(GetParam().vendor, d);
  auto missions = participant->create_writer<msg::Mission>();
  NavFeeder feeder(*participant, vehicle);

  // No guidance yet: the vehicle's line has n/a for everything guidance says.
  ASSERT_TRUE(poll([&] { return vehicle_lines(log, vehicle).size() >= 2; }, 15s)) << file_text(log);
  for (const nlohmann::json& l : vehicle_lines(log, vehicle)) {
    SCOPED_TRACE(l.dump());
    EXPECT_TRUE(l.at("deadline_misses").is_null());
    EXPECT_TRUE(l.at("incompatible_qos").is_null());
    EXPECT_TRUE(l.at("age_status").is_null());
    EXPECT_TRUE(l.at("age_reference").is_null());
    EXPECT_TRUE(l.at("r_ref").is_null());
    EXPECT_LT(l.at("age_nav").get<double>(), 1.0);
  }
  EXPECT_EQ(vehicle_lines(log, vehicle).back().at("state"), "stale");  // no reference for > 1 s

  ChildProcess server("guidance", args({bin("guidance_server")}, d),
                      (dir / "guidance.log").string());
  missions.write(test::line_mission(vehicle, {{0, 0}, {500, 0}}));
  ASSERT_TRUE(poll(
      [&] {
        const auto lines = vehicle_lines(log, vehicle);
        return !lines.empty() && lines.back().at("state") == "ok" &&
               !lines.back().at("deadline_misses").is_null();
      },
      20s))
      << file_text(log) << file_text(dir / "guidance.log");
  const nlohmann::json fresh = vehicle_lines(log, vehicle).back();
  EXPECT_LT(fresh.at("age_reference").get<double>(), 1.0);
  EXPECT_LT(fresh.at("age_status").get<double>(), 3.0);
  EXPECT_EQ(fresh.at("incompatible_qos"), 0);

  const std::size_t before = json_lines(log).size();
  const auto killed = std::chrono::steady_clock::now();
  server.kill_now();
  const auto seconds_since_kill = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  };
  std::optional<double> stale_after, lost_after;
  ASSERT_TRUE(poll(
      [&] {
        for (const nlohmann::json& l : vehicle_lines(log, vehicle, before)) {
          if (!stale_after && l.at("state") == "stale") stale_after = seconds_since_kill();
          if (!lost_after && l.at("state") == "lost") lost_after = seconds_since_kill();
        }
        return lost_after.has_value();
      },
      15s))
      << file_text(log);
  ASSERT_TRUE(stale_after.has_value()) << file_text(log);
  std::cout << "[ measured ] " << GetParam().name << ": stale shown " << *stale_after
            << " s after the kill, lost " << *lost_after << " s\n";
  EXPECT_LE(*stale_after, 3.5);
  EXPECT_LE(*lost_after, 8.0);
  EXPECT_GE(*lost_after, 4.5);  // not before its bound (5 s after the last reference)

  // After the kill: the reference ages, the NavState does not, and the
  // reference is not repeated as fresh.
  double last_age = 0.0;
  for (const nlohmann::json& l : vehicle_lines(log, vehicle, before)) {
    SCOPED_TRACE(l.dump());
    if (l.at("state") == "ok") continue;  // printed before the kill showed
    const double age = l.at("age_reference").get<double>();
    EXPECT_GT(age, last_age);
    EXPECT_GT(age, 1.0);
    last_age = age;
    EXPECT_LT(l.at("age_nav").get<double>(), 1.0);
  }
  EXPECT_GT(last_age, 5.0);
  EXPECT_EQ(monitor.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// `mpcg monitor --ros2` beside a real-time `mpcg launch --ros2`: the
// vehicle's /diagnostics entry is ok while the guidance runs; once the
// launch has ended (its guidance_server gone), stale within 4.5 s and lost
// within 7 s (its bounds, 3 s and 5 s, plus the 1 s between lines), the
// entry's age growing. Domain 102 (fixed, docs/dds.md).
TEST(Ros2Health, MonitorShowsOkThenStaleThenLostWhenTheGuidanceEnds) {
  const int d = 102;
  const fs::path dir = scratch("health-ros2");
  const fs::path log = dir / "monitor.log";
  // launch --ros2 keeps its processes on loopback this way; the monitor too.
  ::setenv("ROS_LOCALHOST_ONLY", "1", 1);
  ChildProcess monitor("monitor",
                       {bin("mpcg"), "monitor", "--ros2", "--json", "--duration", "60", "--dds",
                        "cyclone", "--domain", std::to_string(d)},
                       log.string());
  ChildProcess launch(
      "launch",
      {bin("mpcg"), "launch", "--ros2", "--dds", "cyclone", "--domain", std::to_string(d),
       "--duration", "8", "--out", (dir / "run").string(), "--timeout", "60"},
      (dir / "launch.out").string());
  ASSERT_TRUE(poll(
      [&] {
        const auto lines = vehicle_lines(log, "asv1");
        return !lines.empty() && lines.back().at("state") == "ok";
      },
      30s))
      << file_text(log) << file_text(dir / "launch.out");
  const std::optional<int> launched = launch.wait_for(60s);
  ASSERT_EQ(launched, std::optional<int>(0)) << file_text(dir / "launch.out");
  const auto ended = std::chrono::steady_clock::now();
  const std::size_t before = json_lines(log).size();
  const auto seconds_since_end = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - ended).count();
  };
  std::optional<double> stale_after, lost_after;
  ASSERT_TRUE(poll(
      [&] {
        for (const nlohmann::json& l : vehicle_lines(log, "asv1", before)) {
          if (!stale_after && l.at("state") == "stale") stale_after = seconds_since_end();
          if (!lost_after && l.at("state") == "lost") lost_after = seconds_since_end();
        }
        return lost_after.has_value();
      },
      15s))
      << file_text(log);
  ASSERT_TRUE(stale_after.has_value()) << file_text(log);
  std::cout << "[ measured ] ros2: stale shown " << *stale_after
            << " s after the launch ended, lost " << *lost_after << " s\n";
  EXPECT_LE(*stale_after, 4.5);
  EXPECT_LE(*lost_after, 7.0);
  double last_age = 0.0;
  for (const nlohmann::json& l : vehicle_lines(log, "asv1", before)) {
    SCOPED_TRACE(l.dump());
    if (l.at("state") == "ok") continue;
    const double age = l.at("age_diagnostics").get<double>();
    EXPECT_GT(age, last_age);
    last_age = age;
  }
  EXPECT_GT(last_age, 5.0);
  EXPECT_EQ(monitor.stop(), 0);
  ::unsetenv("ROS_LOCALHOST_ONLY");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, Health,
                         ::testing::Values(VendorCase{"cyclone", dds::Vendor::kCyclone, 0},
                                           VendorCase{"fastdds", dds::Vendor::kFastDds, 1}),
                         [](const ::testing::TestParamInfo<VendorCase>& p) {
                           return std::string(p.param.name);
                         });

}  // namespace
}  // namespace mpcg::system_test
