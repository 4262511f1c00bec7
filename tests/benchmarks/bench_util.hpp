// Helpers of the process benchmarks (bench_dds_latency, bench_fleet):
// percentiles, the guidance_server child, /proc readings, a kinematic
// vehicle that follows the references, and the Cyclone loopback setup for
// ddsperf. Loopback only; the benchmarks use DDS domains 220..232 (tests/dds
// has 100..199, tests/system 10..89).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mpcg/dds/participant.hpp"
#include "mpcg/process/child_process.hpp"

namespace mpcg::bench {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

inline double now_s() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

/// Nearest-rank percentile (p in 0..100) of `values`; NaN if empty.
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const std::size_t index = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return values[std::min(index, values.size() - 1)];
}

inline std::string bin_path(const std::string& name) {
  return (fs::path(MPCG_BIN_DIR) / name).string();
}

inline fs::path log_dir() {
  const fs::path dir = fs::temp_directory_path() / ("mpcg-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

inline bool have_taskset() {
  return ::access("/usr/bin/taskset", X_OK) == 0;
}

/// guidance_server on `vendor`/`domain` in real time, logging to `log`;
/// pinned to CPU `cpu` with taskset (which execs, so the pid is the
/// server's) if `cpu` >= 0 and taskset exists.
inline process::ChildProcess start_server(const std::string& vendor, int domain,
                                          const fs::path& log, int cpu = -1,
                                          const std::string& secure = "",
                                          const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv;
  if (cpu >= 0 && have_taskset()) argv = {"/usr/bin/taskset", "-c", std::to_string(cpu)};
  for (const std::string& arg :
       {bin_path("guidance_server"), std::string("--dds"), vendor, std::string("--domain"),
        std::to_string(domain), std::string("--log-level"), std::string("warn")}) {
    argv.push_back(arg);
  }
  if (!secure.empty()) argv.insert(argv.end(), {"--secure", secure});
  argv.insert(argv.end(), extra.begin(), extra.end());
  return process::ChildProcess("guidance_server", argv, log.string());
}

/// utime + stime of `pid` in s (/proc/<pid>/stat); -1 if unreadable.
inline double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t paren = text.rfind(')');
  if (paren == std::string::npos) return -1.0;
  std::istringstream fields(text.substr(paren + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; fields >> field; ++i) {  // field 3 is the state
    if (i == 14) utime = std::stoull(field);
    if (i == 15) {
      stime = std::stoull(field);
      break;
    }
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

/// A "VmHWM:"-style line of /proc/<pid>/status in MB; -1 if missing.
inline double status_mb(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  }
  return -1.0;
}

inline std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

/// A straight line along x at y = `lateral`, long enough for any run.
inline msg::Mission straight_mission(const std::string& vehicle, double lateral) {
  msg::Mission mission;
  mission.vehicle_id = vehicle;
  mission.mission_id = 1;
  mission.waypoints = {{0.0, lateral}, {5000.0, lateral}};
  mission.surge_speed = 0.5;
  mission.guidance_law = msg::GuidanceLaw::kMpc;
  return mission;
}

/// A kinematic vehicle at 0.5 m/s that applies the last yaw-rate reference.
struct KinematicVehicle {
  msg::NavState nav;

  KinematicVehicle(const std::string& vehicle, double x, double y) {
    nav.vehicle_id = vehicle;
    nav.x = x;
    nav.y = y;
    nav.u = 0.5;
  }
  /// Advances one Ts with yaw rate `r`, then stamps and numbers the sample.
  void step(double r, double ts, const msg::Time& stamp) {
    nav.x += nav.u * std::cos(nav.psi) * ts;
    nav.y += nav.u * std::sin(nav.psi) * ts;
    nav.psi += r * ts;
    nav.r = r;
    nav.stamp = stamp;
    ++nav.seq;
  }
};

inline msg::Time wall_stamp() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  return {ns / 1000000000, static_cast<std::uint32_t>(ns % 1000000000)};
}

/// Waits until `pred()` or `timeout`; whether it held.
template <class Pred>
bool wait_until(Pred pred, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (!pred()) {
    if (Clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace mpcg::bench
