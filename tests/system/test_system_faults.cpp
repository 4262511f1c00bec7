// Faults and a fleet: guidance_server killed and restarted mid-mission,
// malformed messages, two vehicles on one server, the C example. Domains base + 5..8.
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;

TEST(GuidanceRestart, MissionResumesAndTheControllerHeldSafely) {
  const int domain = MPCG_TEST_DOMAIN_BASE + 5;
  const fs::path dir = scratch("restart");
  const std::string config = (dir / "scenario.yaml").string();
  // The full sin(beta) model: the blackout leaves the vehicle downstream of
  // its line with beta near -pi/2, where the linear model's d' = U beta is far
  // off and, with d_int winding up against the current, it never recovers
  // (docs/mpc.md, "Known limits"). This test is about the restart.
  write_file(
      config,
      "duration: 400\nbeta0: 0\nmodel: sin\nwaypoints: [[0, 0], [20, 0], [20, 5], [0, 5]]\n");
  dds::ParticipantOptions lockstep;
  lockstep.timing.deadline_periods = 0.0;  // lock-step writers offer no deadline
  auto participant = dds::make_participant(dds::Vendor::kCyclone, domain, lockstep);
  auto refs = participant->create_reader<msg::YawRateReference>();

  std::vector<ChildProcess> children;
  auto start = [&](const std::string& name, std::vector<std::string> argv) {
    children.emplace_back(name, with_dds(std::move(argv), domain),
                          (dir / (name + ".log")).string());
  };
  start("mission", {bin("mpcg"), "mission", "--config", config});
  start("guidance", {bin("guidance_server"), "--lockstep"});
  start("controller", {bin("low_level_controller"), "--lockstep", "--config", config,
                       "--reference-timeout", "0.05"});
  start("recorder", {bin("mpcg"), "record", "--lockstep", "--config", config, "--out", dir.string(),
                     "--until-complete", "--duration", "400", "--timeout", "200"});
  start("vehicle", {bin("vehicle_sim"), "--lockstep", "--config", config, "--wait-readers", "3"});

  // Kill the server once the vehicle is on its second line.
  double worst_ref = 0.0;
  bool on_second_line = false;
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (!on_second_line && std::chrono::steady_clock::now() < deadline) {
    refs.wait_for_data(100ms);
    for (const auto& r : refs.take()) {
      worst_ref = std::max(worst_ref, std::abs(r.r_ref));
      on_second_line = on_second_line || r.active_line >= 1;
    }
  }
  ASSERT_TRUE(on_second_line) << file_text(dir / "guidance.log");
  children[1].kill_now();
  std::this_thread::sleep_for(1500ms);  // the controller holds, the vehicle goes on
  start("guidance2", {bin("guidance_server"), "--lockstep"});
  std::optional<int> recorded;
  while (!recorded && std::chrono::steady_clock::now() < deadline + 60s) {
    recorded = children[3].wait_for(100ms);  // the recorder
    for (const auto& r : refs.take()) worst_ref = std::max(worst_ref, std::abs(r.r_ref));
  }
  ASSERT_TRUE(recorded.has_value()) << "the recorder did not finish";
  ASSERT_EQ(*recorded, 0) << file_text(dir / "recorder.log");
  EXPECT_LE(worst_ref, kRmax * (1 + 1e-12));

  const std::vector<Row> log = read_log(dir / "log.csv");
  // The server's death is the longest run of held rows (28 seen). On a
  // loaded machine a reference now and then misses the controller's 50 ms
  // and one row holds, also on line 0 (rows at 12.125 and 14.25 s seen at
  // load 10), so the line of the first answer after the first hold said
  // nothing about the restart.
  std::size_t holds = 0, after_holds = 0, run = 0, longest_run = 0;
  int line_when_resumed = -1;
  for (const Row& row : log) {
    EXPECT_LE(std::abs(number(row, "r_ref")), kRmax * (1 + 1e-12));
    if (row.at("reference_source") == "safe_hold") {
      ++holds;
      ++run;
      EXPECT_EQ(number(row, "r_ref"), 0.0);  // a kinematic hold: no yaw rate
    } else if (holds > 0 && row.at("solver_status") == "solved") {
      ++after_holds;
      if (run > longest_run) {
        longest_run = run;
        line_when_resumed = std::stoi(row.at("line"));
      }
      run = 0;
    }
  }
  // 1.5 s and more without a server, a held row per 50 ms timeout: about 30.
  EXPECT_GE(longest_run, 8u);
  EXPECT_GT(holds, 0u);
  EXPECT_GT(after_holds, 10u);
  EXPECT_TRUE(read_json(dir / "summary.json")["mission_complete"].get<bool>());
  EXPECT_GE(line_when_resumed, 1);  // not back to line 0: resumed where the vehicle was
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(MalformedMessages, AreRejectedCountedAndHarmless) {
  const int domain = MPCG_TEST_DOMAIN_BASE + 6;
  const fs::path dir = scratch("malformed");
  GuidanceServerClient client(domain, dir);
  auto& [server, participant, missions, configs, navs, refs, statuses] = client;

  const msg::Mission good = line_mission("good", {{0, 0}, {50, 0}});
  msg::Mission empty = good;
  empty.vehicle_id = "empty";
  empty.waypoints.clear();
  msg::Mission one_point = good;
  one_point.vehicle_id = "one-point";
  one_point.waypoints = {{3, 3}, {3, 3}};
  missions.write(good);
  missions.write(empty);
  missions.write(one_point);

  msg::NavState nav;
  nav.vehicle_id = "good";
  nav.u = 0.5;
  std::uint64_t good_refs = 0;
  std::optional<msg::Status> status;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (std::chrono::steady_clock::now() < deadline) {
    nav.stamp = msg::Time::from_seconds(static_cast<double>(nav.seq) * 0.125);
    // Under its own key: with keep-last 1 per instance, a NaN sample of
    // "good" written just before the good one could be replaced by it in
    // the server's reader and never be seen.
    msg::NavState bad = nav;
    bad.vehicle_id = "nan-position";
    bad.x = std::numeric_limits<double>::quiet_NaN();
    msg::NavState ghost = nav;
    ghost.vehicle_id = "ghost";
    navs.write(bad);
    navs.write(ghost);
    navs.write(nav);
    ++nav.seq;
    std::this_thread::sleep_for(50ms);
    for (const auto& r : refs.take()) good_refs += r.vehicle_id == "good" ? 1 : 0;
    for (const auto& s : statuses.take()) {
      if (s.process == "guidance_server" && s.vehicle_id.empty()) status = s;
    }
    if (status && status->rejected_messages >= 10 && good_refs >= 10) break;
  }
  ASSERT_TRUE(server.running()) << file_text(dir / "guidance.log");
  ASSERT_TRUE(status.has_value());
  EXPECT_GE(status->rejected_messages, 10u);
  EXPECT_GE(good_refs, 10u);
  const std::string log = file_text(dir / "guidance.log");
  EXPECT_NE(log.find("NavState.x"), std::string::npos) << log;
  EXPECT_NE(log.find("unknown vehicle"), std::string::npos) << log;
  EXPECT_NE(log.find("Mission.waypoints"), std::string::npos) << log;
  EXPECT_EQ(server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(Fleet, TwoVehiclesFollowTheirOwnMissions) {
  const int domain = MPCG_TEST_DOMAIN_BASE + 7;
  const fs::path dir = scratch("fleet");
  const std::string a = (dir / "a.yaml").string(), b = (dir / "b.yaml").string();
  write_file(a, "duration: 200\nbeta0: 0\ncurrent-x: 0\nwaypoints: [[0, 0], [15, 0]]\n");
  write_file(b,
             "duration: 200\nbeta0: 0\ncurrent-x: 0\nwaypoints: [[0, 50], [0, 30], [-10, 30]]\n");
  std::vector<ChildProcess> children;
  auto start = [&](const std::string& name, std::vector<std::string> argv) {
    children.emplace_back(name, with_dds(std::move(argv), domain),
                          (dir / (name + ".log")).string());
  };
  start("mission-a", {bin("mpcg"), "mission", "--config", a, "--vehicle", "a"});
  start("mission-b", {bin("mpcg"), "mission", "--config", b, "--vehicle", "b"});
  start("guidance", {bin("guidance_server"), "--lockstep"});
  start("controller", {bin("low_level_controller"), "--lockstep"});
  for (const char* v : {"a", "b"}) {
    start(
        std::string("recorder-") + v,
        {bin("mpcg"), "record", "--lockstep", "--vehicle", v, "--config", v[0] == 'a' ? a : b,
         "--out", (dir / v).string(), "--until-complete", "--duration", "200", "--timeout", "150"});
  }
  start("vehicle-a",
        {bin("vehicle_sim"), "--lockstep", "--vehicle", "a", "--config", a, "--wait-readers", "4"});
  start("vehicle-b",
        {bin("vehicle_sim"), "--lockstep", "--vehicle", "b", "--config", b, "--wait-readers", "4"});
  for (std::size_t recorder : {4u, 5u}) {
    const std::optional<int> status = children[recorder].wait_for(180s);
    ASSERT_TRUE(status.has_value());
    ASSERT_EQ(*status, 0) << file_text(dir / (children[recorder].name() + ".log"));
  }
  const std::vector<Row> log_a = read_log(dir / "a" / "log.csv");
  const std::vector<Row> log_b = read_log(dir / "b" / "log.csv");
  ASSERT_FALSE(log_a.empty());
  ASSERT_FALSE(log_b.empty());
  // Each ends at the end of its own mission, far from the other's.
  EXPECT_NEAR(number(log_a.back(), "x"), 15.0, 1.0);
  EXPECT_NEAR(number(log_a.back(), "y"), 0.0, 1.0);
  EXPECT_NEAR(number(log_b.back(), "x"), -10.0, 1.0);
  EXPECT_NEAR(number(log_b.back(), "y"), 30.0, 1.0);
  EXPECT_EQ(log_b.back().at("line"), "1");
  EXPECT_TRUE(read_json(dir / "a" / "summary.json")["mission_complete"].get<bool>());
  EXPECT_TRUE(read_json(dir / "b" / "summary.json")["mission_complete"].get<bool>());
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(NavFeeder, GetsReferences) {
  const int domain = MPCG_TEST_DOMAIN_BASE + 8;
  const fs::path dir = scratch("feeder");
  ChildProcess server("guidance", with_dds({bin("guidance_server")}, domain),
                      (dir / "guidance.log").string());
  ChildProcess mission("mission",
                       with_dds({bin("mpcg"), "mission", "--waypoints", "0,0;50,0"}, domain),
                       (dir / "mission.log").string());
  EXPECT_EQ(run("feeder", {bin("nav_feeder"), std::to_string(domain), "asv-1", "40"},
                dir / "feeder.log", std::chrono::seconds(60)),
            0)
      << file_text(dir / "feeder.log");
  EXPECT_NE(file_text(dir / "feeder.log").find("r_ref"), std::string::npos);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
