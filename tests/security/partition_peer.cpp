// partition_peer: one secure participant of the per-vehicle partition tests
// (tests/security/test_security_partitions.cpp), in its own process: Cyclone
// keeps one security configuration per domain and process, so two
// identities on one domain need two processes.
//
//   partition_peer --role fleet|vehicle --out FILE.json [--seconds S]
//                  [--dds V] [--domain D] --secure DIR [--secure-identity NAME]
//
// fleet (the guidance_server identity, granted every partition): writes a
// YawRateReference for asv-1 in partition asv-1 and one for asv-2 in asv-2
// every 50 ms; reads NavState in asv-1 and in asv-2 and counts the samples
// per partition and vehicle_id.
// vehicle (a vehicle-asv-2 identity): tries a NavState writer and a
// YawRateReference reader in asv-1, a reader in "*" and a writer in the
// default partition (each refused is recorded under "refused"), then reads
// references in asv-2 (counted per vehicle_id) and writes a NavState every
// 50 ms in asv-2, alternately for vehicle asv-2 and for asv-1.
// Writes FILE.json: {"refused": {entity: text}, "errors": {stage: text},
//   "counts": {"partition/vehicle": n}, "written": n}. Exit 0 either way.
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

void run_fleet(dds::Participant& participant, double seconds, Report& report) {
  using T = dds::MessageType;
  std::map<std::string, dds::Writer<msg::YawRateReference>> refs;
  std::map<std::string, dds::Reader<msg::NavState>> navs;
  for (const std::string vehicle : {"asv-1", "asv-2"}) {
    refs[vehicle] = participant.create_writer<msg::YawRateReference>(
        in_partitions(participant, T::kYawRateReference, {vehicle}));
    navs[vehicle] = participant.create_reader<msg::NavState>(
        in_partitions(participant, T::kNavState, {vehicle}));
  }
  std::uint32_t seq = 0;
  const double end = process::monotonic_seconds() + seconds;
  while (!process::stop_requested() && process::monotonic_seconds() < end) {
    ++seq;
    for (auto& [vehicle, writer] : refs) {
      msg::YawRateReference ref;
      ref.vehicle_id = vehicle;
      ref.seq = seq;
      ref.u_ref = 0.5;
      writer.write(ref);
      ++report.written;
    }
    for (auto& [partition, reader] : navs) {
      for (const msg::NavState& nav : reader.take())
        ++report.counts[partition + "/" + nav.vehicle_id];
    }
    std::this_thread::sleep_for(50ms);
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
  auto refs = participant.create_reader<msg::YawRateReference>(
      in_partitions(participant, T::kYawRateReference, {"asv-2"}));
  auto navs =
      participant.create_writer<msg::NavState>(in_partitions(participant, T::kNavState, {"asv-2"}));
  msg::NavState nav;
  nav.u = 0.5;
  const double end = process::monotonic_seconds() + seconds;
  while (!process::stop_requested() && process::monotonic_seconds() < end) {
    ++nav.seq;
    nav.vehicle_id = nav.seq % 2 == 0 ? "asv-2" : "asv-1";  // asv-1's: an impostor sample
    nav.stamp = msg::Time::from_seconds(0.05 * static_cast<double>(nav.seq));
    navs.write(nav);
    ++report.written;
    for (const msg::YawRateReference& ref : refs.take()) ++report.counts["asv-2/" + ref.vehicle_id];
    std::this_thread::sleep_for(50ms);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("partition_peer: a secure participant of the per-vehicle partition tests");
  process::ProcessOptions options;
  process::add_process_flags(app, options);
  std::string role, out;
  double seconds = 8.0;
  app.add_option("--role", role, "fleet | vehicle")
      ->required()
      ->check(CLI::IsMember({"fleet", "vehicle"}));
  app.add_option("--out", out, "report file (JSON)")->required();
  app.add_option("--seconds", seconds, "s of traffic")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  process::install_stop_handlers();
  Report report;
  try {
    auto participant = process::make_participant(options, "partition_peer");
    if (role == "fleet") {
      run_fleet(*participant, seconds, report);
    } else {
      run_vehicle(*participant, seconds, report);
    }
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
