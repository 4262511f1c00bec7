// Issue 17, item 4, with the NavState from outside: a plain Cyclone DDS C
// participant on the project's IDL (not mpcg_dds's layer) flies a vehicle
// along a one-line mission in real time and sends one NavState 890 m
// ahead. guidance_server refuses it, names it and counts it; the mission is
// not completed and the references go on. Fixed domain 103 (docs/dds.md).
#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "mpcg/dds/participant.hpp"  // default_qos()
#include "mpcg_idl/cyclone/mpcg.h"
#include "plain_cyclone.hpp"
#include "support/missions.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 103;

/// Reliable NavState writer with the QoS the server's reader asks for.
class PlainReliableNavWriter {
 public:
  explicit PlainReliableNavWriter(int domain)
      : participant_(domain),
        writer_(participant_.create_writer(&mpcg_NavState_desc, "mpcg/nav_state", wanted_qos())) {}

  void write(const std::string& vehicle, std::uint64_t seq, double x, double y) {
    mpcg_NavState state{};
    copy_vehicle_id(vehicle, state.vehicle_id);
    state.seq = seq;
    const double t = 0.125 * static_cast<double>(seq);
    state.stamp.sec = static_cast<int32_t>(t);
    state.stamp.nanosec = static_cast<uint32_t>((t - static_cast<double>(state.stamp.sec)) * 1e9);
    state.x = x;
    state.y = y;
    state.u = 0.5;
    state.quality = 1.0;
    cyclone_check(dds_write(writer_, &state), "write");
  }

  bool matched() {
    dds_publication_matched_status_t status{};
    cyclone_check(dds_get_publication_matched_status(writer_, &status), "matched status");
    return status.current_count > 0;
  }

 private:
  /// What the server's NavState reader asks for.
  static PlainWriterQos wanted_qos() {
    const dds::QosProfile wanted = dds::default_qos(dds::MessageType::kNavState, {});
    return {DDS_RELIABILITY_RELIABLE, DDS_SECS(1), DDS_DURABILITY_VOLATILE,
            static_cast<dds_duration_t>(wanted.deadline * 1e9),
            static_cast<dds_duration_t>(wanted.liveliness_lease * 1e9)};
  }
  PlainCycloneParticipant participant_;
  dds_entity_t writer_;
};

TEST(PositionGate, OneImplausibleNavStateFromOutsideIsRefusedAndNothingCompletes) {
  const fs::path dir = scratch("position-gate");
  const std::string vehicle = "asv-g";
  process::ChildProcess server(
      "guidance", {bin("guidance_server"), "--dds", "cyclone", "--domain", std::to_string(kDomain)},
      (dir / "guidance.log").string());
  auto observer = dds::make_participant(dds::Vendor::kCyclone, kDomain);
  auto missions = observer->create_writer<msg::Mission>();
  auto references = observer->create_reader<msg::YawRateReference>();
  missions.write(test::line_mission(vehicle, {{0, 0}, {50, 0}}));
  PlainReliableNavWriter navs(kDomain);

  // 8 Hz along the line, 1 m left of it; the jump at seq 60, 890 m ahead
  // (past the end of the only line).
  constexpr std::uint64_t kJump = 60, kLast = 100;
  std::set<std::uint64_t> answered;
  bool completed = false;
  const auto take = [&] {
    for (const msg::YawRateReference& r : references.take()) {
      if (r.vehicle_id != vehicle) continue;
      answered.insert(r.seq);
      completed = completed || r.mission_complete;
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!navs.matched() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(navs.matched()) << file_text(dir / "guidance.log");
  // Each answer is awaited (bounded) before the next NavState: the
  // observer's reader keeps the newest reference only, so on a loaded
  // machine two answers taken late would be one (seqs 96 and 97 were lost
  // so at load 10 on 2 cores). The jump's answer is waited for as long.
  const auto await_answer = [&](std::uint64_t seq) {
    const auto until = std::chrono::steady_clock::now() + 5s;
    for (take(); answered.count(seq) == 0 && std::chrono::steady_clock::now() < until; take()) {
      references.wait_for_data(20ms);
    }
  };
  for (std::uint64_t seq = 0; seq <= kLast; ++seq) {
    const auto next = std::chrono::steady_clock::now() + 125ms;  // 8 Hz at most
    const double x = seq == kJump ? 890.0 : 0.0625 * static_cast<double>(seq);
    navs.write(vehicle, seq, x, 1.0);
    if (seq == kJump) {
      std::this_thread::sleep_for(500ms);  // an answer to the jump would be here by now
      take();
    } else {
      await_answer(seq);
    }
    std::this_thread::sleep_until(next);
  }

  EXPECT_FALSE(completed);
  EXPECT_EQ(answered.count(kJump), 0u);
  // Every sample after the jump answered (the server had matched long before).
  for (std::uint64_t seq = kJump + 1; seq <= kLast; ++seq)
    EXPECT_EQ(answered.count(seq), 1u) << seq;
  const std::string log = file_text(dir / "guidance.log");
  EXPECT_NE(log.find("NavState " + std::to_string(kJump) + " rejected: NavState.x, NavState.y:"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("complete"), std::string::npos) << log;
  EXPECT_EQ(server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
