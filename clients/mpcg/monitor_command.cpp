// mpcg monitor: a line a second per vehicle from the YawRateReference and
// Status topics: active line, d, beta, r_ref, solve time, deadline misses.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>

#include "mpcg/common/angles.hpp"
#include "mpcg/process/process_options.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

struct MonitorOptions {
  process::ProcessOptions process;
  double duration = -1.0;  // s; < 0: until SIGINT
};

int run_monitor(const MonitorOptions& o) {
  auto participant = process::make_participant(o.process, "mpcg-monitor");
  auto refs = participant->create_reader<msg::YawRateReference>();
  auto statuses = participant->create_reader<msg::Status>();
  std::map<std::string, msg::YawRateReference> latest;
  std::map<std::string, msg::Status> guidance_status;
  const double start = process::monotonic_seconds();
  double next = start + 1.0;
  while (!process::stop_requested() &&
         (o.duration < 0 || process::monotonic_seconds() - start < o.duration)) {
    refs.wait_for_data(50ms);
    for (auto& r : refs.take()) latest[r.vehicle_id] = r;
    for (auto& s : statuses.take()) {
      if (s.process == "guidance_server") guidance_status[s.vehicle_id] = s;
    }
    if (process::monotonic_seconds() < next) continue;
    next += 1.0;
    for (const auto& [id, r] : latest) {
      const auto status = guidance_status.find(id);
      std::printf(
          "%8.1f s  %-12s line %2d  d %+8.3f m  beta %+8.2f deg  r_ref %+7.2f deg/s  "
          "solve %6.2f ms  %-18s deadline misses %llu%s\n",
          process::monotonic_seconds() - start, id.c_str(), r.active_line, r.d, rad_to_deg(r.beta),
          rad_to_deg(r.r_ref), r.solve_time * 1e3, msg::to_string(r.solver_status),
          status == guidance_status.end()
              ? 0ULL
              : static_cast<unsigned long long>(status->second.deadline_misses),
          r.mission_complete ? "  complete" : "");
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

CommandRunner add_monitor_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("monitor", "A live line a second per vehicle");
  auto o = std::make_shared<MonitorOptions>();
  process::add_process_flags(*command, o->process);
  command->add_option("--duration", o->duration, "exit after this many s (default: never)");
  return [command, o]() {
    if (!command->parsed()) return -1;
    process::install_stop_handlers();
    return run_monitor(*o);
  };
}

}  // namespace mpcg::cli
