// A standby started late (docs/reliability.md, "Standby"): on an
// out-and-back mission (the way back on the outbound track) a server that
// knows nothing would take the nearest line, which ties to the outbound leg,
// and fly a loop. Started while the primary is on the way back, it starts
// from the primary's last reference (transient-local) instead; kill -9 of
// the primary then hands the vehicle over on the leg it is on. Domains 106
// (a Fast DDS standby) and 107 (a Cyclone one).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;

/// Runs `vendor`'s standby after the primary (Cyclone) has been on the way
/// back for 3 s, kills the primary, and checks the leg the standby flies.
void late_standby_keeps_the_leg(const std::string& vendor, int domain) {
  const fs::path dir = scratch("late-standby-" + vendor);
  const std::string config = (dir / "scenario.yaml").string();
  // 8 m out and the same 8 m back at 0.5 m/s: about 40 s with the turn.
  write_file(config, "duration: 120\nbeta0: 0\nwaypoints: [[0, 0], [8, 0], [0, 0]]\n");
  auto participant = dds::make_participant(dds::Vendor::kCyclone, domain);
  dds::QosProfile qos = participant->default_qos(dds::MessageType::kYawRateReference);
  qos.history_depth = 64;
  auto refs = participant->create_reader<msg::YawRateReference>(qos);

  std::vector<ChildProcess> children;
  auto start = [&](const std::string& name, const std::string& on_vendor,
                   std::vector<std::string> argv) {
    argv.insert(argv.end(), {"--dds", on_vendor, "--domain", std::to_string(domain)});
    children.emplace_back(name, std::move(argv), (dir / (name + ".log")).string());
    return children.size() - 1;
  };
  start("mission", "cyclone", {bin("mpcg"), "mission", "--config", config});
  const std::size_t primary =
      start("primary", "cyclone", {bin("guidance_server"), "--strength", "10"});
  start("controller", "cyclone", {bin("low_level_controller"), "--config", config});
  ASSERT_TRUE(refs.wait_for_writers(1, 20s)) << "the primary's reference writer";
  start("vehicle", "cyclone", {bin("vehicle_sim"), "--config", config, "--wait-readers", "2"});

  std::optional<std::uint64_t> back_since;  // the first seq of the way back
  std::uint64_t last = 0;
  bool complete = false;
  std::set<std::int32_t> legs_after_kill;
  double worst = 0.0;
  bool killed = false;
  auto collect = [&] {
    refs.wait_for_data(100ms);
    for (const auto& r : refs.take()) {
      last = std::max(last, r.seq);
      worst = std::max(worst, std::abs(r.r_ref));
      if (r.active_line == 1 && !back_since) back_since = r.seq;
      if (killed && !r.mission_complete) legs_after_kill.insert(r.active_line);
      complete = complete || r.mission_complete;
    }
  };
  const auto give_up = std::chrono::steady_clock::now() + 90s;
  while ((!back_since || last < *back_since + 24) && std::chrono::steady_clock::now() < give_up) {
    collect();
  }
  ASSERT_TRUE(back_since && last >= *back_since + 24) << file_text(dir / "primary.log");

  start("standby", vendor, {bin("guidance_server"), "--strength", "5"});
  // Mostly the standby's nearest line is the outbound leg (the two legs are
  // one line), and it takes the primary's. Near the turn its own follower
  // may already have passed the end of the outbound leg, and then there is
  // nothing to take. Either way the kill below shows which leg it flies.
  const std::string taken = "resumes on segment 1 (another server's reference";
  const auto standby_started = std::chrono::steady_clock::now();
  while (file_text(dir / "standby.log").find(taken) == std::string::npos &&
         std::chrono::steady_clock::now() < standby_started + 5s) {
    collect();
  }
  const bool took = file_text(dir / "standby.log").find(taken) != std::string::npos;
  // Two more seconds of both, then the primary goes.
  for (const auto both = std::chrono::steady_clock::now() + 2s;
       std::chrono::steady_clock::now() < both;) {
    collect();
  }
  ASSERT_FALSE(complete) << "the mission ended before the handover";
  const std::uint64_t killed_at = last;
  children[primary].kill_now();
  killed = true;
  while (!complete && std::chrono::steady_clock::now() < give_up) collect();
  std::printf(
      "[ measured ] %s standby (%s): way back from seq %llu, primary killed at %llu, complete "
      "at %llu\n",
      vendor.c_str(), took ? "took the primary's leg" : "on the way back by itself",
      static_cast<unsigned long long>(*back_since), static_cast<unsigned long long>(killed_at),
      static_cast<unsigned long long>(last));
  EXPECT_TRUE(complete) << "the standby completed the mission\n" << file_text(dir / "standby.log");
  // A standby on the nearest line would answer on the outbound leg (0) and
  // turn the vehicle round again.
  EXPECT_EQ(legs_after_kill, std::set<std::int32_t>{1}) << "the standby flew the way back only";
  EXPECT_LE(worst, kRmax * (1 + 1e-12));
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(LateStandby, AFastDdsStandbyStartedOnTheWayBackKeepsTheLeg) {
  late_standby_keeps_the_leg("fastdds", 106);
}

TEST(LateStandby, ACycloneStandbyStartedOnTheWayBackKeepsTheLeg) {
  late_standby_keeps_the_leg("cyclone", 107);
}

}  // namespace
}  // namespace mpcg::system_test
