// Issue 17's flood beside one real vehicle, shared by the ctest case
// (tests/system/test_system_capacity.cpp, short) and the measurement
// (tests/benchmarks/bench_capacity_flood.cpp, 30 s): guidance_server and
// low_level_controller run as processes; a plain Cyclone participant
// (plain_flood_writer.hpp) sends a Mission for each of `ids` fake vehicles
// and their NavStates; `mpcg record` records the real vehicle through the
// flood; the test itself is the real vehicle, a kinematic
// boat in real time (Ts = 0.125 s) on the project's layer, flying a
// two-leg mission by the references it gets.
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "mpcg/dds/participant.hpp"
#include "mpcg/process/child_process.hpp"
#include "plain_flood_writer.hpp"
#include "support/missions.hpp"
#include "support/processes.hpp"

namespace mpcg::system_test {

struct FloodSettings {
  int domain = 4;
  std::string server_vendor = "cyclone";              ///< guidance_server and low_level_controller
  dds::Vendor client_vendor = dds::Vendor::kFastDds;  ///< the real vehicle's participant
  int ids = 1100;                                     ///< fake vehicle ids
  double seconds = 14.0;         ///< of flood, after the real vehicle is under way
  double nav_rate = 2.0;         ///< Hz, NavStates per fake id, for nav_seconds
  double nav_seconds = 3.0;      ///< then the fakes fall silent (their writer stays)
  std::size_t max_vehicles = 8;  ///< guidance_server --max-vehicles
  double session_timeout = 4.0;  ///< guidance_server --session-timeout
  std::filesystem::path dir;     ///< logs
};

struct FloodResult {
  bool server_alive = false;
  std::uint64_t real_references = 0;  ///< its NavStates of the flood answered (by 1 s after)
  std::uint64_t real_stale = 0;       ///< stale-nav references it got meanwhile
  std::uint64_t real_sent = 0;        ///< its NavStates during the flood
  int longest_unanswered = 0;         ///< samples in a row without an answer, in the flood
  std::uint64_t vehicle_stalls = 0;   ///< the real vehicle's own ticks late by over Ts / 2
  double longest_gap = 0.0;           ///< s between answers, in the flood
  std::int32_t last_line = -1;        ///< the real vehicle's active line at the end
  std::uint64_t commands = 0;         ///< its ActuatorCommands (tracking) in the flood
  double max_rss_mb = 0.0;            ///< guidance_server's, sampled every Ts
  double start_rss_mb = 0.0;          ///< before the flood
  int recorder_status = -1;           ///< `mpcg record --duration`'s exit (-1: still running)
  std::size_t recorded_rows = 0;      ///< its log.csv rows
  // The server's final capacity line.
  long sessions = -1, refused = -1, expired = -1;
};

inline double rss_mb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

inline FloodResult run_capacity_flood(const FloodSettings& s) {
  using namespace std::chrono;
  using namespace std::chrono_literals;
  constexpr double kTs = 0.125;
  const std::vector<std::string> dds_flags = {"--dds", s.server_vendor, "--domain",
                                              std::to_string(s.domain)};
  std::vector<std::string> server_argv = {test::bin("guidance_server"), "--max-vehicles",
                                          std::to_string(s.max_vehicles), "--session-timeout",
                                          std::to_string(s.session_timeout)};
  server_argv.insert(server_argv.end(), dds_flags.begin(), dds_flags.end());
  std::vector<std::string> controller_argv = {test::bin("low_level_controller")};
  controller_argv.insert(controller_argv.end(), dds_flags.begin(), dds_flags.end());
  process::ChildProcess server("guidance", server_argv, (s.dir / "guidance.log").string());
  process::ChildProcess controller("controller", controller_argv,
                                   (s.dir / "controller.log").string());

  auto participant = dds::make_participant(s.client_vendor, s.domain);
  auto missions = participant->create_writer<msg::Mission>();
  auto navs = participant->create_writer<msg::NavState>();
  auto refs = participant->create_reader<msg::YawRateReference>();
  auto commands = participant->create_reader<msg::ActuatorCommand>();
  missions.write(test::line_mission("real", {{0, 0}, {4, 0}, {4, 40}}));

  // The real vehicle: 8 Hz, heading by the latest answer's r_ref.
  FloodResult result;
  double x = 0.0, y = 0.0, psi = 0.0, r_ref = 0.0;
  std::uint64_t seq = 0;
  std::set<std::uint64_t> answered;
  const auto start = steady_clock::now();
  const auto now_s = [&] { return duration<double>(steady_clock::now() - start).count(); };
  double flood_start = -1.0, flood_end = -1.0, last_answer = -1.0;
  std::uint64_t first_flood_seq = 0, last_flood_seq = 0;
  std::atomic<bool> flooding{false}, stop_flood{false};
  std::thread flood;
  std::optional<process::ChildProcess> recorder;
  const double record_seconds = s.seconds - 3.0;
  const auto take_answers = [&] {
    for (const msg::YawRateReference& ref : refs.take()) {
      if (ref.vehicle_id != "real") continue;
      if (ref.solver_status == msg::SolverStatus::kStaleNav) {
        if (flooding) ++result.real_stale;
        continue;
      }
      if (!answered.insert(ref.seq).second) continue;
      r_ref = ref.r_ref;
      result.last_line = ref.active_line;
      const double at = now_s();
      if (flooding && last_answer >= 0.0) {
        result.longest_gap = std::max(result.longest_gap, at - last_answer);
      }
      last_answer = at;
    }
  };
  auto next = steady_clock::now();
  for (;;) {
    const double t = now_s();
    msg::NavState nav;
    nav.vehicle_id = "real";
    nav.seq = seq;
    nav.stamp = msg::Time::from_seconds(static_cast<double>(seq) * kTs);
    nav.x = x;
    nav.y = y;
    nav.psi = psi;
    nav.u = 0.5;
    nav.r = r_ref;
    navs.write(nav);
    next += microseconds(125000);
    std::this_thread::sleep_until(next);
    // After a stall of this process, a vehicle's clock goes on from now
    // rather than sending the samples it missed back to back: those would
    // replace each other in the keep-last-1 readers (the server's and the
    // references') and count as unanswered. Counted, to tell a starved test
    // from a slow server.
    if (steady_clock::now() - next > microseconds(62500)) {
      next = steady_clock::now();
      if (flooding) ++result.vehicle_stalls;
    }
    take_answers();
    for (const msg::ActuatorCommand& command : commands.take()) {
      if (flooding && command.vehicle_id == "real" && command.mode == msg::ActuatorMode::kTracking)
        ++result.commands;
    }
    x += 0.5 * std::cos(psi) * kTs;
    y += 0.5 * std::sin(psi) * kTs;
    psi += r_ref * kTs;
    ++seq;
    if (flooding) result.max_rss_mb = std::max(result.max_rss_mb, rss_mb(server.pid()));
    // Under way (answers for a second): the flood starts, on its own thread.
    if (flood_start < 0.0 && answered.size() >= 8) {
      result.start_rss_mb = rss_mb(server.pid());
      flood_start = t;
      first_flood_seq = seq;
      flooding = true;
      std::vector<std::string> record_argv = {test::bin("mpcg"), "record",
                                              "--vehicle",       "real",
                                              "--duration",      std::to_string(record_seconds),
                                              "--out",           (s.dir / "record").string()};
      record_argv.insert(record_argv.end(), dds_flags.begin(), dds_flags.end());
      recorder.emplace("recorder", record_argv, (s.dir / "recorder.log").string());
      flood = std::thread([&] {
        PlainCycloneFlood writer(s.domain);
        std::vector<std::string> ids;
        for (int i = 0; i < s.ids; ++i) ids.push_back("fake-" + std::to_string(i));
        for (const std::string& id : ids) writer.write_mission(id);
        const auto begin = steady_clock::now();
        std::uint64_t fake_seq = 0;
        while (!stop_flood) {
          const double since = duration<double>(steady_clock::now() - begin).count();
          if (since < s.nav_seconds) {
            for (const std::string& id : ids) writer.write_nav(id, fake_seq, since);
            ++fake_seq;
          }
          std::this_thread::sleep_for(duration<double>(1.0 / s.nav_rate));
        }
      });
    }
    if (flooding && t - flood_start >= s.seconds) {
      flood_end = t;
      last_flood_seq = seq;
      break;
    }
    if (flood_start < 0.0 && t > 30.0) break;  // never under way: reported as no answers
  }
  // The answers to the flood's last samples may still be on their way.
  const auto all_answered = [&] {
    return !answered.empty() && *answered.rbegin() + 1 >= last_flood_seq;
  };
  for (const auto drain_end = steady_clock::now() + 1s;
       flood_start >= 0.0 && !all_answered() && steady_clock::now() < drain_end;
       std::this_thread::sleep_for(20ms)) {
    take_answers();
  }
  result.real_sent = last_flood_seq - first_flood_seq;
  // The longest run of the real vehicle's samples without an answer, in
  // the flood.
  int run = 0;
  for (std::uint64_t k = first_flood_seq; k < last_flood_seq; ++k) {
    const bool got = answered.count(k) > 0;
    if (got) ++result.real_references;
    run = got ? 0 : run + 1;
    result.longest_unanswered = std::max(result.longest_unanswered, run);
  }
  if (flood_start < 0.0) result.longest_unanswered = 1 << 20;
  (void)flood_end;
  result.server_alive = server.running();
  if (recorder) {
    const std::optional<int> status = recorder->wait_for(10s);
    result.recorder_status = status ? *status : -1;
    if (!status) recorder->stop();
    result.recorded_rows = test::read_log(s.dir / "record" / "log.csv").size();
  }
  stop_flood = true;
  if (flood.joinable()) flood.join();
  controller.stop();
  server.stop();
  const std::string log = test::file_text(s.dir / "guidance.log");
  const std::regex line(
      R"(capacity: (\d+) of \d+ sessions open, (\d+) new vehicles refused, (\d+) sessions closed)");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator();
       ++it) {
    result.sessions = std::stol((*it)[1]);
    result.refused = std::stol((*it)[2]);
    result.expired = std::stol((*it)[3]);
  }
  return result;
}

}  // namespace mpcg::system_test
