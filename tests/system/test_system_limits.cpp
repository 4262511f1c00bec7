// Issue 17 items 1 and 7 over DDS: a participant of the test's own (plain
// Cyclone C, plain_config_writer.hpp) sends guidance_server a GuidanceConfig
// with Tp = 1e300, then 1e-300, then r_max = 1e300 for one vehicle, and a
// Mission with surge 1e300 for another, while a real vehicle (mpcg mission,
// low_level_controller, vehicle_sim) flies its line. Before, the first two
// hung the server for every vehicle (SIGTERM ignored) and the others were
// taken and published. Now each is refused and counted, the real vehicle
// keeps its references at the sample rate, and SIGTERM ends the server at
// once. Fixed domain 1 (docs/dds.md).
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "mpcg/process/process_options.hpp"
#include "plain_config_writer.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;
using Clock = std::chrono::steady_clock;

/// NavState of `vehicle` at 8 Hz on the wall clock, moving along x at 0.5 m/s.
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
    auto next = Clock::now();
    while (!stop_) {
      msg::NavState nav;
      nav.vehicle_id = vehicle_;
      nav.seq = ++seq;
      nav.stamp = process::wall_time();
      nav.x = 0.0625 * static_cast<double>(seq);
      nav.y = 1.0;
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

struct Seen {
  std::uint64_t count = 0;
  double longest_gap = 0.0;  ///< s between two references, after the first
  double max_u_ref = 0.0;
  Clock::time_point last{};
};

TEST(Limits, AnOutOfRangeConfigOrMissionIsRefusedAndTheFleetFliesOn) {
  const int domain = 1;
  const fs::path dir = scratch("limits");
  const std::string config = (dir / "scenario.yaml").string();
  // One long line: the real vehicle is still on it when the test ends.
  write_file(config, "duration: 300\nbeta0: 0\nwaypoints: [[0, 0], [300, 0]]\n");
  auto observer = dds::make_participant(dds::Vendor::kCyclone, domain);
  auto refs = observer->create_reader<msg::YawRateReference>();
  auto statuses = observer->create_reader<msg::Status>();

  std::vector<ChildProcess> children;
  auto start = [&](const std::string& name, std::vector<std::string> argv) {
    children.emplace_back(name, with_dds(std::move(argv), domain),
                          (dir / (name + ".log")).string());
  };
  start("guidance", {bin("guidance_server")});
  start("mission", {bin("mpcg"), "mission", "--config", config});
  start("controller", {bin("low_level_controller"), "--config", config});
  start("vehicle", {bin("vehicle_sim"), "--config", config});
  ChildProcess& server = children[0];

  std::map<std::string, Seen> seen;
  std::map<std::string, msg::Status> status;
  auto drain = [&] {
    const auto now = Clock::now();
    for (const msg::YawRateReference& r : refs.take()) {
      Seen& s = seen[r.vehicle_id];
      if (s.count > 0) {
        s.longest_gap =
            std::max(s.longest_gap, std::chrono::duration<double>(now - s.last).count());
      }
      s.last = now;
      ++s.count;
      s.max_u_ref = std::max(s.max_u_ref, r.u_ref);
    }
    for (const msg::Status& s : statuses.take()) {
      if (s.process == "guidance_server") status[s.vehicle_id] = s;
    }
  };
  auto run_for = [&](std::chrono::milliseconds duration) {
    for (const auto until = Clock::now() + duration; Clock::now() < until;) {
      refs.wait_for_data(20ms);
      drain();
    }
  };
  // The real vehicle flies: its references arrive.
  for (const auto until = Clock::now() + 30s; seen["asv-1"].count < 16 && Clock::now() < until;) {
    run_for(100ms);
  }
  ASSERT_GE(seen["asv-1"].count, 16u) << file_text(dir / "guidance.log");

  // The attack: vehicle asv-2 with a sound mission and its nav, then three
  // configurations out of range; asv-3 with a surge no vehicle has.
  PlainCycloneConfigWriter plain(domain);
  NavFeeder asv2(*observer, "asv-2");
  NavFeeder asv3(*observer, "asv-3");
  plain.write_mission("asv-2", 1, {{0, 1}, {100, 1}}, 0.5);
  run_for(1s);
  seen["asv-1"] = {};  // measure the real vehicle from the attack on
  plain.write_config("asv-2", 1, 1e300, 0.35);
  run_for(1s);
  plain.write_config("asv-2", 2, 1e-300, 0.35);
  run_for(1s);
  plain.write_config("asv-2", 3, 30.0, 1e300);
  plain.write_mission("asv-3", 1, {{0, 1}, {100, 1}}, 1e300, 1e300);
  run_for(6s);

  const Seen real = seen["asv-1"];
  std::printf(
      "[limits] during the attack: asv-1 %llu references, longest gap %.3f s; asv-2 %llu; "
      "asv-3 %llu (max u_ref %g); server rejected %llu\n",
      static_cast<unsigned long long>(real.count), real.longest_gap,
      static_cast<unsigned long long>(seen["asv-2"].count),
      static_cast<unsigned long long>(seen["asv-3"].count), seen["asv-3"].max_u_ref,
      static_cast<unsigned long long>(status[""].rejected_messages));
  // 8 s at 8 Hz is 64 references; a stalled server gives none.
  EXPECT_GE(real.count, 56u);
  // The stall was for good; 1 s (8 samples) leaves room for the test's own
  // reader on a loaded machine (0.508 s seen at load 10 on 2 cores).
  EXPECT_LE(real.longest_gap, 1.0);
  // asv-2 keeps the default configuration and is answered too.
  EXPECT_GE(seen["asv-2"].count, 40u);
  // asv-3's mission was refused: its NavStates name an unknown vehicle.
  EXPECT_EQ(seen["asv-3"].count, 0u);
  EXPECT_LE(seen["asv-3"].max_u_ref, 10.0);
  EXPECT_GE(status["asv-2"].rejected_messages, 3u);
  EXPECT_GE(status[""].rejected_messages, 4u);

  const std::string log = file_text(dir / "guidance.log");
  for (const char* reason : {"GuidanceConfig.Tp: must be in [0.1, 300] s, got 1e+300",
                             "GuidanceConfig.Tp: must be in [0.1, 300] s, got 1e-300",
                             "GuidanceConfig.r_max: must be in (0, 1.570796327] rad/s, got 1e+300",
                             "Mission.surge_speed: must be in (0, 10] m/s, got 1e+300"}) {
    EXPECT_NE(log.find(reason), std::string::npos) << reason << "\n" << log;
  }

  // SIGTERM ends it at once (a stalled solve ignored it).
  const auto stopping = Clock::now();
  EXPECT_EQ(server.stop(10s), 0);
  const double stop_s = std::chrono::duration<double>(Clock::now() - stopping).count();
  std::printf("[limits] guidance_server exited %.3f s after SIGTERM\n", stop_s);
  // A stalled solve would hold it until stop()'s 10 s; the participant's
  // teardown alone took 2.19 s at load 7 on 2 cores.
  EXPECT_LT(stop_s, 5.0);
  for (auto it = children.rbegin(); it != children.rend(); ++it) it->stop();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
