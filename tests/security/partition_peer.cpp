// partition_peer: the vehicle asv-2 of the per-vehicle partition tests
// (tests/security/test_security_partitions.cpp), with the vehicle-asv-2
// identity (granted the partition asv-2 only), beside a secure run of asv-1
// under --vehicle-partitions; in its own process (Cyclone keeps one security
// configuration per domain and process).
//
//   partition_peer --out FILE.json [--seconds S] [--dds V] [--domain D]
//                  --secure DIR --secure-identity vehicle-asv-2
//
// Tries a NavState writer and a YawRateReference reader in asv-1, a reader
// in "*" and a Mission writer in the default partition (each refused is
// recorded under "refused"). Then, in asv-2: publishes a straight-line
// Mission for asv-2, reads references (counted per vehicle_id) and writes a
// NavState every 50 ms, alternately for vehicle asv-2 (its own) and for
// asv-1 (an impostor: what the server must refuse). Stops after S seconds
// or on SIGTERM and writes FILE.json: {"refused": {entity: text},
// "errors": {stage: text}, "counts": {"asv-2/vehicle": n}, "written": n}.
// Exit 0 either way.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "mpcg/process/process_options.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

struct Report {
  std::map<std::string, std::string> refused;  // entities access control refused
  std::map<std::string, std::string> errors;   // anything else that failed
  std::map<std::string, std::uint64_t> counts;
  std::uint64_t written = 0;
};

dds::QosProfile in_partitions(const dds::Participant& participant, dds::MessageType type,
                              std::vector<std::string> partitions) {
  dds::QosProfile qos = participant.default_qos(type);
  qos.partitions = std::move(partitions);
  return qos;
}

/// Records under refused[name] the error of creating an entity that access
/// control must refuse; "created" if it was not.
template <class Make>
void expect_refused(Report& report, const std::string& name, Make make) {
  try {
    auto entity = make();
    report.refused[name] = "";  // created: the test fails on it
  } catch (const std::exception& error) {
    report.refused[name] = error.what();
  }
}

void run_vehicle(dds::Participant& participant, double seconds, Report& report) {
  using T = dds::MessageType;
  expect_refused(report, "nav_writer_asv-1", [&] {
    return participant.create_writer<msg::NavState>(
        in_partitions(participant, T::kNavState, {"asv-1"}));
  });
  expect_refused(report, "reference_reader_asv-1", [&] {
    return participant.create_reader<msg::YawRateReference>(
        in_partitions(participant, T::kYawRateReference, {"asv-1"}));
  });
  expect_refused(report, "reference_reader_*", [&] {
    return participant.create_reader<msg::YawRateReference>(
        in_partitions(participant, T::kYawRateReference, {"*"}));
  });
  expect_refused(report, "mission_writer_default", [&] {
    return participant.create_writer<msg::Mission>(participant.default_qos(T::kMission));
  });
  auto missions =
      participant.create_writer<msg::Mission>(in_partitions(participant, T::kMission, {"asv-2"}));
  msg::Mission mission;
  mission.vehicle_id = "asv-2";
  mission.mission_id = 1;
  mission.waypoints = {{0.0, 0.0}, {5000.0, 0.0}};
  mission.surge_speed = 0.5;
  missions.write(mission);
  auto refs = participant.create_reader<msg::YawRateReference>(
      in_partitions(participant, T::kYawRateReference, {"asv-2"}));
  auto navs =
      participant.create_writer<msg::NavState>(in_partitions(participant, T::kNavState, {"asv-2"}));
  msg::NavState nav;
  nav.u = 0.5;
  nav.y = 3.0;
  const double end = process::monotonic_seconds() + seconds;
  while (!process::stop_requested() && process::monotonic_seconds() < end) {
    ++nav.seq;
    nav.vehicle_id = nav.seq % 2 == 0 ? "asv-2" : "asv-1";  // asv-1's: an impostor sample
    nav.stamp = msg::Time::from_seconds(0.05 * static_cast<double>(nav.seq));
    nav.x = 0.5 * 0.05 * static_cast<double>(nav.seq);
    navs.write(nav);
    ++report.written;
    for (const msg::YawRateReference& ref : refs.take()) ++report.counts["asv-2/" + ref.vehicle_id];
    std::this_thread::sleep_for(50ms);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("partition_peer: vehicle asv-2 of the per-vehicle partition tests");
  process::ProcessOptions options;
  process::add_process_flags(app, options);
  std::string out;
  double seconds = 8.0;
  app.add_option("--out", out, "report file (JSON)")->required();
  app.add_option("--seconds", seconds, "s of traffic")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  process::install_stop_handlers();
  Report report;
  try {
    auto participant = process::make_participant(options, "partition_peer");
    run_vehicle(*participant, seconds, report);
  } catch (const std::exception& error) {
    report.errors["run"] = error.what();
  }
  const nlohmann::json json = {{"refused", report.refused},
                               {"errors", report.errors},
                               {"counts", report.counts},
                               {"written", report.written}};
  std::ofstream(out) << json.dump(2) << "\n";
  return 0;
}
