// bench_fleet: how many vehicles one guidance_server (real time, MPC, pinned
// to CPU 0 with taskset) serves at 8 Hz with no deadline miss. This program
// is the fleet: N kinematic vehicles, each with its own Mission, publishing
// NavState at 8 Hz on the wall clock and following the references. A step
// passes if, after a warm-up, every vehicle got the reference of every
// sample within Ts = 0.125 s of its NavState write, none was a fallback or
// safe reference, and the server's Status reports no new deadline miss.
// N steps up until a step fails, the gap to the last pass is halved while
// domains last, and the largest passing N is then confirmed over a longer
// run. Server CPU from /proc/<pid>/stat (utime + stime over
// the measured window), memory from /proc/<pid>/status (VmHWM).
//
//   bench_fleet [--quick] [--burst] [--steps 10,25,...] [--seconds S] [--confirm S] [--domain D]
//
// Domains D.. (default 224, one per step, at most 232).
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

constexpr double kTs = 0.125;
constexpr std::size_t kTicksPerSecond = 8;
static_assert(kTicksPerSecond * kTs == 1.0, "the per-second CPU samples assume Ts = 1/8 s");
constexpr double kWarmup = 3.0;  // s before the measured window (first solves, matching)

struct StepResult {
  int vehicles = 0;
  double seconds = 0;
  std::size_t expected = 0, on_time = 0, late = 0, late_dds = 0, missing = 0, degraded = 0;
  std::uint64_t server_deadline_misses = 0, server_solver_failures = 0;
  bool status_seen = false;
  double p50 = 0, p99 = 0, max = 0;  // ms, NavState write -> reference read
  double cpu = 0, hwm = 0, rss = 0;  // fraction of one core, MB, MB
  // The server's CPU in its least and most busy second of the window: the
  // same work costs up to 1.7 times more in some seconds on a shared VM.
  double cpu_second_min = 0, cpu_second_max = 0;
  std::string error;
  bool pass() const {
    return error.empty() && expected > 0 && late == 0 && missing == 0 && degraded == 0 &&
           status_seen && server_deadline_misses == 0;
  }
};

void pin_self_away_from_cpu0() {
  if (std::thread::hardware_concurrency() < 2) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  for (unsigned c = 1; c < std::thread::hardware_concurrency(); ++c) CPU_SET(c, &set);
  sched_setaffinity(0, sizeof(set), &set);
}

StepResult run_step(int vehicles, double seconds, int domain, bool burst,
                    const bench::fs::path& logs) {
  StepResult result;
  result.vehicles = vehicles;
  result.seconds = seconds;
  const bench::fs::path log =
      logs / ("server-" + std::to_string(vehicles) + "-d" + std::to_string(domain) + ".log");
  process::ChildProcess server = bench::start_server("cyclone", domain, log, 0);
  auto participant = dds::make_participant(dds::Vendor::kCyclone, domain);
  auto missions = participant->create_writer<msg::Mission>();
  auto navs = participant->create_writer<msg::NavState>();
  auto refs = participant->create_reader<msg::YawRateReference>();
  auto statuses = participant->create_reader<msg::Status>();

  std::vector<bench::KinematicVehicle> fleet;
  for (int v = 0; v < vehicles; ++v) {
    char id[16];
    std::snprintf(id, sizeof(id), "v%03d", v);
    const double lateral = 20.0 * v;
    missions.write(bench::straight_mission(id, lateral));
    fleet.emplace_back(id, 0.0, lateral + 3.0);
  }
  if (!navs.wait_for_readers(1, 20s) || !refs.wait_for_writers(1, 20s)) {
    result.error = "no match with the server (see " + log.string() + ")";
    return result;
  }
  std::this_thread::sleep_for(500ms);  // the server takes the missions

  const std::size_t total_ticks =
      static_cast<std::size_t>((kWarmup + seconds + 1.5) / kTs) + 1;  // +1.5 s for a Status
  const std::size_t first_measured = static_cast<std::size_t>(kWarmup / kTs) + 1;
  const std::size_t last_measured = first_measured + static_cast<std::size_t>(seconds / kTs);
  // [seq][vehicle]; seq 1.. as KinematicVehicle numbers them
  std::vector<std::vector<double>> sent(total_ticks + 2, std::vector<double>(vehicles, -1.0));
  std::vector<std::vector<double>> got(total_ticks + 2, std::vector<double>(vehicles, -1.0));
  std::vector<std::vector<char>> bad(total_ticks + 2, std::vector<char>(vehicles, 0));
  std::vector<double> r_ref(vehicles, 0.0);
  std::mutex mutex;
  std::atomic<bool> done{false};
  std::optional<msg::Status> first_status, last_status;
  std::atomic<bool> measuring{false};

  std::thread receiver([&] {
    while (!done.load()) {
      if (refs.wait_for_data(50ms)) {
        const double t = bench::now_s();
        std::lock_guard<std::mutex> lock(mutex);
        for (const msg::YawRateReference& ref : refs.take()) {
          const int v = std::atoi(ref.vehicle_id.c_str() + 1);
          if (v < 0 || v >= vehicles || ref.seq >= got.size()) continue;
          r_ref[v] = ref.r_ref;
          if (got[ref.seq][v] < 0) got[ref.seq][v] = t;
          const bool solved = ref.solver_status == msg::SolverStatus::kOk ||
                              ref.solver_status == msg::SolverStatus::kAcceptable;
          if (!solved) bad[ref.seq][v] = 1;
        }
      }
      for (const msg::Status& s : statuses.take()) {
        if (s.process != "guidance_server" || !s.vehicle_id.empty()) continue;
        std::lock_guard<std::mutex> lock(mutex);
        if (measuring.load() && !first_status) first_status = s;
        last_status = s;
      }
    }
  });

  // Joins the receiver on every way out (an exception too, so that the
  // server child is still ended by its destructor).
  struct Joiner {
    std::atomic<bool>& done;
    std::thread& thread;
    ~Joiner() {
      done = true;
      if (thread.joinable()) thread.join();
    }
  } joiner{done, receiver};

  double cpu_start = 0, wall_start = 0, cpu_end = 0, wall_end = 0;
  double second_cpu = 0, second_wall = 0;  // at the last per-second sample
  std::vector<double> per_second;          // server CPU, fraction of a core, each second
  const double start = bench::now_s();
  for (std::size_t tick = 1; tick <= total_ticks; ++tick) {
    const double due = start + static_cast<double>(tick) * kTs;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, due - bench::now_s())));
    if (tick == first_measured) {
      std::lock_guard<std::mutex> lock(mutex);
      first_status.reset();
      measuring = true;
      cpu_start = bench::cpu_seconds(server.pid());
      wall_start = bench::now_s();
      second_cpu = cpu_start;
      second_wall = wall_start;
    }
    if (tick == last_measured + 1) {
      cpu_end = bench::cpu_seconds(server.pid());
      wall_end = bench::now_s();
    }
    if (tick > first_measured && tick <= last_measured + 1 &&
        (tick - first_measured) % kTicksPerSecond == 0) {
      const double cpu = bench::cpu_seconds(server.pid()), wall = bench::now_s();
      per_second.push_back((cpu - second_cpu) / (wall - second_wall));
      second_cpu = cpu;
      second_wall = wall;
    }
    for (int v = 0; v < vehicles; ++v) {
      if (!burst) {  // independent vehicles: phases spread over the period
        const double at = due + kTs * v / vehicles;
        std::this_thread::sleep_for(
            std::chrono::duration<double>(std::max(0.0, at - bench::now_s())));
      }
      const msg::Time stamp = bench::wall_stamp();
      double r = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        r = r_ref[v];
      }
      fleet[v].step(r, kTs, stamp);
      const double t = bench::now_s();
      navs.write(fleet[v].nav);
      std::lock_guard<std::mutex> lock(mutex);
      sent[fleet[v].nav.seq][v] = t;
    }
  }
  std::this_thread::sleep_for(300ms);
  result.hwm = bench::status_mb(server.pid(), "VmHWM");
  result.rss = bench::status_mb(server.pid(), "VmRSS");
  done = true;
  receiver.join();
  if (wall_end > wall_start) result.cpu = (cpu_end - cpu_start) / (wall_end - wall_start);
  if (!per_second.empty()) {
    result.cpu_second_min = *std::min_element(per_second.begin(), per_second.end());
    result.cpu_second_max = *std::max_element(per_second.begin(), per_second.end());
  }

  std::vector<double> latency;
  for (std::size_t seq = first_measured; seq <= last_measured; ++seq) {
    for (int v = 0; v < vehicles; ++v) {
      ++result.expected;
      if (got[seq][v] < 0) {
        ++result.missing;
        continue;
      }
      const double l = got[seq][v] - sent[seq][v];
      latency.push_back(l * 1e3);
      if (bad[seq][v]) ++result.degraded;
      if (l > 4 * kTs) ++result.late_dds;
      if (l > kTs) {
        ++result.late;
      } else {
        ++result.on_time;
      }
    }
  }
  result.p50 = bench::percentile(latency, 50);
  result.p99 = bench::percentile(latency, 99);
  result.max = bench::percentile(latency, 100);
  if (first_status && last_status) {
    result.status_seen = true;
    result.server_deadline_misses = last_status->deadline_misses - first_status->deadline_misses;
    result.server_solver_failures = last_status->solver_failures - first_status->solver_failures;
  }
  if (!server.running()) result.error = "server died (see " + log.string() + ")";
  server.stop();
  return result;
}

void print_header() {
  std::printf("%5s %4s %7s %6s %5s %5s %5s %6s %6s %8s %8s %8s %6s %11s %7s %7s  %s\n", "N", "s",
              "samples", "late", "miss", "degr", "srvDM", "srvSF", ">0.5s", "p50 ms", "p99 ms",
              "max ms", "CPU%", "1s min-max", "HWM MB", "RSS MB", "result");
}

void print_row(const StepResult& r) {
  std::printf(
      "%5d %4.0f %7zu %6zu %5zu %5zu %5llu %6llu %6zu %8.1f %8.1f %8.1f %6.1f %5.0f-%-5.0f %7.1f "
      "%7.1f  %s\n",
      r.vehicles, r.seconds, r.expected, r.late, r.missing, r.degraded,
      static_cast<unsigned long long>(r.server_deadline_misses),
      static_cast<unsigned long long>(r.server_solver_failures), r.late_dds, r.p50, r.p99, r.max,
      100.0 * r.cpu, 100.0 * r.cpu_second_min, 100.0 * r.cpu_second_max, r.hwm, r.rss,
      r.pass() ? "pass" : "FAIL");
  if (!r.error.empty()) std::printf("      error: %s\n", r.error.c_str());
  if (r.error.empty() && !r.status_seen) std::printf("      (no server Status seen)\n");
  std::fflush(stdout);
}

std::vector<int> parse_steps(const std::string& text) {
  std::vector<int> steps;
  std::size_t at = 0;
  while (at < text.size()) {
    steps.push_back(std::atoi(text.c_str() + at));
    const std::size_t comma = text.find(',', at);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> steps = {10, 25, 50, 100, 150, 200};
  double seconds = 10, confirm = 60;
  int domain = 224;
  bool burst = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--quick") {
      steps = {10, 50, 100};
      seconds = 4;
      confirm = 8;
    } else if (arg == "--burst") {
      burst = true;
    } else if (arg == "--steps" && has_value) {
      steps = parse_steps(argv[++i]);
    } else if (arg == "--seconds" && has_value) {
      seconds = std::atof(argv[++i]);
    } else if (arg == "--confirm" && has_value) {
      confirm = std::atof(argv[++i]);
    } else if (arg == "--domain" && has_value) {
      domain = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: bench_fleet [--quick] [--burst] [--steps 10,25,...] [--seconds S] "
                   "[--confirm S] [--domain D]\n");
      return 2;
    }
  }
  pin_self_away_from_cpu0();
  const bench::fs::path logs = bench::log_dir();
  std::printf(
      "bench_fleet: guidance_server (cyclone, real time, MPC)%s, fleet at 8 Hz (%s), "
      "deadline Ts = 125 ms per sample; logs in %s\n",
      bench::have_taskset() ? " on CPU 0 (taskset)" : " (no taskset: not pinned)",
      burst ? "all vehicles' NavState at once" : "vehicles' phases spread over Ts",
      logs.string().c_str());
  std::printf("load average at start: %s (%u CPUs)\n", bench::load_average().c_str(),
              std::thread::hardware_concurrency());
  std::printf(
      "columns: late/miss = references after 125 ms / never; degr = fallback or safe "
      "references; srvDM/srvSF = server Status deadline misses / solver failures in the "
      "window; >0.5s = later than the DDS deadline 4 Ts; 1s min-max = the server's CPU in "
      "its least and most busy second\n\n");
  print_header();
  int best = 0, failed = 0;
  int d = domain;
  // One step on the next domain, printed; a step that throws is a failed row.
  auto measure = [&](int n, double step_seconds) {
    StepResult r;
    try {
      r = run_step(n, step_seconds, d++, burst, logs);
    } catch (const std::exception& error) {
      r.vehicles = n;
      r.error = error.what();
    }
    print_row(r);
    return r;
  };
  for (int n : steps) {
    if (d > 232) break;
    const StepResult r = measure(n, seconds);
    if (!r.pass()) {
      failed = n;
      break;
    }
    best = n;
  }
  // Halve the gap between the last pass and the first failure while domains
  // remain (one is kept for the confirmation).
  while (best > 0 && failed > best + 5 && d < 232) {
    const int n = (best + failed) / 2;
    const StepResult r = measure(n, seconds);
    (r.pass() ? best : failed) = n;
  }
  if (best > 0 && d <= 232) {
    std::printf("\nconfirmation at N = %d over %.0f s:\n", best, confirm);
    print_header();
    const StepResult r = measure(best, confirm);
    std::printf("\nlargest fleet served with no deadline miss: %s\n",
                r.pass() ? std::to_string(best).c_str() : "not confirmed (see the row above)");
  } else {
    std::printf("\nno step passed\n");
  }
  std::printf("load average at end: %s\n", bench::load_average().c_str());
  return 0;
}
