// security_probe: one participant that tries to take part in an mpcg run,
// with or without DDS Security credentials, and reports what it managed.
// tests/security starts several (a permitted client, intruders) around a
// secure `mpcg launch` and reads their reports.
//
//   security_probe --vehicle ID --out FILE.json [--seconds S] [--dds V]
//                  [--domain D] [--lockstep] [--secure DIR] [--secure-identity NAME]
//
// It creates a YawRateReference reader and Mission and NavState writers,
// publishes a straight-line mission for ID once and a NavState for ID every
// 0.125 s (wall clock), and counts the references it reads per vehicle.
// Stops after S seconds or on SIGTERM and writes FILE.json:
//   {"errors": {"participant"|"reader"|"mission"|"nav": text},
//    "references": {vehicle: count}, "reader_max_matched": n,
//    "nav_max_matched": n, "mission_max_matched": n, "navs_written": n}
// A refused participant or entity is a result, not a failure: exit 0.
#include <CLI/CLI.hpp>
#include <algorithm>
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
  std::map<std::string, std::string> errors;
  std::map<std::string, std::uint64_t> references;
  std::uint32_t reader_max_matched = 0, nav_max_matched = 0, mission_max_matched = 0;
  std::uint64_t navs_written = 0;

  nlohmann::json json() const {
    return {{"errors", errors},
            {"references", references},
            {"reader_max_matched", reader_max_matched},
            {"nav_max_matched", nav_max_matched},
            {"mission_max_matched", mission_max_matched},
            {"navs_written", navs_written}};
  }
};

/// Runs `make`, recording a refusal under `stage` instead of throwing.
template <class Make>
auto attempt(Report& report, const std::string& stage, Make make) -> decltype(make()) {
  try {
    return make();
  } catch (const std::exception& error) {
    report.errors[stage] = error.what();
    return {};
  }
}

msg::Mission straight_mission(const std::string& vehicle) {
  msg::Mission mission;
  mission.vehicle_id = vehicle;
  mission.mission_id = 1;
  mission.waypoints = {{0.0, 0.0}, {5000.0, 0.0}};
  mission.surge_speed = 0.5;
  return mission;
}

void run(const process::ProcessOptions& options, const std::string& vehicle, double seconds,
         Report& report) {
  auto participant = attempt(report, "participant",
                             [&] { return process::make_participant(options, "security_probe"); });
  if (!participant) return;
  auto refs = attempt(report, "reader",
                      [&] { return participant->create_reader<msg::YawRateReference>(); });
  auto missions =
      attempt(report, "mission", [&] { return participant->create_writer<msg::Mission>(); });
  auto navs = attempt(report, "nav", [&] {
    return participant->create_writer<msg::NavState>(
        process::stream_qos(*participant, dds::MessageType::kNavState, false));
  });
  if (missions)
    attempt(report, "mission", [&] {
      missions.write(straight_mission(vehicle));
      return 0;
    });
  msg::NavState nav;
  nav.vehicle_id = vehicle;
  nav.y = 3.0;
  nav.u = 0.5;
  const double end = process::monotonic_seconds() + seconds;
  while (!process::stop_requested() && process::monotonic_seconds() < end) {
    if (navs) {
      ++nav.seq;
      nav.stamp = msg::Time::from_seconds(0.125 * static_cast<double>(nav.seq));
      nav.x += 0.5 * 0.125;
      attempt(report, "nav", [&] {
        navs.write(nav);
        return 0;
      });
      ++report.navs_written;
      report.nav_max_matched = std::max(report.nav_max_matched, navs.matched_readers());
    }
    if (missions) {
      report.mission_max_matched = std::max(report.mission_max_matched, missions.matched_readers());
    }
    if (refs) {
      for (const msg::YawRateReference& ref : refs.take()) ++report.references[ref.vehicle_id];
      report.reader_max_matched = std::max(report.reader_max_matched, refs.matched_writers());
    }
    std::this_thread::sleep_for(125ms);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("security_probe: an mpcg participant with or without credentials");
  process::ProcessOptions options;
  process::add_process_flags(app, options);
  std::string vehicle, out;
  double seconds = 120.0;
  app.add_option("--vehicle", vehicle, "vehicle id of the probe's mission and NavState")
      ->required();
  app.add_option("--out", out, "report file (JSON)")->required();
  app.add_option("--seconds", seconds, "s before stopping by itself")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  process::install_stop_handlers();
  Report report;
  run(options, vehicle, seconds, report);
  std::ofstream(out) << report.json().dump(2) << "\n";
  return 0;
}
