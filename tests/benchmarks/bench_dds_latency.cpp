// bench_dds_latency: end-to-end latency from a NavState write to the read of
// the YawRateReference of the same seq, through a real guidance_server
// process (real time, MPC), for each client x server vendor pair; the MPC
// solve time the reference carries is subtracted to show the transport
// part. ddsperf (Cyclone) ping/pong on loopback runs in the same program for
// comparison. One NavState is in flight at a time: the next one is written
// as soon as the reference arrives.
//
//   bench_dds_latency [--samples N] [--ddsperf-seconds S] [--domain D] [--secure DIR]
//
// --secure DIR: DDS Security on the client (identity bench_client) and the
// server (docs/security.md; scripts/make-test-ca.sh DIR makes one). The
// "match" column is the time from creating the client participant to both
// its endpoints matching the server's (discovery, and the handshake).
// Domains D..D+4 (default 220..224). Prints a table; exits 0 unless nothing
// could be measured.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "bench_util.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

struct PairResult {
  std::string client, server;
  std::size_t samples = 0, lost = 0;
  double p50 = 0, p99 = 0, solve_p50 = 0, solve_p99 = 0, net_p50 = 0, net_p99 = 0, max = 0;
  double match_ms = 0;
  std::string error;
};

PairResult measure_pair(const std::string& client, const std::string& server, int domain,
                        std::size_t samples, const bench::fs::path& logs,
                        const std::string& secure) {
  PairResult result;
  result.client = client;
  result.server = server;
  const bench::fs::path log = logs / ("server-" + client + "-" + server + ".log");
  process::ChildProcess child = bench::start_server(server, domain, log, -1, secure);
  const dds::Vendor vendor = dds::parse_vendor(client, "client");
  dds::ParticipantOptions options;
  if (!secure.empty()) {
    options.security = dds::SecurityFiles::from_directory(secure, "bench_client", vendor);
  }
  const double created = bench::now_s();
  auto participant = dds::make_participant(vendor, domain, options);
  auto missions = participant->create_writer<msg::Mission>();
  auto navs = participant->create_writer<msg::NavState>();
  auto refs = participant->create_reader<msg::YawRateReference>();
  const std::string vehicle = "bench-latency";
  missions.write(bench::straight_mission(vehicle, 0.0));
  if (!navs.wait_for_readers(1, 20s) || !refs.wait_for_writers(1, 20s)) {
    result.error = "no match with the server (see " + log.string() + ")";
    return result;
  }
  // Includes the server's own start-up (it was started just before).
  result.match_ms = (bench::now_s() - created) * 1e3;
  bench::KinematicVehicle boat(vehicle, 0.0, 3.0);
  double r_ref = 0.0;
  // Waits for the reference to `seq`; its arrival time and contents.
  auto await = [&](std::uint64_t seq, std::chrono::milliseconds timeout)
      -> std::optional<std::pair<double, msg::YawRateReference>> {
    const auto end = bench::Clock::now() + timeout;
    while (bench::Clock::now() < end) {
      if (!refs.wait_for_data(
              std::chrono::duration_cast<std::chrono::milliseconds>(end - bench::Clock::now()))) {
        continue;
      }
      const double t = bench::now_s();
      for (const msg::YawRateReference& ref : refs.take()) {
        if (ref.vehicle_id == vehicle && ref.seq == seq) return std::make_pair(t, ref);
      }
    }
    return std::nullopt;
  };
  // Warm-up: republish until the server answers (volatile topics may lose
  // what is written before both sides matched), then 20 more.
  bool answered = false;
  for (int attempt = 0; attempt < 100 && !answered; ++attempt) {
    boat.nav.stamp = bench::wall_stamp();
    navs.write(boat.nav);
    answered = await(boat.nav.seq, 200ms).has_value();
  }
  if (!answered) {
    result.error = "server never answered (see " + log.string() + ")";
    return result;
  }
  std::vector<double> latency, solve, net;
  for (std::size_t i = 0; i < samples + 20; ++i) {
    boat.step(r_ref, 0.125, bench::wall_stamp());
    const double sent = bench::now_s();
    navs.write(boat.nav);
    const auto got = await(boat.nav.seq, 2000ms);
    if (!got) {
      ++result.lost;
      continue;
    }
    r_ref = got->second.r_ref;
    if (i < 20) continue;
    const double l = got->first - sent;
    latency.push_back(l * 1e6);
    solve.push_back(got->second.solve_time * 1e6);
    net.push_back((l - got->second.solve_time) * 1e6);
  }
  result.samples = latency.size();
  result.p50 = bench::percentile(latency, 50);
  result.p99 = bench::percentile(latency, 99);
  result.max = bench::percentile(latency, 100);
  result.solve_p50 = bench::percentile(solve, 50);
  result.solve_p99 = bench::percentile(solve, 99);
  result.net_p50 = bench::percentile(net, 50);
  result.net_p99 = bench::percentile(net, 99);
  if (child.stop() != 0) result.error = "server exit status non-zero (see " + log.string() + ")";
  return result;
}

struct DdsperfResult {
  std::size_t count = 0;
  double p50 = 0, p99 = 0, max = 0;  // us; p50/p99 count-weighted over 1 s intervals
  std::string error;
};

// ddsperf ping against a ddsperf pong child, Cyclone on 127.0.0.1 only.
DdsperfResult run_ddsperf(int domain, int seconds, const bench::fs::path& logs) {
  DdsperfResult result;
  const char* ddsperf = "/usr/bin/ddsperf";
  if (::access(ddsperf, X_OK) != 0) {
    result.error = "no /usr/bin/ddsperf";
    return result;
  }
  // The children inherit it; our own participants ignore CYCLONEDDS_URI
  // under the loopback network (they are configured the same way).
  ::setenv("CYCLONEDDS_URI", dds::cyclone_loopback_config().c_str(), 1);
  const bench::fs::path ping_log = logs / "ddsperf-ping.log";
  {
    process::ChildProcess pong("ddsperf-pong", {ddsperf, "-i", std::to_string(domain), "pong"},
                               (logs / "ddsperf-pong.log").string());
    process::ChildProcess ping(
        "ddsperf-ping",
        {ddsperf, "-i", std::to_string(domain), "-D", std::to_string(seconds), "ping"},
        ping_log.string());
    if (!ping.wait_for(std::chrono::seconds(seconds + 20))) ping.stop();
    pong.stop();
  }
  std::ifstream in(ping_log);
  double w50 = 0, w99 = 0;
  for (std::string line; std::getline(in, line);) {
    // "[pid] 2.010  host:pid size 12 mean 28.9us min 10.8us 50% 12.5us 90% 21.9us 99% 727us
    //  max 5306us cnt 17155"
    const auto field = [&line](const char* key) -> double {
      const std::size_t at = line.find(key);
      return at == std::string::npos ? -1.0 : std::atof(line.c_str() + at + std::strlen(key));
    };
    const double cnt = field(" cnt ");
    const double p50 = field(" 50% "), p99 = field(" 99% "), max = field(" max ");
    if (cnt <= 0 || p50 < 0 || p99 < 0) continue;
    result.count += static_cast<std::size_t>(cnt);
    w50 += p50 * cnt;
    w99 += p99 * cnt;
    result.max = std::max(result.max, max);
  }
  if (result.count == 0) {
    result.error = "no round trips (see " + ping_log.string() + ")";
    return result;
  }
  result.p50 = w50 / static_cast<double>(result.count);
  result.p99 = w99 / static_cast<double>(result.count);
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t samples = 1000;
  int ddsperf_seconds = 5;
  int domain = 220;
  std::string secure;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--samples" && has_value) {
      samples = static_cast<std::size_t>(std::atol(argv[++i]));
    } else if (arg == "--ddsperf-seconds" && has_value) {
      ddsperf_seconds = std::atoi(argv[++i]);
    } else if (arg == "--domain" && has_value) {
      domain = std::atoi(argv[++i]);
    } else if (arg == "--secure" && has_value) {
      secure = argv[++i];
    } else if (arg == "--quick") {
      samples = 200;
      ddsperf_seconds = 3;
    } else {
      std::fprintf(stderr,
                   "usage: bench_dds_latency [--samples N] [--ddsperf-seconds S] [--domain D] "
                   "[--quick] [--secure DIR]\n");
      return 2;
    }
  }
  const bench::fs::path logs = bench::log_dir();
  std::printf("bench_dds_latency: %zu samples per pair, loopback%s, logs in %s\n", samples,
              secure.empty() ? "" : ", DDS Security", logs.string().c_str());
  std::printf("load average at start: %s (%u CPUs)\n", bench::load_average().c_str(),
              std::thread::hardware_concurrency());
  std::vector<PairResult> results;
  int d = domain;
  for (const char* client : {"cyclone", "fastdds"}) {
    for (const char* server : {"cyclone", "fastdds"}) {
      try {
        results.push_back(measure_pair(client, server, d++, samples, logs, secure));
      } catch (const std::exception& error) {
        PairResult failed;
        failed.client = client;
        failed.server = server;
        failed.error = error.what();
        results.push_back(failed);
      }
      std::fflush(stdout);
    }
  }
  DdsperfResult perf;
  try {
    perf = run_ddsperf(d, ddsperf_seconds, logs);
  } catch (const std::exception& error) {
    perf.error = error.what();
  }

  std::printf(
      "\nNavState write -> YawRateReference read (us), via guidance_server (real time, MPC)\n");
  std::printf("%-8s %-8s %6s %4s %9s %9s %9s %10s %10s %10s %10s %9s\n", "client", "server", "n",
              "lost", "p50", "p99", "max", "solve p50", "solve p99", "-solve p50", "-solve p99",
              "match ms");
  bool any = false;
  for (const PairResult& r : results) {
    if (r.samples == 0) {
      std::printf("%-8s %-8s  failed: %s\n", r.client.c_str(), r.server.c_str(), r.error.c_str());
      continue;
    }
    any = true;
    std::printf("%-8s %-8s %6zu %4zu %9.0f %9.0f %9.0f %10.0f %10.0f %10.0f %10.0f %9.0f\n",
                r.client.c_str(), r.server.c_str(), r.samples, r.lost, r.p50, r.p99, r.max,
                r.solve_p50, r.solve_p99, r.net_p50, r.net_p99, r.match_ms);
    if (!r.error.empty()) std::printf("  note: %s\n", r.error.c_str());
  }
  std::printf(
      "(-solve: latency minus the reference's solve_time, i.e. transport + server "
      "overhead; per-sample, then percentiles)\n");
  if (perf.count > 0) {
    std::printf(
        "\nddsperf ping/pong round trip (Cyclone, 127.0.0.1, 12-byte KS, %d s): "
        "n %zu  p50 %.1f us  p99 %.1f us  max %.0f us\n",
        ddsperf_seconds, perf.count, perf.p50, perf.p99, perf.max);
    std::printf("(ddsperf p50/p99: count-weighted means of its 1 s interval percentiles)\n");
  } else {
    std::printf("\nddsperf: %s\n", perf.error.c_str());
  }
  std::printf("load average at end: %s\n", bench::load_average().c_str());
  return any ? 0 : 1;
}
