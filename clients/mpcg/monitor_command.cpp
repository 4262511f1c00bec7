// mpcg monitor: a line a second per vehicle from the YawRateReference and
// Status topics: active line, d, beta, r_ref, solve time, deadline misses.
// --json prints the same as one JSON object per line (SI units), for scripts
// and tests; --duration ends it.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "mpcg/common/angles.hpp"
#include "mpcg/process/process_options.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

struct MonitorOptions {
  process::ProcessOptions process;
  double duration = -1.0;  // s; < 0: until SIGINT
  bool json = false;
};

void print_text(double t, const msg::YawRateReference& r, const msg::Status* status) {
  std::printf(
      "%8.1f s  %-12s line %2d  d %+8.3f m  beta %+8.2f deg  r_ref %+7.2f deg/s  "
      "solve %6.2f ms  %-18s deadline misses %llu%s\n",
      t, r.vehicle_id.c_str(), r.active_line, r.d, rad_to_deg(r.beta), rad_to_deg(r.r_ref),
      r.solve_time * 1e3, msg::to_string(r.solver_status),
      status == nullptr ? 0ULL : static_cast<unsigned long long>(status->deadline_misses),
      r.mission_complete ? "  complete" : "");
}

void print_json(double t, const msg::YawRateReference& r, const msg::Status* status) {
  nlohmann::json line = {{"t", t},
                         {"vehicle", r.vehicle_id},
                         {"seq", r.seq},
                         {"line", r.active_line},
                         {"d", r.d},
                         {"beta", r.beta},
                         {"r_ref", r.r_ref},
                         {"u_ref", r.u_ref},
                         {"solve_time", r.solve_time},
                         {"iterations", r.iterations},
                         {"status", msg::to_string(r.solver_status)},
                         {"complete", r.mission_complete}};
  // No Status yet (it comes about once a second): null, not a made-up 0.
  line["deadline_misses"] = status ? nlohmann::json(status->deadline_misses) : nlohmann::json();
  line["rejected"] = status ? nlohmann::json(status->rejected_messages) : nlohmann::json();
  line["solver_failures"] = status ? nlohmann::json(status->solver_failures) : nlohmann::json();
  std::printf("%s\n", line.dump().c_str());
}

int run_monitor(const MonitorOptions& o) {
  // Keep stdout to the JSON lines: the log goes to stderr.
  if (o.json) spdlog::set_default_logger(spdlog::stderr_color_mt("mpcg-monitor"));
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
    const double t = process::monotonic_seconds() - start;
    for (const auto& [id, r] : latest) {
      const auto found = guidance_status.find(id);
      const msg::Status* status = found == guidance_status.end() ? nullptr : &found->second;
      if (o.json) {
        print_json(t, r, status);
      } else {
        print_text(t, r, status);
      }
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
  command->add_flag("--json", o->json,
                    "one JSON object per line: t, vehicle, seq, line, d, beta, r_ref, u_ref, "
                    "solve_time, iterations, status, complete, deadline_misses, rejected, "
                    "solver_failures (SI units)");
  return [command, o]() {
    if (!command->parsed()) return -1;
    process::install_stop_handlers();
    return run_monitor(*o);
  };
}

}  // namespace mpcg::cli
