// mpcg monitor: a line a second per vehicle from the YawRateReference,
// Status and CurrentEstimate topics: active line, d, beta, r_ref, solve
// time, deadline misses, and the current estimate while there is one.
// --json prints the same as one JSON object per line (SI units), for scripts
// and tests; --duration ends it. With --ros2 it reads /diagnostics instead
// (docs/ros2.md): a line a second per vehicle from its DiagnosticStatus.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "mpcg/common/angles.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/diagnostics.hpp"
#include "mpcg/ros2/profile.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

struct MonitorOptions {
  process::ProcessOptions process;
  double duration = -1.0;  // s; < 0: until SIGINT
  bool json = false;
};

// What one vehicle's line is made of (the Status and the estimate may be missing).
struct VehicleView {
  const msg::YawRateReference& reference;
  const msg::Status* status;
  const msg::CurrentEstimate* estimate;
};

void print_text(double t, const VehicleView& v) {
  const msg::YawRateReference& r = v.reference;
  std::printf(
      "%8.1f s  %-12s line %2d  d %+8.3f m  beta %+8.2f deg  r_ref %+7.2f deg/s  "
      "solve %6.2f ms  %-18s deadline misses %llu",
      t, r.vehicle_id.c_str(), r.active_line, r.d, rad_to_deg(r.beta), rad_to_deg(r.r_ref),
      r.solve_time * 1e3, msg::to_string(r.solver_status),
      v.status == nullptr ? 0ULL : static_cast<unsigned long long>(v.status->deadline_misses));
  if (v.estimate != nullptr) {
    const msg::CurrentEstimate& e = *v.estimate;
    std::printf("  current (%+.3f, %+.3f) +- (%.3f, %.3f) m/s %s", e.nu_x, e.nu_y, e.sigma_x,
                e.sigma_y, e.valid ? "valid" : "converging");
  }
  std::printf("%s\n", r.mission_complete ? "  complete" : "");
}

nlohmann::json estimate_json(const msg::CurrentEstimate* e) {
  if (e == nullptr) return nullptr;
  return {{"nu_x", e->nu_x},       {"nu_y", e->nu_y},     {"sigma_x", e->sigma_x},
          {"sigma_y", e->sigma_y}, {"cov_xy", e->cov_xy}, {"valid", e->valid},
          {"samples", e->samples}, {"seq", e->seq}};
}

void print_json(double t, const VehicleView& v) {
  const msg::YawRateReference& r = v.reference;
  const msg::Status* status = v.status;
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
  line["current_estimate"] = estimate_json(v.estimate);
  std::printf("%s\n", line.dump().c_str());
}

void print_diagnostic(double t, const msg::ros2::DiagnosticStatus& status, bool json) {
  if (json) {
    nlohmann::json line = {{"t", t},
                           {"name", status.name},
                           {"vehicle", status.hardware_id},
                           {"level", ros2::level_name(status.level)},
                           {"message", status.message}};
    for (const msg::ros2::KeyValue& entry : status.values) line[entry.key] = entry.value;
    std::printf("%s\n", line.dump().c_str());
    return;
  }
  const auto value = [&](const char* key) { return ros2::value_of(status, key).value_or("n/a"); };
  std::printf(
      "%8.1f s  %-12s %-5s %-28s line %3s  %-16s solve %7s ms  deadline misses %s  "
      "rejected %s",
      t, status.hardware_id.c_str(), ros2::level_name(status.level), status.message.c_str(),
      value("active_line").c_str(), value("solver_status").c_str(), value("solve_time_ms").c_str(),
      value("deadline_misses").c_str(), value("rejected_messages").c_str());
  if (ros2::value_of(status, "current_x")) {
    std::printf("  current (%s, %s) m/s %s", value("current_x").c_str(), value("current_y").c_str(),
                value("current_valid") == "true" ? "valid" : "converging");
  }
  std::printf("\n");
}

/// --ros2: the guidance's /diagnostics, one line a second per vehicle.
int run_ros2_monitor(const MonitorOptions& o) {
  if (o.json) spdlog::set_default_logger(spdlog::stderr_color_mt("mpcg-monitor"));
  auto participant = process::make_participant(o.process, "mpcg-monitor");
  auto diagnostics = participant->create_reader<msg::ros2::DiagnosticArray>(
      ros2::kDiagnosticsTopic, process::ros2_qos(process::Ros2Topic::kDiagnostics, false));
  std::map<std::string, msg::ros2::DiagnosticStatus> latest;
  const double start = process::monotonic_seconds();
  double next = start + 1.0;
  while (!process::stop_requested() &&
         (o.duration < 0 || process::monotonic_seconds() - start < o.duration)) {
    diagnostics.wait_for_data(50ms);
    for (const msg::ros2::DiagnosticArray& array : diagnostics.take()) {
      for (const msg::ros2::DiagnosticStatus& status : array.status) {
        if (status.name != ros2::kGuidanceDiagnosticName) latest[status.name] = status;
      }
    }
    if (process::monotonic_seconds() < next) continue;
    next += 1.0;
    const double t = process::monotonic_seconds() - start;
    for (const auto& [name, status] : latest) print_diagnostic(t, status, o.json);
    std::fflush(stdout);
  }
  return 0;
}

int run_monitor(const MonitorOptions& o) {
  if (o.process.ros2) return run_ros2_monitor(o);
  // Keep stdout to the JSON lines: the log goes to stderr.
  if (o.json) spdlog::set_default_logger(spdlog::stderr_color_mt("mpcg-monitor"));
  auto participant = process::make_participant(o.process, "mpcg-monitor");
  auto refs = participant->create_reader<msg::YawRateReference>();
  auto statuses = participant->create_reader<msg::Status>();
  auto estimates = process::optional_entity(dds::kTopicCurrentEstimate, [&] {
    return participant->create_reader<msg::CurrentEstimate>();
  });
  std::map<std::string, msg::YawRateReference> latest;
  std::map<std::string, msg::CurrentEstimate> latest_estimate;
  std::map<std::string, msg::Status> guidance_status;
  const double start = process::monotonic_seconds();
  double next = start + 1.0;
  while (!process::stop_requested() &&
         (o.duration < 0 || process::monotonic_seconds() - start < o.duration)) {
    refs.wait_for_data(50ms);
    for (auto& r : refs.take()) latest[r.vehicle_id] = r;
    if (estimates) {
      for (auto& e : estimates.take()) latest_estimate[e.vehicle_id] = e;
    }
    for (auto& s : statuses.take()) {
      if (s.process == "guidance_server") guidance_status[s.vehicle_id] = s;
    }
    if (process::monotonic_seconds() < next) continue;
    next += 1.0;
    const double t = process::monotonic_seconds() - start;
    for (const auto& [id, r] : latest) {
      const auto found = guidance_status.find(id);
      const auto estimate = latest_estimate.find(id);
      const VehicleView view{r, found == guidance_status.end() ? nullptr : &found->second,
                             estimate == latest_estimate.end() ? nullptr : &estimate->second};
      if (o.json) {
        print_json(t, view);
      } else {
        print_text(t, view);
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
  process::add_ros2_flag(*command, o->process);
  command->add_option("--duration", o->duration, "exit after this many s (default: never)");
  command->add_flag("--json", o->json,
                    "one JSON object per line: t, vehicle, seq, line, d, beta, r_ref, u_ref, "
                    "solve_time, iterations, status, complete, deadline_misses, rejected, "
                    "solver_failures, current_estimate (nu_x, nu_y, sigma_x, sigma_y, cov_xy, "
                    "valid, samples, seq; null without estimation) (SI units)");
  return [command, o]() {
    if (!command->parsed()) return -1;
    process::install_stop_handlers();
    return run_monitor(*o);
  };
}

}  // namespace mpcg::cli
