// Hot standby (docs/reliability.md, "Standby"): a primary guidance_server
// (strength 10, Cyclone) and a standby (strength 5, Fast DDS) beside one
// real-time mission; kill -9 of the primary mid-mission. Then a third server
// of the standby's strength: both warn, and so does mpcg monitor. Domain 224.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;

constexpr int kDomain = 224;

std::vector<std::string> on(const std::string& vendor, std::vector<std::string> argv) {
  argv.insert(argv.end(), {"--dds", vendor, "--domain", std::to_string(kDomain)});
  return argv;
}

/// The references one reader got, by seq.
struct ReferenceCount {
  std::map<std::uint64_t, int> per_seq;
  double worst = 0.0;

  void add(const msg::YawRateReference& r) {
    ++per_seq[r.seq];
    worst = std::max(worst, std::abs(r.r_ref));
  }
  /// Seqs in [first, last] with no reference, the longest run of them.
  std::size_t longest_gap(std::uint64_t first, std::uint64_t last) const {
    std::size_t run = 0, longest = 0;
    for (std::uint64_t s = first; s <= last; ++s) {
      run = per_seq.count(s) > 0 ? 0 : run + 1;
      longest = std::max(longest, run);
    }
    return longest;
  }
  /// Seqs in [first, last] with more than one reference.
  std::vector<std::uint64_t> repeated(std::uint64_t first, std::uint64_t last) const {
    std::vector<std::uint64_t> seqs;
    for (auto it = per_seq.lower_bound(first); it != per_seq.end() && it->first <= last; ++it) {
      if (it->second > 1) seqs.push_back(it->first);
    }
    return seqs;
  }
};

TEST(HotStandby, PrimaryKilledStandbyTakesOverWithinTwoSamples) {
  const fs::path dir = scratch("standby");
  const std::string config = (dir / "scenario.yaml").string();
  // 16 m at 0.5 m/s, heading along the line: about 35 s in real time.
  write_file(config, "duration: 90\nbeta0: 0\nwaypoints: [[0, 0], [16, 0]]\n");
  // The controller's view: a Cyclone reader with its (exclusive) QoS,
  // deep enough to keep every sample.
  auto participant = dds::make_participant(dds::Vendor::kCyclone, kDomain);
  dds::QosProfile qos = participant->default_qos(dds::MessageType::kYawRateReference);
  qos.history_depth = 64;
  auto refs = participant->create_reader<msg::YawRateReference>(qos);
  // What the controller acted on: its commands, one per reference it tracked.
  dds::QosProfile command_qos = participant->default_qos(dds::MessageType::kActuatorCommand);
  command_qos.history_depth = 64;
  auto commands = participant->create_reader<msg::ActuatorCommand>(command_qos);

  std::vector<ChildProcess> children;
  auto start = [&](const std::string& name, const std::string& vendor,
                   std::vector<std::string> argv) {
    children.emplace_back(name, on(vendor, std::move(argv)), (dir / (name + ".log")).string());
    return children.size() - 1;
  };
  start("mission", "cyclone", {bin("mpcg"), "mission", "--config", config});
  const std::size_t primary =
      start("primary", "cyclone", {bin("guidance_server"), "--strength", "10"});
  start("standby", "fastdds", {bin("guidance_server"), "--strength", "5"});
  start("controller", "cyclone", {bin("low_level_controller"), "--config", config});
  const std::size_t recorder =
      start("recorder", "cyclone",
            {bin("mpcg"), "record", "--config", config, "--out", dir.string(), "--until-complete",
             "--duration", "90", "--timeout", "80"});
  // Both servers and the recorder read NavState before the first one.
  ASSERT_TRUE(refs.wait_for_writers(2, 20s)) << "both servers' reference writers";
  start("vehicle", "cyclone", {bin("vehicle_sim"), "--config", config, "--wait-readers", "3"});

  ReferenceCount count;
  std::map<std::uint64_t, int> tracked;  // the controller's tracking commands per seq
  std::uint64_t first = 0, killed_at = 0, last = 0;
  bool any = false;
  auto collect = [&](std::chrono::milliseconds wait) {
    refs.wait_for_data(wait);
    for (const auto& r : refs.take()) {
      if (!any) first = r.seq;
      any = true;
      last = std::max(last, r.seq);
      count.add(r);
    }
    for (const auto& c : commands.take()) {
      if (c.mode == msg::ActuatorMode::kTracking) ++tracked[c.seq];
    }
  };
  auto commanded_twice = [&](std::uint64_t from, std::uint64_t to) {
    std::vector<std::uint64_t> seqs;
    for (const auto& [seq, n] : tracked) {
      if (seq >= from && seq <= to && n > 1) seqs.push_back(seq);
    }
    return seqs;
  };
  // Both alive for 12 s of references.
  const auto give_up = std::chrono::steady_clock::now() + 30s;
  while ((!any || last < first + 96) && std::chrono::steady_clock::now() < give_up) {
    collect(100ms);
  }
  ASSERT_TRUE(any && last >= first + 96) << file_text(dir / "primary.log");
  killed_at = last;
  // A stall of the whole machine (other builds; the vehicle's NavStates
  // stop for longer than the server's staleness bound, 0.5 s) drops
  // samples and lets every lease run out, whoever serves: the check of
  // one reference per sample is then printed, not asserted.
  const bool stalled = file_text(dir / "primary.log").find("no NavState for") != std::string::npos;
  std::printf(
      "[ measured ] both alive: seq %llu..%llu, references repeated %zu, commanded twice %zu, "
      "longest gap %zu%s\n",
      static_cast<unsigned long long>(first), static_cast<unsigned long long>(killed_at),
      count.repeated(first, killed_at).size(), commanded_twice(first, killed_at).size(),
      count.longest_gap(first, killed_at), stalled ? " (the machine stalled: not asserted)" : "");
  // The controller acts on one reference per sample, always. (A reader may
  // get both servers' sample of one seq when the primary's lease lapses
  // under load, 0.2 s, and ownership goes to the standby and back: printed
  // above; the controller drops the second.)
  EXPECT_EQ(commanded_twice(first, killed_at), std::vector<std::uint64_t>{})
      << "both alive: one command per sample";
  if (!stalled) {
    EXPECT_EQ(count.longest_gap(first, killed_at), 0u);
  }
  children[primary].kill_now();

  std::optional<int> recorded;
  while (!recorded && std::chrono::steady_clock::now() < give_up + 60s) {
    recorded = children[recorder].wait_for(50ms);
    collect(50ms);
  }
  ASSERT_TRUE(recorded.has_value()) << "the recorder did not finish";
  ASSERT_EQ(*recorded, 0) << file_text(dir / "recorder.log");
  collect(100ms);
  const std::size_t gap = count.longest_gap(killed_at, last);
  std::printf(
      "[ measured ] %zu references, seq %llu..%llu, kill after %llu; longest gap "
      "after the kill %zu samples, repeated %zu\n",
      count.per_seq.size(), static_cast<unsigned long long>(first),
      static_cast<unsigned long long>(last), static_cast<unsigned long long>(killed_at), gap,
      count.repeated(killed_at, last).size());
  EXPECT_LE(gap, 2u) << "samples without a reference at the handover";
  EXPECT_GT(last, killed_at + 40) << "the standby went on answering";
  EXPECT_LE(count.worst, kRmax * (1 + 1e-12));
  EXPECT_TRUE(read_json(dir / "summary.json")["mission_complete"].get<bool>());
  for (const Row& row : read_log(dir / "log.csv")) {
    EXPECT_LE(std::abs(number(row, "r_ref")), kRmax * (1 + 1e-12));
  }
  EXPECT_NE(file_text(dir / "standby.log").find("standby (strength 5), primary at strength 10"),
            std::string::npos)
      << file_text(dir / "standby.log");
  EXPECT_NE(file_text(dir / "primary.log").find("primary (strength 10), 1 standby"),
            std::string::npos)
      << file_text(dir / "primary.log");

  // A second server of the standby's strength: one stream still, but no
  // standby; both servers and the monitor say so.
  start("twin", "cyclone", {bin("guidance_server"), "--strength", "5"});
  const std::size_t monitor =
      start("monitor", "cyclone", {bin("mpcg"), "monitor", "--json", "--duration", "5"});
  const std::optional<int> monitored = children[monitor].wait_for(20s);
  ASSERT_TRUE(monitored.has_value());
  const std::string monitor_out = file_text(dir / "monitor.log");
  EXPECT_NE(monitor_out.find(R"("event":"ownership_tie")"), std::string::npos) << monitor_out;
  EXPECT_NE(monitor_out.find(R"("strength":5)"), std::string::npos) << monitor_out;
  EXPECT_NE(monitor_out.find(R"("writers":2)"), std::string::npos) << monitor_out;
  for (const char* server : {"standby", "twin"}) {
    const std::string log = file_text(dir / (std::string(server) + ".log"));
    EXPECT_NE(log.find("publish references at the same strength 5"), std::string::npos)
        << server << ":\n"
        << log;
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
