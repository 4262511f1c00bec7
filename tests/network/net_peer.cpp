// net_peer: one side of a NavState -> YawRateReference exchange, for the
// tests that put two participants on two hosts (network namespaces) and
// join them with --interface and --peers (test_network.cpp).
//
//   net_peer echo [process flags] [--seconds S]
//       answers every NavState with a YawRateReference of its seq
//       (r_ref = 0.001 * seq, mission_id 7) until S seconds or SIGTERM;
//       prints "answered N", exit 0.
//   net_peer ask [process flags] [--seconds S] [--mission]
//       writes a NavState of vehicle "asv-net" every 50 ms (and, with
//       --mission, a straight-line Mission first) until a reference of one
//       of its seqs arrives: prints "reference seq=Q mission=M r_ref=R",
//       exit 0; none within S seconds: prints "no reference", exit 3.
// A bad flag, --interface or --peers exits 2 naming it.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <thread>

#include "mpcg/process/process_options.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

constexpr const char* kVehicle = "asv-net";

int echo(const process::ProcessOptions& options, double seconds) {
  auto participant = process::make_participant(options, "net_peer-echo");
  auto navs = participant->create_reader<msg::NavState>();
  auto refs = participant->create_writer<msg::YawRateReference>();
  std::uint64_t answered = 0;
  const double end = process::monotonic_seconds() + seconds;
  while (!process::stop_requested() && process::monotonic_seconds() < end) {
    if (!navs.wait_for_data(100ms)) continue;
    for (const msg::NavState& nav : navs.take()) {
      msg::YawRateReference ref;
      ref.vehicle_id = nav.vehicle_id;
      ref.stamp = nav.stamp;
      ref.seq = nav.seq;
      ref.mission_id = 7;
      ref.r_ref = 0.001 * static_cast<double>(nav.seq % 100);
      refs.write(ref);
      ++answered;
    }
  }
  std::printf("answered %llu\n", static_cast<unsigned long long>(answered));
  return 0;
}

int ask(const process::ProcessOptions& options, double seconds, bool with_mission) {
  auto participant = process::make_participant(options, "net_peer-ask");
  auto navs = participant->create_writer<msg::NavState>();
  auto refs = participant->create_reader<msg::YawRateReference>();
  dds::Writer<msg::Mission> missions;
  if (with_mission) {
    missions = participant->create_writer<msg::Mission>();
    msg::Mission mission;
    mission.vehicle_id = kVehicle;
    mission.mission_id = 1;
    mission.waypoints = {{0, 0}, {50, 0}};
    mission.surge_speed = 0.5;
    missions.write(mission);  // transient-local: a late server still gets it
  }
  msg::NavState nav;
  nav.vehicle_id = kVehicle;
  nav.x = 1.0;
  nav.y = 2.0;
  nav.u = 0.5;
  const double end = process::monotonic_seconds() + seconds;
  while (!process::stop_requested() && process::monotonic_seconds() < end) {
    nav.stamp = process::wall_time();
    navs.write(nav);
    ++nav.seq;
    std::this_thread::sleep_for(50ms);
    for (const msg::YawRateReference& ref : refs.take()) {
      if (ref.vehicle_id != kVehicle || ref.seq >= nav.seq) continue;
      std::printf("reference seq=%llu mission=%u r_ref=%.6f\n",
                  static_cast<unsigned long long>(ref.seq), ref.mission_id, ref.r_ref);
      return 0;
    }
  }
  std::printf("no reference\n");
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"net_peer: one side of a NavState -> YawRateReference exchange"};
  process::ProcessOptions options;
  process::add_process_flags(app, options);
  std::string role;
  double seconds = 10.0;
  bool with_mission = false;
  app.add_option("role", role, "echo | ask")->required()->check(CLI::IsMember({"echo", "ask"}));
  app.add_option("--seconds", seconds, "how long to run");
  app.add_flag("--mission", with_mission, "ask: send a straight-line Mission first");
  CLI11_PARSE(app, argc, argv);
  process::install_stop_handlers();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    return role == "echo" ? echo(options, seconds) : ask(options, seconds, with_mission);
  } catch (const InputError& error) {
    std::fprintf(stderr, "net_peer: invalid input: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "net_peer: error: %s\n", error.what());
    return 1;
  }
}
